// libFuzzer target: the OFF reader and build_mesh.
#include "fuzz_mesh_readers.h"

TEXMAP_FUZZ_TARGET(off) { return texmap::fuzz::read_as(data, size, ".off"); }
