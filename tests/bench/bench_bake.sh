#!/usr/bin/env bash
# texmap bake on a 1M-triangle high mesh (a sphere) onto a 5k-triangle low mesh with sphere UVs, at SIZE x SIZE:
# texels per second for each map, one thread and all cores, with peak memory (one process per row).
# Usage: tests/bench/bench_bake.sh [BUILD_DIR] [HIGH_TRIANGLES] [LOW_TRIANGLES] [SIZE]
set -euo pipefail
build=${1:-build}
high_tri=${2:-1000000}
low_tri=${3:-5000}
size=${4:-2048}
[ -x /usr/bin/time ] || { echo "bench_bake: needs /usr/bin/time (Debian package 'time')" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/tests/texmap_make_samples" --sphere "$high_tri" "$work/high.obj"
"$build/tests/texmap_make_samples" --sphere "$low_tri" "$work/low_plain.obj"
"$build/cli/texmap" -q project "$work/low_plain.obj" -o "$work/low.obj" --onto sphere
cores=$(nproc)
printf 'high %s triangles, low %s triangles, %sx%s texels\n\n' "$high_tri" "$low_tri" "$size" "$size"
printf '| maps | threads | bake s | texels covered | Mtexels/s | peak MB |\n|---|---|---|---|---|---|\n'
for maps in height normal position "ao --ao-rays 16"; do
  for threads in 1 "$cores"; do
    # shellcheck disable=SC2086
    /usr/bin/time -f "%M" -o "$work/mem" "$build/cli/texmap" -q --threads "$threads" bake "$work/low.obj" --high "$work/high.obj" \
      -o "$work/b" --maps $maps --size "$size" --report "$work/r.json" >/dev/null
    python3 - "$work/r.json" "$work/mem" "${maps%% *}" "$threads" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
mem = int(open(sys.argv[2]).read().split()[-1]) / 1024
s = j["seconds"]["bake"]
n = j["bake"]["texels_covered"]
print("| %s | %s | %.2f | %d | %.2f | %.0f |" % (sys.argv[3], sys.argv[4], s, n, n / s / 1e6, mem))
PY
  done
done
