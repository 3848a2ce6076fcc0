// OpenSubdiv Far, the second method against which the Bfr patches are checked and benchmarked:
// - FarPatchEvaluator: adaptive refinement + Far::PatchTable + Far::PatchMap evaluation of the same cage (the
//   reference for Bfr at extraordinary vertices and boundaries);
// - far_uniform: Far's uniform refinement (the classic tessellation baseline), with each refined point's domain
//   coordinates in its base face, so its distance to the limit surface can be measured.
#pragma once

#include "mapping/patch/subdiv_patches.h"

#include <array>
#include <memory>

namespace texmap {

class FarPatchEvaluator {
 public:
  // Adaptive refinement to opt's approximation levels (Gregory end caps below them), as Bfr does.
  FarPatchEvaluator(const Mesh& cage, const SubdivOptions& opt);
  ~FarPatchEvaluator();
  void evaluate(int face, double s, double t, LimitSample& out) const;
  size_t num_patches() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct UniformRefinement {
  std::vector<Vec3d> points;       // refined control points (or their limit positions)
  std::vector<int> offs{0}, cv;    // faces as corner lists into points
  std::vector<Vec2d> corner_st;    // per corner: domain coordinates in the base face
  std::vector<int> base_face;      // per face
  std::vector<char> hole;          // per face: Far's own hole tag (holes, and boundary faces with boundary none)
};

// Refines `level` times; limit = true moves every refined point to its limit position (Far's PrimvarRefiner::Limit).
UniformRefinement far_uniform(const Mesh& cage, const SubdivOptions& opt, int level, bool limit);

}  // namespace texmap
