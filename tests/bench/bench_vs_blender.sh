#!/usr/bin/env bash
# Whole job side by side, in one run: read a ~2M-triangle sphere OBJ, sphere-project it, write OBJ;
# texmap project against Blender 3.4 headless (Debian's blender package). Prints wall time, peak memory and ratios.
# Usage: tests/bench/bench_vs_blender.sh [BUILD_DIR] [TRIANGLES] [RUNS]
# PAUSE=S: sleep S seconds before each program's run, so each starts on memory the VM has handed back to its host
# (cold, as a job on an idle machine; see tests/bench/ab_stages.sh). Unset: each starts as the other's memory is
# freed (warm for Blender, which follows texmap's 0.3 GB; for texmap, which follows Blender's 2 GB, nearly cold:
# measured 0.82-1.22 s right after a 2 GB process against 0.70-0.74 s right after itself).
# WARMUP=1: each program runs once, untimed, right before its timed run, so each starts on the memory it has just
# freed itself (the same state for both; as a job that follows the same job on a farm node).
# TURNED=1: the sphere turned and moved off the origin (texmap_make_samples --turned), as a scan lies in its file:
# the projection's axis then passes through two faces, which texmap splits at the poles.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
tri=${2:-2000000}
runs=${3:-3}
command -v blender >/dev/null || { echo "bench_vs_blender: install Debian's blender package first" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "bench_vs_blender: needs /usr/bin/time (Debian package 'time')" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
turned=()
[ "${TURNED:-0}" != 1 ] || turned=(--turned)
"$build/tests/texmap_make_samples" --sphere "$tri" "$work/in.obj" "${turned[@]}"
echo "input: $(du -m "$work/in.obj" | cut -f1) MB, $tri triangles (target)${turned:+, turned off the axis}"
# The sample is written past the page cache (--direct-write's default on local disks): read once here, so that
# texmap's first run finds it in the cache as every later run of either program does (the one before read it), and not
# on the disk (row 1 was 0.1-0.2 s slower than the rows after it in 4 of 5 runs of this script).
cat "$work/in.obj" >/dev/null
measure() {  # prints "seconds peak_mb"
  /usr/bin/time -f "%e %M" -o "$work/t" "$@" >"$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
  awk '{printf "%s %.0f\n", $1, $2 / 1024}' "$work/t"
}
texmap_job=("$build/cli/texmap" -q project "$work/in.obj" -o "$work/t.obj" --onto sphere)
blender_job=(blender -b --factory-startup -noaudio --python "$here/blender_sphere_project.py" -- "$work/in.obj" "$work/b.obj")
printf '| run | texmap s | texmap peak MB | Blender s | Blender peak MB | time ratio | memory ratio |\n|---|---|---|---|---|---|---|\n'
for r in $(seq 1 "$runs"); do
  [ -z "${PAUSE:-}" ] || sleep "$PAUSE"
  [ "${WARMUP:-0}" != 1 ] || "${texmap_job[@]}" >/dev/null 2>&1
  read -r ts tm < <(measure "${texmap_job[@]}")
  [ -z "${PAUSE:-}" ] || sleep "$PAUSE"
  [ "${WARMUP:-0}" != 1 ] || "${blender_job[@]}" >/dev/null 2>&1
  read -r bs bm < <(measure "${blender_job[@]}")
  printf '| %d | %s | %s | %s | %s | %.3f | %.3f |\n' "$r" "$ts" "$tm" "$bs" "$bm" "$(echo "$ts / $bs" | bc -l)" "$(echo "$tm / $bm" | bc -l)"
done
grep BLENDER_STEPS "$work/log" || true
