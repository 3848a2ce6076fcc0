#!/usr/bin/env bash
# texmap quick start.
#   ./setup.sh         install missing Debian packages, build (Release) into build/, run texmap on a sample mesh
#   ./setup.sh test    the same install and build, then the whole test suite (ctest); exits non-zero on failure
# Environment: BUILD_DIR (default build), JOBS (default: number of cores).
set -euo pipefail
cd "$(dirname "$0")"
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}

PACKAGES=(cmake g++ make ccache pkg-config
  libopenmesh-dev libcgal-dev libosd-dev libopenimageio-dev openimageio-tools libdraco-dev draco
  libtbb-dev libeigen3-dev libcli11-dev nlohmann-json3-dev libgtest-dev libtinyobjloader-dev
  libembree-dev libfmt-dev gnuplot-nox clang libclang-rt-14-dev snakemake parallel nodejs blender
  libcgal-demo openscad-testing-data assimp-testmodels python3)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# ./setup.sh test (CI) builds with warnings as errors; a plain ./setup.sh does not.
WERROR=OFF
[ "${1:-run}" = test ] && WERROR=ON
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DTEXMAP_WERROR=$WERROR >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"

case "${1:-run}" in
  test)
    cd "$BUILD_DIR"
    ctest --output-on-failure -j "$JOBS"
    ;;
  run)
    T="$BUILD_DIR/cli/texmap"
    mkdir -p "$BUILD_DIR/out"
    set -x
    "$T" info data/sphere.obj
    "$T" project data/sphere.obj -o "$BUILD_DIR/out/sphere_uv.obj" --onto sphere --report "$BUILD_DIR/out/sphere_uv.json" \
      --preview "$BUILD_DIR/out/sphere_uv.png" --uv-layout "$BUILD_DIR/out/sphere_uv_layout.png"
    "$T" project data/cylinder.ply -o "$BUILD_DIR/out/cylinder_uv.ply" --onto cylinder
    "$T" convert "$BUILD_DIR/out/sphere_uv.obj" "$BUILD_DIR/out/sphere_uv.drc"
    "$T" info "$BUILD_DIR/out/sphere_uv.drc"
    "$T" patch data/vase.bpt -o "$BUILD_DIR/out/vase.obj" --tolerance 0.002 --report "$BUILD_DIR/out/vase.json" \
      --preview "$BUILD_DIR/out/vase.png"
    ;;
  *)
    echo "usage: ./setup.sh [run|test]" >&2
    exit 2
    ;;
esac
