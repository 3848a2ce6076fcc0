#!/usr/bin/env bash
# Real public meshes through the CLI: every mesh, point cloud and polygon soup of Debian's libcgal-demo data (154
# files: scans, CAD parts, files with comments and colours), OpenSCAD's STL test files and assimp's test models (OBJ,
# OFF, PLY, STL, glTF and GLB from many exporters, valid and deliberately broken), through info, five projections,
# refinement, displace, bump, envmap, solid, preview, patch, bake and conversion to PLY, Draco, GLB and OBJ; and
# Blender's studio-light and add-on images through lookup, envmap, displace, bump and preview.
# Each run must exit 0, or 1/2 with "texmap: error: " on stderr and no output file left behind; a signal, another
# exit code, a silent failure or a half-written output fails the sweep. So does any GLB it wrote that the Khronos
# glTF Validator finds an error or a warning in (from a glTF scene: one its input does not have), an OBJ whose
# positions, face corners, UVs or normals differ from the OFF or OBJ it was converted from (tests/real/same_values.py),
# a PLY that converts to an OBJ with other values, or a map whose texels texmap reads otherwise than the file stores
# them (tests/real/same_texels.py). Prints the count of each exit code and every distinct error message; exits 1 on
# any failure.
#   tests/real/sweep.sh [BUILD_DIR]       (needs Debian's libcgal-demo, openscad-testing-data, assimp-testmodels
#                                         and blender; SWEEP_ONLY=REGEX keeps the files whose path matches;
#                                         two halves run at once, see SWEEP_PART)
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
T=$(cd "$build" && pwd)/cli/texmap
H=$here/../../data/height.png
cgal=/usr/share/doc/libcgal-demo/data.tar.gz
scad=/usr/share/openscad/testdata/stl
[ -f "$cgal" ] || { echo "sweep: install Debian's libcgal-demo first" >&2; exit 1; }
[ -d "$scad" ] || { echo "sweep: install Debian's openscad-testing-data first" >&2; exit 1; }
assimp=/usr/share/assimp/models
[ -d "$assimp" ] || { echo "sweep: install Debian's assimp-testmodels first" >&2; exit 1; }
[ -d /usr/share/blender/datafiles/studiolights ] || { echo "sweep: install Debian's blender (its blender-data images) first" >&2; exit 1; }
# Two halves of the files at once on a machine with two cores or more (each file's runs are short, mostly start-up):
# SWEEP_PART=K/N runs the files (and maps) whose place in the sorted list is K modulo N; both halves' output is
# printed, and the sweep fails when either does.
if [ -z "${SWEEP_PART:-}" ] && [ "$(nproc)" -ge 2 ]; then
  logs=$(mktemp -d)
  SWEEP_PART=0/2 bash "$0" "$build" > "$logs/0" 2>&1 &
  p0=$!
  SWEEP_PART=1/2 bash "$0" "$build" > "$logs/1" 2>&1 &
  p1=$!
  wait $p0; r0=$?
  wait $p1; r1=$?
  echo "== part 1 of 2"; cat "$logs/0"; echo "== part 2 of 2"; cat "$logs/1"
  rm -rf "$logs"
  [ $r0 -eq 0 ] && [ $r1 -eq 0 ]
  exit $?
