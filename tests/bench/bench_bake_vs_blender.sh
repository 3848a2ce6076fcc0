#!/usr/bin/env bash
# texmap bake against Blender 3.4's Cycles bake (selected to active, CPU, headless): a HIGH-triangle sphere onto a
# LOW-triangle sphere with sphere UVs, SIZE x SIZE, object-space normal and AO, the same cage distance and reach.
# Prints, per baker: seconds and the normal map's angle to the analytic normal of the unit sphere at each texel's hit
# (texmap's position map gives the hit; tests/tools/normal_map_error.cpp). Blender is checked first by a UV bake of the
# low mesh onto itself (tests/bench/blender_bake.py): if that writes nothing, the peer is reported as unusable.
# Usage: tests/bench/bench_bake_vs_blender.sh [BUILD_DIR] [HIGH_TRIANGLES] [LOW_TRIANGLES] [SIZE] [AO_RAYS]
set -euo pipefail
build=${1:-build}
high_tri=${2:-1000000}
low_tri=${3:-5000}
size=${4:-2048}
ao_rays=${5:-16}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/tests/texmap_make_samples" --sphere "$high_tri" "$work/high.obj"
"$build/tests/texmap_make_samples" --sphere "$low_tri" "$work/low_plain.obj"
"$build/cli/texmap" -q project "$work/low_plain.obj" -o "$work/low.obj" --onto sphere
cage=0.05
reach=0.1
printf 'high %s triangles, low %s triangles, %sx%s texels, cage %s, reach %s, AO %s rays\n\n' \
  "$high_tri" "$low_tri" "$size" "$size" "$cage" "$reach" "$ao_rays"
printf '| baker | threads | normal s | ao s | normal error mean / p99 / max (rad) |\n|---|---|---|---|---|\n'
seconds() { python3 -c 'import json,sys; print("%.2f" % json.load(open(sys.argv[1]))["seconds"]["bake"])' "$1"; }
for threads in 1 "$(nproc)"; do
  common=(-q --threads "$threads" bake "$work/low.obj" --high "$work/high.obj" --size "$size" --bits 32 --gutter 0
          --cage-offset "$cage" --max-front "$cage" --max-rear "$reach")
  "$build/cli/texmap" "${common[@]}" -o "$work/t" --maps normal --space object --report "$work/n.json" >/dev/null
  "$build/cli/texmap" "${common[@]}" -o "$work/t" --maps ao --ao-rays "$ao_rays" --report "$work/a.json" >/dev/null
  [ -f "$work/t_position.exr" ] || "$build/cli/texmap" "${common[@]}" -o "$work/t" --maps position >/dev/null
  err=$("$build/tests/texmap_normal_map_error" "$work/t_normal.exr" "$work/t_position.exr")
  printf '| texmap | %s | %s | %s | %s |\n' "$threads" "$(seconds "$work/n.json")" "$(seconds "$work/a.json")" "$err"
done
if ! command -v blender >/dev/null; then
  printf '| Blender 3.4 Cycles | - | - | - | not installed (Debian package blender) |\n'
  exit 0
fi
out=$(blender -b --factory-startup -noaudio --python "$here/blender_bake.py" -- "$work/low.obj" "$work/high.obj" \
      "$work/b" "$size" "$cage" "$reach" "$ao_rays" 2>&1 | grep '^BLENDER' || true)
probe=$(grep '^BLENDER_PROBE' <<<"$out" || echo "BLENDER_PROBE none")
if grep -q BLENDER_BROKEN <<<"$out" || ! grep -q BLENDER_STEPS <<<"$out"; then
  printf '| Blender 3.4 Cycles | all | - | - | unusable: its UV bake of the low mesh onto itself wrote no texel (%s) |\n' \
    "${probe#BLENDER_PROBE }"
  exit 0
fi
read -r _ _ _ _ bn _ ba <<<"$(grep '^BLENDER_STEPS' <<<"$out")"
err=$("$build/tests/texmap_normal_map_error" "$work/b_normal.exr" "$work/t_position.exr")
printf '| Blender 3.4 Cycles | all | %s | %s | %s |\n' "$bn" "$ba" "$err"
