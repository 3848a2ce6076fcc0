# Blender's side of tests/bench/bench_transfer_vs_blender.sh: import a cage with UVs and a scan, transfer the UVs
# with the Data Transfer modifier (face corner data, "nearest face interpolated"), apply it, export the scan.
# blender -b --factory-startup -noaudio --python blender_data_transfer.py -- CAGE.obj SCAN.obj OUT.obj
import sys
import time

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
cage_path, scan_path, out = argv[0], argv[1], argv[2]
t0 = time.time()
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=cage_path)
cage = bpy.context.selected_objects[0]
bpy.ops.wm.obj_import(filepath=scan_path)
scan = bpy.context.selected_objects[0]
t1 = time.time()
scan.data.uv_layers.new(name=cage.data.uv_layers[0].name)
mod = scan.modifiers.new("transfer", 'DATA_TRANSFER')
mod.object = cage
mod.use_loop_data = True
mod.data_types_loops = {'UV'}
mod.loop_mapping = 'POLYINTERP_NEAREST'
bpy.context.view_layer.objects.active = scan
bpy.ops.object.modifier_apply(modifier=mod.name)
t2 = time.time()
bpy.ops.object.select_all(action='DESELECT')
scan.select_set(True)
bpy.ops.wm.obj_export(filepath=out, export_selected_objects=True, export_materials=False, export_normals=False)
t3 = time.time()
print("BLENDER_STEPS import %.3f transfer %.3f export %.3f" % (t1 - t0, t2 - t1, t3 - t2))
