// libFuzzer target: the STL reader and build_mesh.
#include "fuzz_mesh_readers.h"

TEXMAP_FUZZ_TARGET(stl) { return texmap::fuzz::read_as(data, size, ".stl"); }
