// libFuzzer target: the PLY reader and build_mesh.
#include "fuzz_mesh_readers.h"

TEXMAP_FUZZ_TARGET(ply) { return texmap::fuzz::read_as(data, size, ".ply"); }
