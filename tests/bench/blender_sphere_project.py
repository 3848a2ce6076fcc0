# Blender's side of tests/bench/bench_vs_blender.sh: import OBJ, sphere-project every face, export OBJ.
# blender -b --factory-startup -noaudio --python blender_sphere_project.py -- IN.obj OUT.obj
import sys
import time

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
inp, out = argv[0], argv[1]
t0 = time.time()
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=inp)
t1 = time.time()
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
bpy.ops.object.mode_set(mode='EDIT')
bpy.ops.mesh.select_all(action='SELECT')
bpy.ops.uv.sphere_project(direction='ALIGN_TO_OBJECT', align='POLAR_ZX', correct_aspect=False,
                          clip_to_bounds=False, scale_to_bounds=False)
bpy.ops.object.mode_set(mode='OBJECT')
t2 = time.time()
bpy.ops.wm.obj_export(filepath=out, export_materials=False, export_normals=False)
t3 = time.time()
print("BLENDER_STEPS import %.3f project %.3f export %.3f" % (t1 - t0, t2 - t1, t3 - t2))
