#!/usr/bin/env bash
# Installs texmap from BUILD_DIR into a temporary prefix, builds tests/consumer against it with find_package, runs it
# on a sample and checks what it wrote: the installed package works for someone else's CMake project.
# Usage: tests/consumer/run.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j 2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/build/consumer" "$here/../../data/sphere.obj" "$work/out.obj" | tee "$work/out.txt"
# The sphere's UVs reach both poles (v 0 and 1), the mesh was written, and the module is the installed one.
grep -q "^faces 512 v 0 1 pole_corners" "$work/out.txt"
grep -q "^vt " "$work/out.obj"
grep -q "^module $work/prefix/" "$work/out.txt" || { echo "consumer: the image module is not the installed one"; exit 1; }
"$work/prefix/bin/texmap" info "$work/out.obj" > /dev/null
echo "consumer: ok"
