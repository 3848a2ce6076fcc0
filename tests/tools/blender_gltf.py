# Blender's side of tests/tools/blender_gltf_interchange.sh (Blender 3.4, headless).
#   blender -b --factory-startup -noaudio --python blender_gltf.py -- export OUT_STEM
#     a scene of three meshes with UVs (a cube, a UV sphere parented to it, a plane), two materials, exported as
#     OUT_STEM.glb and OUT_STEM.gltf (+ .bin)
#   blender -b --factory-startup -noaudio --python blender_gltf.py -- check FILE.glb|.gltf
#     imports FILE and compares it with the file's own accessors, read here with json + struct: the mesh count,
#     each mesh's vertex count, and its UVs (Blender's loops against TEXCOORD_0 with v flipped). Prints
#     "BLENDER_GLTF ok ..." or "BLENDER_GLTF FAIL ..." lines.
import json
import os
import struct
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)

if argv[0] == "export":
    stem = argv[1]
    bpy.ops.mesh.primitive_cube_add(size=2, location=(3, 0, 0))
    crate = bpy.context.object
    crate.name = "Crate"
    bpy.ops.mesh.primitive_uv_sphere_add(radius=1, location=(0, 2, 0.5))
    ball = bpy.context.object
    ball.name = "Ball"
    bpy.ops.mesh.primitive_plane_add(size=4, location=(0, 0, -1))
    floor = bpy.context.object
    floor.name = "Floor"
    ball.parent = crate
    wood, stone = bpy.data.materials.new("Wood"), bpy.data.materials.new("Stone")
    crate.data.materials.append(wood)
    ball.data.materials.append(stone)
    floor.data.materials.append(wood)
    bpy.ops.export_scene.gltf(filepath=stem + ".glb", export_format='GLB')
    bpy.ops.export_scene.gltf(filepath=stem + ".gltf", export_format='GLTF_SEPARATE')
    sys.exit(0)

path = argv[1]


def load(p):
    data = open(p, 'rb').read()
    if data[:4] == b'glTF':
        n = struct.unpack_from('<I', data, 12)[0]
        j = json.loads(data[20:20 + n])
        bn = struct.unpack_from('<I', data, 20 + n)[0]
        return j, data[28 + n:28 + n + bn]
    j = json.loads(data)
    return j, open(os.path.join(os.path.dirname(p), j['buffers'][0]['uri']), 'rb').read()


j, bin_ = load(path)


def floats(acc, comps):
    a = j['accessors'][acc]
    v = j['bufferViews'][a['bufferView']]
    at = v.get('byteOffset', 0) + a.get('byteOffset', 0)
    stride = v.get('byteStride', 4 * comps)
    return [struct.unpack_from('<%df' % comps, bin_, at + stride * i) for i in range(a['count'])]


# Blender 3.4's importer uses np.bool, which Debian's NumPy 1.24 no longer has (AttributeError in
# set_poly_smoothing): the alias it meant is restored here, for this process only.
import numpy  # noqa: E402
if not hasattr(numpy, "bool"):
    numpy.bool = bool
bpy.ops.import_scene.gltf(filepath=path)
meshes = [o for o in bpy.context.scene.objects if o.type == 'MESH']
ok = len(meshes) == len(j['meshes'])
print("BLENDER_GLTF %s meshes: blender %d, file %d" % ("ok" if ok else "FAIL", len(meshes), len(j['meshes'])))
by_name = {o.data.name: o for o in meshes}
for m in j['meshes']:
    o = by_name.get(m['name'])
    p = m['primitives'][0]
    if o is None:
        print("BLENDER_GLTF FAIL mesh %s not imported" % m['name'])
        continue
    want_v = j['accessors'][p['attributes']['POSITION']]['count']
    got_v = len(o.data.vertices)
    # Blender's UVs per loop, against the file's TEXCOORD_0 of each loop's vertex (v = 1 - v_gltf).
    uv = floats(p['attributes']['TEXCOORD_0'], 2)
    worst = 0.0
    layer = o.data.uv_layers[0].data
    for loop in o.data.loops:
        t = uv[loop.vertex_index]
        b = layer[loop.index].uv
        worst = max(worst, abs(b[0] - t[0]), abs(b[1] - (1 - t[1])))
    good = got_v == want_v and worst < 1e-6
    print("BLENDER_GLTF %s %s: vertices blender %d, file %d; largest UV difference %.3g" %
          ("ok" if good else "FAIL", m['name'], got_v, want_v, worst))
