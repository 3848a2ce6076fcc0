#!/usr/bin/env bash
# Puts the Khronos glTF Validator (npm gltf-validator, one pinned version for every script that uses it) and
# gltf_validate.js into DIR, so `node DIR/gltf_validate.js FILE...` runs it. Exits 1, saying why on stderr, without
# node, npm or the registry (callers skip then).
#   tests/tools/gltf_validator_setup.sh DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dir=$1
command -v node >/dev/null && command -v npm >/dev/null || { echo "no node/npm" >&2; exit 1; }
(cd "$dir" && npm install --silent --no-audit --no-fund gltf-validator@2.0.0-dev.3.10 >/dev/null 2>&1) || { echo "npm install failed" >&2; exit 1; }
cp "$here/gltf_validate.js" "$dir/"
