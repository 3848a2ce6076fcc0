#!/usr/bin/env bash
# Several texmap builds (or wrappers, e.g. a script that runs one build with --direct-write off) in the whole-job
# bench's conditions, round robin: Blender, texmap 1, Blender, texmap 2, ... on the same 2M-triangle sphere, so every
# texmap run starts right after Blender's 2 GB are freed, as in bench_vs_blender.sh. Prints each build's wall seconds
# and their median. ab_between_blender.sh does two builds (with stage figures); this one any number, each after a
# Blender run of its own. How the README's --direct-write and write-size comparisons were measured.
#   tests/bench/ab_many_between_blender.sh RUNS TEXMAP... [-- TRIANGLES]
# e.g. tests/bench/ab_many_between_blender.sh 6 /tmp/texmap_old build/cli/texmap   (needs Debian's blender package)
set -euo pipefail
[ $# -ge 2 ] || { sed -n 2,8p "$0" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
RUNS=$1
shift
bins=()
TRI=2000000
while [ $# -gt 0 ]; do
  if [ "$1" = -- ]; then TRI=${2:-$TRI}; break; fi
  bins+=("$1")
  shift
done
command -v blender >/dev/null || { echo "ab_many_between_blender: install Debian's blender package first" >&2; exit 1; }
samples=build/tests/texmap_make_samples
[ -x "$samples" ] || { echo "ab_many_between_blender: run from the project's root after a build ($samples)" >&2; exit 1; }
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$samples" --sphere "$TRI" "$W/in.obj" >/dev/null
for ((i = 0; i < RUNS; ++i)); do
  for j in "${!bins[@]}"; do
    blender -b --factory-startup -noaudio --python "$here/blender_sphere_project.py" -- "$W/in.obj" "$W/b.obj" >/dev/null 2>&1
    s=$(date +%s.%N)
    "${bins[$j]}" -q project "$W/in.obj" -o "$W/o$j.obj" --onto sphere
    e=$(date +%s.%N)
    echo "$j $(echo "$e - $s" | bc -l)" >> "$W/rows"
  done
done
for j in "${!bins[@]}"; do
  cmp -s "$W/o0.obj" "$W/o$j.obj" || echo "outputs of ${bins[0]} and ${bins[$j]} differ"
done
printf '| build | wall s, runs (sorted) | median s |\n|---|---|---|\n'
for j in "${!bins[@]}"; do
  awk -v j="$j" '$1 == j { print $2 }' "$W/rows" | sort -n | awk -v name="${bins[$j]}" '
    { v[NR] = $1; row = row (NR > 1 ? " / " : "") sprintf("%.2f", $1) }
    END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "| %s | %s | %.3f |\n", name, row, m }'
done
