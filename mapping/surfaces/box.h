// S-mapping onto an axis-aligned box in the frame: six planes, each mapped to its own cell of the unit square.
// Layout (3 columns x 2 rows):   v in [1/2, 1]:  +X  +Y  +Z        v in [0, 1/2]:  -X  -Y  -Z
// Each side is seen from outside, not mirrored: (u direction) x (v direction) = the side's outward normal.
//   +X: u along +y, v along +z    -X: u along -y, v along +z
//   +Y: u along -x, v along +z    -Y: u along +x, v along +z
//   +Z: u along +x, v along +y    -Z: u along +x, v along -y
#pragma once

#include "mapping/frame.h"
#include "surface_point.h"

#include <cmath>

namespace texmap {

struct BoxSurface {
  Frame frame;
  Vec3d lo{-1, -1, -1}, hi{1, 1, 1};  // local-coordinate bounds

  NoiseLevel noise;
  static constexpr bool periodic = false;

  // Side index 0..5 = +X, +Y, +Z, -X, -Y, -Z: the one whose outward normal is closest to direction d (local).
  static int side_for(const Vec3d& d) {
    const double ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
    int k = 0;
    if (ay > ax && ay >= az) k = 1;
    else if (az > ax && az > ay) k = 2;
    return d[k] >= 0 ? k : k + 3;
  }
  static int axis_of(int side) { return side % 3; }
  double plane_coord(int side) const { return side < 3 ? hi[side] : lo[side - 3]; }

  // (u, v) of a local point on side `side` (its coordinate along the side's axis is ignored).
  SurfaceUV map(const Vec3d& l, int side) const {
    // In-side coordinates in [0,1]^2.
    auto nrm = [&](int k, double x, bool flip) {
      const double t = (x - lo[k]) / (hi[k] - lo[k]);
      return flip ? 1 - t : t;
    };
    double a = 0, b = 0;
    switch (side) {
      case 0: a = nrm(1, l[1], false), b = nrm(2, l[2], false); break;
      case 3: a = nrm(1, l[1], true), b = nrm(2, l[2], false); break;
      case 1: a = nrm(0, l[0], true), b = nrm(2, l[2], false); break;
      case 4: a = nrm(0, l[0], false), b = nrm(2, l[2], false); break;
      case 2: a = nrm(0, l[0], false), b = nrm(1, l[1], false); break;
      case 5: a = nrm(0, l[0], false), b = nrm(1, l[1], true); break;
    }
    const int col = side % 3, row = side < 3 ? 1 : 0;
    SurfaceUV s;
    s.u = (col + a) / 3.0;
    s.v = (row + b) / 2.0;
    return s;
  }
  // Line o + t d against the plane of `side`.
  int intersect(const Vec3d& o, const Vec3d& d, int side, double t[2], double par_tol = 0) const {
    const int k = axis_of(side);
    if (!(std::abs(d[k]) > par_tol)) return 0;
    t[0] = (plane_coord(side) - o[k]) / d[k];
    return 1;
  }
  bool foot(const Vec3d& l, int side, Vec3d& q) const {
    q = l;
    q[axis_of(side)] = plane_coord(side);
    return true;
  }
};

}  // namespace texmap
