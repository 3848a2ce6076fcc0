#!/usr/bin/env bash
# texmap's per-corner tangent frames (texmap bump's and bake's) against the MikkTSpace reference (npm's mikktspace,
# WebAssembly, under node): the largest angle between the tangents and the sign disagreements, on a lat-long sphere and
# on a plane strip with a mirrored half. Exits 1 beyond 1e-3 rad or on any sign disagreement, 77 (skipped) when
# node or the npm registry is not there. Needs node and the npm registry.
# Usage: tests/bench/mikktspace_compare.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
command -v node >/dev/null && command -v npm >/dev/null || { echo "mikktspace_compare: no node/npm: skipped"; exit 77; }
npm install --silent --no-audit --no-fund mikktspace@1.1.1 >/dev/null 2>&1 || { echo "mikktspace_compare: npm install failed: skipped"; exit 77; }
"$build/tests/texmap_tangent_frames" > sphere.txt
"$build/tests/texmap_tangent_frames" plane > plane.txt
cp "$here/mikktspace_compare.js" .
node mikktspace_compare.js "$work"
