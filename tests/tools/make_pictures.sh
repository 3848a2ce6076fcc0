#!/usr/bin/env bash
# The README's pictures: the sample meshes under each projection, and UV layouts.
# Usage: tests/tools/make_pictures.sh [BUILD_DIR] [OUT_DIR]   (defaults: build data/pictures)
set -euo pipefail
build=${1:-build}
out=${2:-data/pictures}
T="$build/cli/texmap"
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for onto in sphere cylinder box plane; do
  "$T" -q project data/sphere.obj -o "$tmp/sphere_$onto.obj" --onto "$onto" \
    --preview "$out/sphere_$onto.png" --uv-layout "$tmp/layout.png"
  cp "$tmp/layout.png" "$out/sphere_${onto}_uv.png"
done
"$T" -q project data/torus.off -o "$tmp/torus.obj" --onto cylinder --via centroid --preview "$out/torus_cylinder_centroid.png"
"$T" -q project data/sphere.obj -o "$tmp/cap.obj" --onto sphere --theta 0:90 --phi 45:90 --preview "$out/sphere_part.png"
"$T" -q displace data/cube.obj -o "$tmp/cube_disp.obj" --map data/height.png --scale 0.08 --tolerance 0.002 \
  --preview "$out/cube_displaced.png"
"$T" -q bump data/cube.obj -o "$tmp/cube_bump.obj" --map data/height.png --scale 0.02 --normal-map "$out/cube_normal_map.png" --size 256
"$T" -q solid data/sphere.obj -o "$tmp/rock.obj" --as displace --scale 0.1 --frequency 3 --preview "$out/sphere_solid_displaced.png"
"$T" -q hypertexture -o "$tmp/hyper.obj" --size 0.05 --distance 0.006 --amplitude 0.35 --preview "$out/hypertexture.png"
"$T" -q preview data/cube.obj -o "$out/cube_input.png" --uv-layout "$out/cube_input_uv.png" --checker 16
"$T" -q patch data/vase.bpt -o "$tmp/vase.obj" --tolerance 0.002 --preview "$out/vase_patches.png" --uv-layout "$out/vase_patches_uv.png"
"$T" -q patch data/creased_cube.obj -o "$tmp/creased.obj" --tolerance 0.005 --max-rate 64 --preview "$out/creased_cube_limit.png" \
  --uv-layout "$out/creased_cube_limit_uv.png"
"$T" -q displace --limit data/cube.obj --uv face-varying -o "$tmp/cube_ld.obj" --map data/height.png --scale 0.06 \
  --tolerance 0.002 --preview "$out/cube_limit_displaced.png"
ls -1 "$out"
