#!/usr/bin/env bash
# Many small assets: texmap batch (one process) against one texmap process per asset, and the Snakemake workflow of
# tests/workflow with 1 and 2 cores. Every run projects the same N assets (the samples in data/, repeated) with the
# same options and writes an 800x400 PNG preview of each (the image module: loaded once by batch, once per asset
# otherwise; the workflow runs the preview as its own rule). Prints total seconds and the per-asset time, measured
# side by side in one run.
# Usage: tests/bench/bench_batch.sh [BUILD_DIR] [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build}" && pwd)
n=${2:-100}
texmap=$build/cli/texmap
data=$(cd "$here/../../data" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
samples=("sphere.obj --onto sphere" "torus.off --onto cylinder" "cube.obj --onto box" "cylinder.ply --onto cylinder"
         "creased_cube.obj --onto sphere")
echo "name,input,options" > "$work/assets.csv"
: > "$work/jobs.jsonl"
: > "$work/commands.sh"
for i in $(seq 1 "$n"); do
  s=${samples[$(( (i - 1) % ${#samples[@]} ))]}
  file=${s%% *}
  opts=${s#* }
  echo "a$i,$data/$file,$opts" >> "$work/assets.csv"
  python3 -c 'import json,sys; print(json.dumps({"command": "project", "args": [sys.argv[1], "-o", sys.argv[2]] + sys.argv[3].split() + ["--report", sys.argv[4]]}))' \
    "$data/$file" "$work/batch/a$i.obj" "$opts --preview $work/batch/a$i.png" "$work/batch/a$i.json" >> "$work/jobs.jsonl"
  echo "$texmap -q project $data/$file -o $work/procs/a$i.obj $opts --preview $work/procs/a$i.png --report $work/procs/a$i.json" >> "$work/commands.sh"
done
mkdir -p "$work/batch" "$work/procs"
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc -l; }
row() { printf '| %s | %.2f | %.1f |\n' "$1" "$2" "$(echo "$2 * 1000 / $n" | bc -l)"; }
printf '| %d assets | total s | per asset ms |\n|---|---|---|\n' "$n"
row "texmap batch (one process)" "$(seconds "$texmap" -q batch --manifest "$work/jobs.jsonl" --results "$work/batch.jsonl")"
row "texmap batch --jobs 2" "$(seconds "$texmap" -q batch --manifest "$work/jobs.jsonl" --results "$work/batch2.jsonl" --jobs 2)"
row "one texmap process per asset" "$(seconds bash "$work/commands.sh")"
if command -v snakemake > /dev/null; then
  for cores in 1 2; do
    row "snakemake --cores $cores" "$(seconds snakemake -s "$here/../workflow/Snakefile" --directory "$work/smk$cores" --cores "$cores" \
      --config assets="$work/assets.csv" texmap="$texmap")"
  done
fi
cmp -s "$work/batch/a1.obj" "$work/procs/a1.obj" || { echo "bench_batch: batch and process outputs differ"; exit 1; }