fi
part=${SWEEP_PART:-0/1}
# The items of a sorted list (stdin) that fall to this part.
mine() { awk -v k="${part%/*}" -v n="${part#*/}" '(NR - 1) % n == k'; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar xzf "$cgal" -C "$work"
mkdir -p "$work/out" "$work/glb" "$work/glb_scene"
: > "$work/scene_pairs"
failures=0
nglb=0 nvalues=0 nskipped=0 nply=0 nply_split=0
: > "$work/codes"
: > "$work/errors"
# run NAME OUTPUT COMMAND...: OUTPUT is the file the command would write ('-' for none).
run() {
  local name=$1 output=$2
  shift 2
  [ "$output" = - ] || rm -f "$output"
  timeout 300 "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  echo "$rc" >> "$work/codes"
  if [ "$rc" -gt 2 ]; then
    echo "FAIL (exit $rc) $name: $*"; tail -3 "$work/stderr"; failures=$((failures + 1))
  elif [ "$rc" -ne 0 ]; then
    if ! grep -q "^texmap: error: " "$work/stderr"; then
      echo "FAIL (exit $rc without a message) $name: $*"; failures=$((failures + 1))
    fi
    if [ "$output" != - ] && [ -e "$output" ]; then
      echo "FAIL (exit $rc left $output) $name: $*"; failures=$((failures + 1))
    fi
    grep -m1 "^texmap: error: " "$work/stderr" | sed "s|$work/||; s|/usr/share/openscad/testdata/||" >> "$work/errors"
  fi
}
o=$work/out
files=$(find "$work/data" "$scad" "$assimp" -type f \( -iname "*.off" -o -iname "*.obj" -o -iname "*.ply" -o -iname "*.stl" \
  -o -iname "*.gltf" -o -iname "*.glb" \) | sort | grep -E "${SWEEP_ONLY:-.}" | mine)
for f in $files; do
  b=$(basename "$f")
  run "$b info" - "$T" info "$f"
  grep -E "^(vertices|faces) " "$work/stdout" > "$work/counts0"
  for s in sphere cylinder box plane torus; do run "$b $s" "$o/p.obj" "$T" -q project "$f" -o "$o/p.obj" --onto $s; done
  run "$b via normal" "$o/p.obj" "$T" -q project "$f" -o "$o/p.obj" --onto sphere --via normal
  run "$b via centroid" "$o/p.obj" "$T" -q project "$f" -o "$o/p.obj" --onto cylinder --via centroid --axis auto
  run "$b refine" "$o/p.obj" "$T" -q project "$f" -o "$o/p.obj" --onto sphere --max-uv-error 1e-3 --max-faces 400000
  for e in ply drc glb obj; do run "$b to $e" "$o/c.$e" "$T" -q convert "$f" "$o/c.$e"; done
  # What OBJ wrote reads back with the input's vertex and face counts (no element lost or added on the way); PLY
  # the same faces (its vertices split where corners differ in UV or normal, which the values below check).
  for e in ply obj; do
    [ -f "$o/c.$e" ] || continue
    "$T" info "$o/c.$e" 2>/dev/null | grep -E "^(vertices|faces) " > "$work/counts1"
    if [ $e = ply ]; then
      grep -v "^vertices " "$work/counts0" > "$work/want"; sed -i '/^vertices /d' "$work/counts1"
    else
      cp "$work/counts0" "$work/want"
    fi
    if ! cmp -s "$work/want" "$work/counts1"; then
      echo "FAIL ($e reads back other counts) $b: $(tr '\n' ' ' < "$work/counts0") against $(tr '\n' ' ' < "$work/counts1")"
      failures=$((failures + 1))
    fi
  done
  # Values: the OBJ written from an OFF or OBJ file holds its positions bit for bit and each face's corners (with
  # their UVs and normals), read by a parser of the sweep's own (same_values.py); the PLY written from any file
  # converts to an OBJ with those same values (byte for byte where nothing was split and there are no groups).
  if [ -f "$o/c.obj" ]; then
    case "$f" in
      *.off | *.obj | *.OFF | *.OBJ)
        python3 "$here/same_values.py" "$f" "$o/c.obj" > "$work/values" 2>&1
        case $? in
          0) nvalues=$((nvalues + 1)) ;;
          3) nskipped=$((nskipped + 1)) ;;
          *) echo "FAIL (values) $(cat "$work/values")"; failures=$((failures + 1)) ;;
        esac ;;
    esac
    if [ -f "$o/c.ply" ]; then
      rm -f "$o/c_ply.obj"
      if ! "$T" -q convert "$o/c.ply" "$o/c_ply.obj" 2> "$work/stderr"; then
        echo "FAIL (PLY round trip) $b: its PLY does not read back"; head -2 "$work/stderr"; failures=$((failures + 1))
      elif cmp -s "$o/c.obj" "$o/c_ply.obj"; then
        nply=$((nply + 1))
      else
        python3 "$here/same_values.py" "$o/c.obj" "$o/c_ply.obj" > "$work/values"
        case $? in
          0) nply=$((nply + 1)) nply_split=$((nply_split + 1)) ;;
          3) ;;
          *) echo "FAIL (PLY round trip) $(cat "$work/values")"; failures=$((failures + 1)) ;;
        esac
      fi
    fi
  fi
  # GLBs to the validator below: from a glTF scene (kept as it was: it may bring its own issues along) or not.
  if [ -f "$o/c.glb" ]; then
    nglb=$((nglb + 1))
    case "$f" in
      *.gltf | *.glb)
        g="$work/glb_scene/$(printf '%04d' "$nglb")_${b//[^A-Za-z0-9._-]/_}.glb"
        mv "$o/c.glb" "$g" && printf '%s\t%s\n' "$f" "$g" >> "$work/scene_pairs" ;;
      *) mv "$o/c.glb" "$work/glb/$(printf '%04d' "$nglb")_${b//[^A-Za-z0-9._-]/_}.glb" ;;
    esac
  fi
  # The heavier commands on the files up to 1.5 MB (all but the largest scans).
  if [ "$(stat -c %s "$f")" -le 1500000 ]; then
    run "$b displace" "$o/d.obj" "$T" -q displace "$f" -o "$o/d.obj" --map "$H" --scale 0.01 --onto sphere --max-faces 300000
    run "$b bump" "$o/b.obj" "$T" -q bump "$f" -o "$o/b.obj" --map "$H" --onto cylinder
    run "$b envmap" "$o/e.obj" "$T" -q envmap "$f" -o "$o/e.obj" --map "$H" --layout latlong --eye 10,10,10
    run "$b solid" "$o/s.ply" "$T" -q solid "$f" -o "$o/s.ply"
    run "$b preview" "$o/v.png" "$T" -q preview "$f" -o "$o/v.png"
    run "$b patch" "$o/t.obj" "$T" -q patch "$f" -o "$o/t.obj"
    # Bake from the mesh itself onto its own sphere projection (a low mesh with UVs and the high one in place; u periodic).
    rm -f "$o"/bk_*
    run "$b bake low" "$o/lo.obj" "$T" -q project "$f" -o "$o/lo.obj" --onto sphere
    [ -f "$o/lo.obj" ] && run "$b bake" "$o/bk_normal.png" "$T" -q bake "$o/lo.obj" --high "$f" -o "$o/bk" --size 64 --maps normal,height,ao --wrap periodic,clamp
  fi
