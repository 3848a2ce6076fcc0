# Blender's side of tests/bench/bench_bake_vs_blender.sh: Cycles (CPU) bakes the high mesh onto the low mesh's UVs,
# selected to active, object-space normal and AO, into float images saved as EXR.
# blender -b --factory-startup -noaudio --python blender_bake.py -- LOW.obj HIGH.obj OUT_PREFIX SIZE CAGE REACH AO_RAYS
# Before the bake it checks the peer: a UV bake of the low mesh onto itself must write its UVs (R = u, G = v) into
# the covered texels. It prints "BLENDER_PROBE uv_max X covered Y" and, if the probe wrote nothing,
# "BLENDER_BROKEN"; the bench then reports the peer as unusable instead of comparing against zeros.
import sys
import time

import bpy
import numpy as np

argv = sys.argv[sys.argv.index("--") + 1:]
low_path, high_path, prefix = argv[0], argv[1], argv[2]
size, cage, reach, ao_rays = int(argv[3]), float(argv[4]), float(argv[5]), int(argv[6])

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.engine = 'CYCLES'
scene.cycles.device = 'CPU'
scene.cycles.use_denoising = False
t0 = time.time()
bpy.ops.wm.obj_import(filepath=low_path)
low = bpy.context.selected_objects[0]
bpy.ops.wm.obj_import(filepath=high_path)
high = bpy.context.selected_objects[0]
t1 = time.time()

# The bake target: the active image-texture node of the low mesh's only material.
mat = bpy.data.materials.new("bake")
mat.use_nodes = True
low.data.materials.clear()
low.data.materials.append(mat)
nodes = mat.node_tree.nodes
tex = nodes.new('ShaderNodeTexImage')
for n in nodes:
    n.select = False
tex.select = True
nodes.active = tex


def bake(name, kind, selected, **kw):
    img = bpy.data.images.new(name, size, size, float_buffer=True, alpha=False)
    tex.image = img
    bpy.ops.object.select_all(action='DESELECT')
    if selected:
        high.select_set(True)
    low.select_set(True)
    bpy.context.view_layer.objects.active = low
    t = time.time()
    bpy.ops.object.bake(type=kind, use_selected_to_active=selected, margin=0, target='IMAGE_TEXTURES', **kw)
    seconds = time.time() - t
    return img, seconds


probe, _ = bake("probe", 'UV', False)
px = np.array(probe.pixels[:], dtype=np.float32).reshape(size, size, 4)
uv_max = float(px[..., :2].max())
covered = float((px[..., :2].max(axis=2) > 0).mean())
print("BLENDER_PROBE uv_max %.4f covered %.4f" % (uv_max, covered))
if uv_max == 0.0:
    print("BLENDER_BROKEN")
    sys.exit(0)

scene.cycles.samples = 1
normal, normal_s = bake("normal", 'NORMAL', True, normal_space='OBJECT', cage_extrusion=cage, max_ray_distance=reach)
scene.cycles.samples = ao_rays
ao, ao_s = bake("ao", 'AO', True, cage_extrusion=cage, max_ray_distance=reach)
for img, name in ((normal, "normal"), (ao, "ao")):
    img.filepath_raw = "%s_%s.exr" % (prefix, name)
    img.file_format = 'OPEN_EXR'
    img.save()
print("BLENDER_STEPS import %.3f normal %.3f ao %.3f" % (t1 - t0, normal_s, ao_s))
