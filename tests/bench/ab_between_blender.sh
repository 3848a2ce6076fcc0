#!/usr/bin/env bash
# Two texmap builds side by side in the whole-job bench's conditions: texmap A, Blender, texmap B, Blender, ... on the
# same 2M-triangle sphere, each tool writing over its previous output as bench_vs_blender.sh does (Blender's run
# between fills the page cache with its own output, as it does there). Prints each run's wall seconds and the medians;
# with STAGES=1, `--report`'s write-stage seconds instead (the wall time then includes the report's UV analysis);
# with STAGES=all, the medians of the wall time (with `--report`) and of every stage's seconds (parse, build,
# project, write), one row per build.
# How the README's write-behind figures were measured.
#   tests/bench/ab_between_blender.sh OLD_TEXMAP NEW_TEXMAP [RUNS] [TRIANGLES]
# e.g. tests/bench/ab_between_blender.sh /tmp/texmap_old build/cli/texmap 4   (needs Debian's blender package)
set -euo pipefail
[ $# -ge 2 ] || { sed -n 2,10p "$0" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
A=$1 B=$2 RUNS=${3:-4} TRI=${4:-2000000}
command -v blender >/dev/null || { echo "ab_between_blender: install Debian's blender package first" >&2; exit 1; }
samples=$(dirname "$(dirname "$B")")/tests/texmap_make_samples
[ -x "$samples" ] || samples=build/tests/texmap_make_samples
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
"$samples" --sphere "$TRI" "$W/in.obj" >/dev/null
for ((i = 0; i < RUNS; ++i)); do
  for side in A B; do
    bin=$A
    [ $side = B ] && bin=$B
    s=$(date +%s.%N)
    if [ "${STAGES:-0}" = all ]; then
      "$bin" -q project "$W/in.obj" -o "$W/$side.obj" --onto sphere --report "$W/r.json"
      e=$(date +%s.%N)
      echo "$side $(echo "$e - $s" | bc -l) $(python3 -c "import json; r = json.load(open('$W/r.json')); s, t = r['read_seconds'], r['seconds']
print(s['parse'], s['build'], t['project'], t['write'])")" >> "$W/rows"
    elif [ "${STAGES:-0}" = 1 ]; then
      "$bin" -q project "$W/in.obj" -o "$W/$side.obj" --onto sphere --report "$W/r.json"
      echo "$side $(python3 -c "import json; print(json.load(open('$W/r.json'))['seconds']['write'])")" >> "$W/rows"
    else
      "$bin" -q project "$W/in.obj" -o "$W/$side.obj" --onto sphere
      e=$(date +%s.%N)
      echo "$side $(echo "$e - $s" | bc -l)" >> "$W/rows"
    fi
    blender -b --factory-startup -noaudio --python "$here/blender_sphere_project.py" -- "$W/in.obj" "$W/b.obj" >/dev/null 2>&1
  done
done
if cmp -s "$W/A.obj" "$W/B.obj"; then echo "outputs: identical"; else echo "outputs: DIFFER"; fi
kind=wall
[ "${STAGES:-0}" = 1 ] && kind=write
[ "${STAGES:-0}" = all ] && kind=all
python3 - "$W/rows" "$kind" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
if sys.argv[2] == "all":
    print("| build | runs | wall s (with --report) | parse s | build s | project s | write s |")
    print("|---|---|---|---|---|---|---|")
    for side in ("A", "B"):
        r = [[float(v) for v in x[1:]] for x in rows if x[0] == side]
        print(f"| {side} | {len(r)} | " + " | ".join(f"{statistics.median(c):.3f}" for c in zip(*r)) + " |")
    sys.exit(0)
what = "wall s" if sys.argv[2] == "wall" else "write stage s"
print(f"| build | {what}, runs (the first a new output) | median s |")
print("|---|---|---|")
for side in ("A", "B"):
    r = [float(x[1]) for x in rows if x[0] == side]
    print(f"| {side} | {' / '.join(f'{t:.2f}' for t in r)} | {statistics.median(r):.2f} |")
PY
