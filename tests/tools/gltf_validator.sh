#!/usr/bin/env bash
# Every kind of glTF texmap writes, through the Khronos glTF Validator (npm gltf-validator under node): plain .gltf
# (+ .bin) and .glb from an OBJ, Draco-compressed GLB, a real Blender + draco_transcoder scene (tests/fuzz/corpus/
# gltf) projected, bumped and converted, an OBJ with objects and materials (nodes and named materials). Exits 1 on any error or warning, 77 (skipped) without node or the registry.
# Usage: tests/tools/gltf_validator.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$here/gltf_validator_setup.sh" "$work" 2>"$work/why" || { echo "gltf_validator: $(cat "$work/why"): skipped"; exit 77; }
t="$build/cli/texmap"
scene="$root/tests/fuzz/corpus/gltf/blender_scene_draco.glb"
"$t" -q convert "$root/data/sphere.obj" sphere.gltf
"$t" -q convert "$root/data/sphere.obj" sphere.glb
"$t" -q convert "$root/data/sphere.obj" sphere_draco.glb --draco
"$t" -q convert "$root/data/cylinder.ply" cylinder_rgb.glb  # RGB vertex colours: 3-byte elements, padded
"$t" -q project "$root/data/sphere.obj" -o projected.gltf --onto sphere
"$t" -q project "$scene" -o scene_box.glb --onto box
"$t" -q project "$scene" -o scene_sphere.gltf --onto sphere --mesh Ball
"$t" -q project "$scene" -o scene_draco.glb --onto cylinder --draco
oiiotool --pattern checker:width=8:height=8 64x64 1 -o height.png >/dev/null 2>&1
"$t" -q bump scene_box.glb -o scene_bumped.glb --map height.png --scale 0.02
"$t" -q convert "$scene" scene_plain.gltf
"$t" -q convert "$root/tests/fuzz/corpus/gltf/triangle_data_uri.gltf" triangle.glb
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\no Left\nusemtl Wood\nf 1 2 3 4\no Right\nusemtl Stone\nf 2 5 6 3\n' > groups.obj
"$t" -q convert groups.obj groups.gltf
node gltf_validate.js sphere.gltf sphere.glb sphere_draco.glb cylinder_rgb.glb projected.gltf scene_box.glb scene_sphere.gltf \
  scene_draco.glb scene_bumped.glb scene_plain.gltf triangle.glb groups.gltf
