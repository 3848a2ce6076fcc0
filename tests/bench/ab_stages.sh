#!/usr/bin/env bash
# Two texmap builds side by side on one input, alternating (A B B A A B ...), the output removed before each run: the
# medians of each stage's seconds from `--report` (read, project, write) and of the wall time. How the README's
# "before -> after" stage figures are measured; the machines are noisy, so only runs of one invocation are compared.
#   tests/bench/ab_stages.sh OLD_TEXMAP NEW_TEXMAP INPUT.obj RUNS [project options...]
# e.g. tests/bench/ab_stages.sh /tmp/texmap_old build/cli/texmap /tmp/in.obj 8 --onto sphere --via normal
# (INPUT: e.g. `build/tests/texmap_make_samples --sphere 2000000 /tmp/in.obj`). Also checks the outputs are identical.
# REPLACE=1: each run writes over the previous run's output (as a re-run job does) instead of a removed one.
# PAUSE=S: sleep S seconds before each run. On these VMs memory freed by a process goes back to the host within a few
# seconds (virtio_balloon's free page reporting, 2 s in Linux), and a page touched first after that costs about twice:
# PAUSE=3 measures each run as a fresh farm job on an idle machine sees it (cold), PAUSE unset right after the
# previous run (warm, as in bench_vs_blender.sh, where texmap starts as Blender's 2 GB are freed).
set -euo pipefail
[ $# -ge 4 ] || { sed -n 2,8p "$0" >&2; exit 2; }
A=$1 B=$2 IN=$3 RUNS=$4
shift 4
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
for ((i = 0; i < RUNS; ++i)); do
  # A B, then B A: the second run of a pair was measured slower whichever build it was (0.10 s of the mesh build,
  # medians of 10), so each build takes each place equally often.
  order="A B"
  ((i % 2 == 0)) || order="B A"
  for side in $order; do
    bin=$A
    [ $side = B ] && bin=$B
    [ "${REPLACE:-0}" = 1 ] || rm -f "$W/$side.obj"
    rm -f "$W/$side.json"
    [ -z "${PAUSE:-}" ] || sleep "$PAUSE"
    s=$(date +%s.%N)
    "$bin" -q project "$IN" -o "$W/$side.obj" --report "$W/$side.json" "$@"
    e=$(date +%s.%N)
    # (read_seconds: the read's parse and build parts; "nan" from a build older than them)
    python3 -c "import json,sys; r=json.load(open('$W/$side.json')); j=r['seconds']; p=r.get('read_seconds', {}); print('$side', j['read'], p.get('parse', 'nan'), p.get('build', 'nan'), j['project'], j['write'], $e - $s)" >> "$W/rows"
  done
done
if cmp -s "$W/A.obj" "$W/B.obj"; then echo "outputs: identical"; else echo "outputs: DIFFER"; fi
python3 - "$W/rows" "$RUNS" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
print(f"| build | runs | read s | (parse s | build s) | project s | write s | wall s (with --report) |")
print("|---|---|---|---|---|---|---|---|")
for side in ("A", "B"):
    r = [list(map(float, x[1:])) for x in rows if x[0] == side]
    med = [statistics.median(c) for c in zip(*r)]
    print(f"| {side} | {len(r)} | " + " | ".join(f"{m:.3f}" for m in med) + " |")
PY
