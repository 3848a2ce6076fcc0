#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer + UBSan) into build-fuzz/ and runs each for a bounded time;
# exits non-zero on any finding (crash, sanitizer report, timeout, out-of-memory) and keeps the input that caused it.
#   tests/fuzz/run_fuzz.sh                  every target, FUZZ_SECONDS each (default 60), FUZZ_JOBS at a time (default 2)
#   FUZZ_SECONDS=900 FUZZ_SEED=0 tests/fuzz/run_fuzz.sh obj ply      a longer campaign on some targets
# The corpus grows in build-fuzz/corpus/TARGET (seeded from tests/fuzz/corpus/TARGET and the real files Debian ships
# in that format, see real_seeds; the repository copy is never changed). A finding is left in build-fuzz/findings/TARGET/: add it to tests/fuzz/regressions/TARGET/ with the fix.
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_EACH=${FUZZ_SECONDS:-60}
# A fixed seed makes the CI run repeatable (the same mutations on the same corpus); FUZZ_SEED=0 lets libFuzzer pick one.
SEED=${FUZZ_SEED:-1}
JOBS=${FUZZ_JOBS:-2}
B=${FUZZ_BUILD_DIR:-build-fuzz}
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(obj ply off stl drc bpt image roundtrip gltf)

CCACHE=()
command -v ccache >/dev/null && CCACHE=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DTEXMAP_FUZZ=ON "${CCACHE[@]}" >/dev/null
cmake --build "$B" -j "$(nproc)" >/dev/null

# A small quarantine: the image target (OpenImageIO under ASan) otherwise nears the 2 GB RSS limit within a minute.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:allocator_may_return_null=1:quarantine_size_mb=16}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Real files as further seeds where Debian has them (assimp's test models, CGAL's demo data, OpenSCAD's STLs,
# Blender's icons): exporters' own quirks to mutate from. Up to 16 KB each, so the inputs stay short and fast.
real_seeds() {
  local t=$1 dir="$B/real-seeds/$t" pats=()
  case $t in
    obj) pats=(-iname "*.obj") ;; ply) pats=(-iname "*.ply") ;; off) pats=(-iname "*.off") ;; stl) pats=(-iname "*.stl") ;;
    gltf) pats=(-iname "*.glb" -o -iname "*.gltf") ;; image) pats=(-iname "*.png" -o -iname "*.exr") ;; *) return ;;
  esac
  rm -rf "$dir" && mkdir -p "$dir"
  find /usr/share/assimp/models /usr/share/openscad/testdata /usr/share/blender "$B/cgal-data" -type f \( "${pats[@]}" \) \
    -size -16k 2>/dev/null | while read -r f; do cp "$f" "$dir/$(echo "$f" | md5sum | cut -c1-12)"; done
  echo "$dir"
}
if [ -f /usr/share/doc/libcgal-demo/data.tar.gz ] && [ ! -d "$B/cgal-data" ]; then
  mkdir -p "$B/cgal-data" && tar xzf /usr/share/doc/libcgal-demo/data.tar.gz -C "$B/cgal-data"
fi
run_one() {
  local t=$1
  mkdir -p "$B/corpus/$t" "$B/findings/$t" "$B/logs"
  local seeds
  seeds=$(real_seeds "$t")
  local log="$B/logs/$t.log"
  rm -f "$B/logs/$t.status"
  # The image target runs OpenImageIO's uninstrumented codecs under ASan, whose RSS spikes without a single large
  # allocation (seen: 2.2 GB in one CI minute, not reproduced with the same seed here): its RSS limit is 6 GB, while any
  # single allocation over 2 GB is still a finding. Every other target: 2 GB.
  local rss=2048
  [ "$t" = image ] && rss=6144
  # Draco's decoder (uninstrumented, Debian's) spins for seconds on some 133-byte files whose declared counts make its
  # texture-coordinate predictor loop: 8.7 s in process in a release build, 9.4 s here. The product decodes in a child
  # it kills after its time limit (1.5 s for such a file, tests/cli/test_cli_hostile.cpp); under the sanitizers the
  # decode runs in this process for coverage, unbounded, so a 10-s timeout made a loaded machine's run fail on the
  # library's speed. The drc target gets 60 s per input; a hang is still a finding.
  local timeout=10
  [ "$t" = drc ] && timeout=60
  if "$B/tests/fuzz/texmap_fuzz_$t" -max_total_time="$SECONDS_EACH" -rss_limit_mb="$rss" -malloc_limit_mb=2048 -timeout="$timeout" -seed="$SEED" \
       -print_final_stats=1 -artifact_prefix="$B/findings/$t/" "$B/corpus/$t" "tests/fuzz/corpus/$t" ${seeds:+"$seeds"} >"$log" 2>&1; then
    echo "ok" >"$B/logs/$t.status"
  else
    echo "FINDING" >"$B/logs/$t.status"
  fi
}
running=0
for t in "${TARGETS[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

status=0
printf '%-10s %-8s %12s %10s %8s %8s\n' target result executions exec/s cov features
for t in "${TARGETS[@]}"; do
  log="$B/logs/$t.log"
  res=$(cat "$B/logs/$t.status" 2>/dev/null || echo "FINDING")
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo 0)
  ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo 0)
  printf '%-10s %-8s %12s %10s %8s %8s\n' "$t" "$res" "$execs" "$speed" "$cov" "$ft"
  if [ "$res" != ok ]; then
    status=1
    echo "---- $t: finding (log $log, input in $B/findings/$t/) ----" >&2
    grep -E 'ERROR|SUMMARY|runtime error|finding|Test unit written|Base64' "$log" | head -20 >&2 || true
  fi
done
exit $status
