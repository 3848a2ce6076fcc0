// The exact (u, v) of one point on a fitted surface, for tests and benchmarks (the mesh-wide mapping is
// project_mesh; this is its single-point core, mapping/project/o_mapping.h, over the Surface variant).
#pragma once

#include "mapping/project/project_report.h"

namespace texmap {

// p with its normal n (for --via normal); for a box, `side` is the side (0..5) its face maps to. False on a miss.
bool map_point(const Surface& s, Via via, const Vec3d& p, const Vec3d& n, const Vec3d& centroid, int side, SurfaceUV& out);

}  // namespace texmap
