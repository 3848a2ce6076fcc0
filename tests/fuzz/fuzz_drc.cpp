// libFuzzer target: the Draco reader and build_mesh. Under the sanitizers the decode runs in this process (the
// product runs it in a child under limits; a child's coverage would be invisible to the fuzzer).
#include "fuzz_mesh_readers.h"

TEXMAP_FUZZ_TARGET(drc) { return texmap::fuzz::read_as(data, size, ".drc"); }