done
# Real maps: Blender's studio lights (lat-long HDR worlds and matcaps, float EXR) and its add-ons' pictures (16-bit
# RGBA PNGs with a data-window origin, partly transparent; an 8-bit colour PNG). Each one's texels as texmap reads
# them against the file's own (same_texels.py: row order, origin, scaling, alpha left alone), and each through
# envmap, displace, bump and preview on the sample sphere.
maps=$(find /usr/share/blender -type f \( -iname "*.exr" -o -iname "*.png" \) 2>/dev/null | sort | grep -E "${SWEEP_ONLY:-.}" | mine)
S=$here/../../data/sphere.obj
ntexels=0
for m in $maps; do
  b=$(basename "$m")
  if python3 "$here/same_texels.py" "$T" "$m" > "$work/values" 2>&1; then ntexels=$((ntexels + 1))
  else echo "FAIL (texels) $(head -3 "$work/values")"; failures=$((failures + 1)); fi
  run "$b envmap" "$o/m.ply" "$T" -q envmap "$S" -o "$o/m.ply" --map "$m" --layout latlong --bake color --eye 0,-5,2
  run "$b displace" "$o/m.obj" "$T" -q displace "$S" -o "$o/m.obj" --map "$m" --scale 0.05 --onto sphere --tolerance 1e-3 --max-faces 100000
  run "$b bump" "$o/m.obj" "$T" -q bump "$S" -o "$o/m.obj" --map "$m" --onto sphere
  run "$b preview" "$o/m.png" "$T" -q preview "$S" -o "$o/m.png" --texture "$m" --size 320x160
done
echo "maps: $(echo "$maps" | grep -c .); texels as the file stores them: $ntexels"
echo "files: $(echo "$files" | wc -l); values bit for bit: $nvalues OFF/OBJ files ($nskipped variants skipped); PLY round trips with the same values: $nply ($nply_split with vertices split or groups dropped)"
echo "runs by exit code:"
sort "$work/codes" | uniq -c
echo "errors (each distinct message once, numbers as N):"
sed 's/[0-9]\+/N/g' "$work/errors" | sort | uniq -c | sort -rn
# Every GLB written above through the Khronos glTF Validator (npm gltf-validator under node, as
# tests/tools/gltf_validator.sh): from a mesh file, any error or warning fails the sweep; from a glTF scene, any issue
# its input did not have (no_new_issues.py). Skipped, saying so, without node or the registry.
if "$here/../tools/gltf_validator_setup.sh" "$work" 2>/dev/null; then
  if [ -z "$(ls "$work"/glb)" ]; then
    echo "glTF validator: no GLB from a mesh file"
  elif (cd "$work" && node gltf_validate.js glb/*.glb > validator.log 2>&1); then
    echo "glTF validator: $(ls "$work"/glb/*.glb | wc -l) GLB files, no errors or warnings"
  else
    grep -v ": 0 errors, 0 warnings" "$work/validator.log" | head -40
    failures=$((failures + 1))
  fi
  if (cd "$work" && python3 "$here/no_new_issues.py" scene_pairs > scenes.log 2>&1); then
    echo "glTF validator: $(grep -c . "$work/scene_pairs") GLB files from glTF scenes, none with an issue its input lacks"
  else
    head -40 "$work/scenes.log"
    failures=$((failures + 1))
  fi
else
  echo "glTF validator: no node/npm or registry: not run"
fi
[ "$failures" -eq 0 ] || { echo "sweep: $failures failures" >&2; exit 1; }
