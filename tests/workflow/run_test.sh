#!/usr/bin/env bash
# CI test of the Snakemake workflow on the samples in data/ with --cores 2: one broken asset fails alone with
# texmap's message while the others finish (--keep-going); without it, the whole workflow runs to its summary.
# Usage: tests/workflow/run_test.sh TEXMAP_BINARY
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
data=$(cd "$here/../../data" && pwd)
texmap=$1
command -v snakemake > /dev/null || { echo "workflow test: snakemake is not installed (Debian package snakemake; ./setup.sh installs it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n' > "$work/broken.obj"
good="name,input,options
sphere,$data/sphere.obj,--onto sphere
torus,$data/torus.off,--onto cylinder
cube,$data/cube.obj,--onto box
cylinder,$data/cylinder.ply,--onto cylinder
creased,$data/creased_cube.obj,--onto sphere --max-uv-error 0.01"
printf '%s\nbroken,%s,--onto sphere\n' "$good" "$work/broken.obj" > "$work/with_broken.csv"
printf '%s\n' "$good" > "$work/assets.csv"
# 1. With the broken asset: snakemake fails, texmap's message names the file, every good asset is done.
set +e
snakemake -s "$here/Snakefile" --directory "$work/a" --cores 2 --keep-going --config assets="$work/with_broken.csv" texmap="$texmap" \
  > "$work/a.log" 2>&1
rc=$?
set -e
[ "$rc" -ne 0 ] || { cat "$work/a.log"; echo "workflow test: a broken asset did not fail"; exit 1; }
grep -q "texmap: error: .*broken.obj.*not finite" "$work/a.log" || { cat "$work/a.log"; echo "workflow test: texmap's message is missing"; exit 1; }
for a in sphere torus cube cylinder creased; do
  [ -s "$work/a/meshes/$a.obj" ] && [ -s "$work/a/reports/$a.json" ] && [ -s "$work/a/previews/$a.png" ] ||
    { cat "$work/a.log"; echo "workflow test: $a was not finished"; exit 1; }
done
[ ! -e "$work/a/meshes/broken.obj" ] || { echo "workflow test: a half-written output of the broken asset"; exit 1; }
# 2. The good assets alone: the summary gathers one line per asset, each a success.
snakemake -s "$here/Snakefile" --directory "$work/b" --cores 2 --config assets="$work/assets.csv" texmap="$texmap" > "$work/b.log" 2>&1 ||
  { cat "$work/b.log"; exit 1; }
python3 - "$work/b/summary.json" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1]))["assets"]
assert [r["asset"] for r in rows] == sorted(["sphere", "torus", "cube", "cylinder", "creased"]), rows
assert all(r["exit_code"] == 0 and r["faces"] > 0 for r in rows), rows
print("workflow: ok,", len(rows), "assets")
PY
