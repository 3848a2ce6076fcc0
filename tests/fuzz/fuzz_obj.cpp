// libFuzzer target: the OBJ reader and build_mesh.
#include "fuzz_mesh_readers.h"

TEXMAP_FUZZ_TARGET(obj) { return texmap::fuzz::read_as(data, size, ".obj"); }
