// libFuzzer target: the .bpt (Bezier patch) reader and the welding of its patches into a patch set.
#include "fuzz_target.h"
#include "mapping/patch/bezier_patches.h"
#include "mesh/diagnostics.h"

TEXMAP_FUZZ_TARGET(bpt) {
  const std::string path = texmap::fuzz::scratch_file(data, size, ".bpt");
  try {
    texmap::BezierPatches set(texmap::read_bpt(path));
    (void)set.num_faces();
  } catch (const texmap::MeshError&) {
  }
  return 0;
}
