// What every surface's fit() starts from: the mesh, the frame built from the options, the mesh's extent in it, and
// the noise levels below which distances and directions are zero.
#pragma once

#include "mapping/project/frame.h"
#include "mapping/project/surfaces/surface.h"

namespace texmap {

struct FitInput {
  const PolyMesh& om;
  Frame frame;
  Vec3d lo, hi;          // the mesh's extent in the frame's local coordinates
  double size = 0;       // |hi - lo|, never zero
  NoiseLevel noise;
  double pole_eps = 0;   // closer to the axis than this a point is on it (rounding and a fitted centre's error)
  bool center_given = false;
};

// Extent of the mesh in the frame's local coordinates.
void local_extent(const PolyMesh& om, const Frame& f, Vec3d& lo, Vec3d& hi);
// Throws UsageError naming the option ({{ProjectOptions::...}} field) unless x is positive and finite.
void check_positive(double x, const char* option_field);

}  // namespace texmap
