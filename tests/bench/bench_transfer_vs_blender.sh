#!/usr/bin/env bash
# UV transfer side by side, in one run: a 10k-triangle cage with sphere UVs onto a ~2M-triangle scan (a finer
# sphere), texmap project --onto mesh against Blender 3.4's Data Transfer modifier (UVs, nearest face interpolated),
# headless, both reading and writing OBJ. Prints wall time, peak memory, ratios, and how far the two results differ.
# Usage: tests/bench/bench_transfer_vs_blender.sh [BUILD_DIR] [SCAN_TRIANGLES] [CAGE_TRIANGLES] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
scan_tri=${2:-2000000}
cage_tri=${3:-10000}
runs=${4:-2}
command -v blender >/dev/null || { echo "bench_transfer_vs_blender: install Debian's blender package first" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "bench_transfer_vs_blender: needs /usr/bin/time (Debian package 'time')" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/tests/texmap_make_samples" --sphere "$scan_tri" "$work/scan.obj"
"$build/tests/texmap_make_samples" --sphere "$cage_tri" "$work/cage_plain.obj"
"$build/cli/texmap" -q project "$work/cage_plain.obj" -o "$work/cage.obj" --onto sphere
echo "scan: $(du -m "$work/scan.obj" | cut -f1) MB, $scan_tri triangles; cage: $cage_tri triangles with sphere UVs"
measure() {  # prints "seconds peak_mb"
  /usr/bin/time -f "%e %M" -o "$work/t" "$@" >"$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
  awk '{printf "%s %.0f\n", $1, $2 / 1024}' "$work/t"
}
printf '| run | texmap s | texmap peak MB | Blender s | Blender peak MB | time ratio | memory ratio |\n|---|---|---|---|---|---|---|\n'
for r in $(seq 1 "$runs"); do
  read -r ts tm < <(measure "$build/cli/texmap" -q project "$work/scan.obj" -o "$work/t.obj" --onto mesh --target "$work/cage.obj" --target-seams extend)
  read -r bs bm < <(measure blender -b --factory-startup -noaudio --python "$here/blender_data_transfer.py" -- "$work/cage.obj" "$work/scan.obj" "$work/b.obj")
  printf '| %d | %s | %s | %s | %s | %.3f | %.3f |\n' "$r" "$ts" "$tm" "$bs" "$bm" "$(echo "$ts / $bs" | bc -l)" "$(echo "$tm / $bm" | bc -l)"
done
grep BLENDER_STEPS "$work/log" || true
read -r ss sm < <(measure "$build/cli/texmap" -q project "$work/scan.obj" -o "$work/s.obj" --onto mesh --target "$work/cage.obj" --report "$work/s.json")
echo "texmap with --target-seams split (the default): $ss s, $sm MB; $(grep -o '"target_seam_faces_split": [0-9]*' "$work/s.json")"
python3 "$here/compare_uvs.py" "$work/t.obj" "$work/b.obj"
