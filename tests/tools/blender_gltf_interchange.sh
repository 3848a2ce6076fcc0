#!/usr/bin/env bash
# glTF interchange with a real producer and consumer, Blender 3.4 (Debian's blender, headless): Blender exports a
# scene of three meshes with UVs (.glb and .gltf); draco_transcoder (Debian's draco) makes the Draco-compressed
# variant (this Blender build has no Draco library); texmap reads each, projects and bumps, writes; Blender imports
# texmap's files and must find the same mesh count, vertex counts and UVs as the files hold
# (tests/tools/blender_gltf.py). Exits 77 (skipped) without Blender or draco_transcoder.
# Usage: tests/tools/blender_gltf_interchange.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build}" && pwd)
command -v blender >/dev/null || { echo "blender_gltf_interchange: no blender: skipped"; exit 77; }
command -v draco_transcoder >/dev/null || { echo "blender_gltf_interchange: no draco_transcoder: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
b() { blender -b --factory-startup -noaudio --python "$here/blender_gltf.py" -- "$@" 2>&1; }
b export "$work/scene" >/dev/null
draco_transcoder -i scene.glb -o scene_draco.glb >/dev/null
t="$build/cli/texmap"
"$t" -q project scene.glb -o out_box.glb --onto box
"$t" -q project scene.gltf -o out_sphere.gltf --onto sphere
"$t" -q project scene_draco.glb -o out_from_draco.glb --onto cylinder
oiiotool --pattern checker:width=8:height=8 64x64 1 -o height.png >/dev/null 2>&1
"$t" -q bump out_box.glb -o out_bumped.glb --map height.png --scale 0.02
"$t" -q convert scene_draco.glb out_decoded.gltf
status=0
for f in out_box.glb out_sphere.gltf out_from_draco.glb out_bumped.glb out_decoded.gltf; do
  out=$(b check "$work/$f" | grep '^BLENDER_GLTF' || true)
  echo "$f:"
  echo "$out" | sed 's/^BLENDER_GLTF /  /'
  if [ -z "$out" ] || grep -q FAIL <<<"$out"; then status=1; fi
done
exit $status
