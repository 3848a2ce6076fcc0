#!/usr/bin/env bash
# texmap patch on every one of OpenSubdiv's regression shapes (regression/shapes/*.h in Debian's opensubdiv source
# package: about 120 cages with creases, holes, boundary rules, poles and non-manifold cases), as a user would run it.
# Prints one table row per shape: exit status, seconds, peak MB, faces in and out, faces without a surface (holes),
# whether the tolerance was reached, and the first message when the cage is refused.
# Usage: tests/bench/opensubdiv_shapes.sh [BUILD_DIR] [TOLERANCE] [SHAPES_DIR]
#   SHAPES_DIR: a folder of the extracted .obj shapes; by default the source package is fetched with
#   `apt-get source --download-only opensubdiv` (needs a deb-src entry) into a temporary folder.
set -euo pipefail
build=${1:-build}
tol=${2:-0.01}
shapes=${3:-}
[ -x /usr/bin/time ] || { echo "opensubdiv_shapes: needs /usr/bin/time (Debian package 'time')" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -z "$shapes" ]; then
  (cd "$work" && apt-get source --download-only opensubdiv >/dev/null 2>&1) ||
    { echo "opensubdiv_shapes: apt-get source opensubdiv failed (add a deb-src entry, or pass SHAPES_DIR)" >&2; exit 1; }
  tar -xf "$work"/opensubdiv_*.orig.tar.* -C "$work"
  shapes=$work/shapes
  mkdir -p "$shapes"
  # Each header holds one C++ string literal (after `std::string`): the shape's OBJ text with its `t` tags.
  python3 - "$work"/opensubdiv-*/regression/shapes "$shapes" <<'EOF'
import ast, glob, os, re, sys
for f in sorted(glob.glob(os.path.join(sys.argv[1], '*.h'))):
    txt = open(f).read()
    i = txt.find('std::string')
    if i < 0:
        continue
    parts = re.findall(r'"((?:[^"\\]|\\.)*)"', txt[i:])
    open(os.path.join(sys.argv[2], os.path.basename(f)[:-2] + '.obj'), 'w').write(''.join(ast.literal_eval('"' + p + '"') for p in parts))
EOF
fi
printf '| shape | exit | s | peak MB | faces in | faces out | without surface | tolerance reached | message |\n|---|---|---|---|---|---|---|---|---|\n'
for f in "$shapes"/*.obj; do
  name=$(basename "$f" .obj)
  set +e
  /usr/bin/time -f "%e %M" -o "$work/t" "$build/cli/texmap" patch "$f" -o "$work/out.obj" --tolerance "$tol" --report "$work/r.json" >"$work/log" 2>&1
  rc=$?
  set -e
  read -r s kb < "$work/t" || true
  [ "$rc" -ne 0 ] && s=$(tail -1 "$work/t" | cut -d' ' -f1) kb=$(tail -1 "$work/t" | cut -d' ' -f2)
  if [ "$rc" -eq 0 ]; then
    row=$(python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['patch']; print(p['faces_in'], '|', p['faces_out'], '|', p.get('faces_without_surface', 0), '|', p['tolerance_reached'])" "$work/r.json")
    msg=""
  else
    row="| | |"
    msg=$(grep -m1 "error" "$work/log" | cut -c1-120 | tr '|' '/')
  fi
  printf '| %s | %d | %s | %.0f | %s | %s |\n' "$name" "$rc" "$s" "$(echo "$kb / 1024" | bc -l)" "$row" "$msg"
done
