#!/usr/bin/env bash
# Hypertexture sizes: triangles, time and peak memory of `texmap hypertexture` for several facet sizes.
# Usage: tests/bench/bench_hypertexture.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '| --size | --distance | triangles | seconds | peak MB | closed | self-intersecting |\n|---|---|---|---|---|---|---|\n'
for s in 0.1 0.05 0.025 0.0125; do
  dist=$(echo "$s / 8" | bc -l)
  "$build/cli/texmap" -q hypertexture -o "$tmp/h.ply" --size "$s" --distance "$dist" --amplitude 0.3 --report "$tmp/r.json"
  python3 -c "import json; j = json.load(open('$tmp/r.json')); print('| %s | %.4f | %d | %.2f | %.0f | %s | %s |' % ('$s', $dist, j['faces'], j['seconds'], j['peak_memory_mb'], j['closed'], j['self_intersecting']))"
done
