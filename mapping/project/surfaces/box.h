// S-mapping onto an axis-aligned box in the frame: six planes, each mapped to its own cell of the unit square.
// Layout (3 columns x 2 rows):   v in [1/2, 1]:  +X  +Y  +Z        v in [0, 1/2]:  -X  -Y  -Z
// Each side is seen from outside, not mirrored: (u direction) x (v direction) = the side's outward normal.
//   +X: u along +y, v along +z    -X: u along -y, v along +z
//   +Y: u along -x, v along +z    -Y: u along +x, v along +z
//   +Z: u along +x, v along +y    -Z: u along +x, v along -y
// The side is per face (FaceContext::side): the one facing the face's normal (or its centroid ray).
#pragma once

#include "mapping/project/fit_input.h"
#include "mapping/project/project_options.h"

#include <cmath>

namespace texmap {

struct BoxSurface {
  static constexpr const char* name = "box";
  static constexpr unsigned accepts = 0;
  static constexpr bool poles_on_axis = false;
  static constexpr bool face_dependent = true;  // every point is mapped on its face's side
  static constexpr bool has_charts = false;
  Frame frame;
  Vec3d lo{-1, -1, -1}, hi{1, 1, 1};  // local-coordinate bounds
  NoiseLevel noise;

  double u_period() const { return 0; }
  double v_period() const { return 0; }

  static BoxSurface fit(const FitInput& in, const ProjectOptions&) {
    BoxSurface b;
    b.frame = in.frame;
    b.noise = in.noise;
    b.lo = in.lo, b.hi = in.hi;
    for (int k = 0; k < 3; ++k)
      if (!(b.hi[k] > b.lo[k])) b.lo[k] -= 0.5 * in.size, b.hi[k] += 0.5 * in.size;  // flat mesh: give the box depth
    return b;
  }

  // Side index 0..5 = +X, +Y, +Z, -X, -Y, -Z: the one whose outward normal is closest to direction d (local).
  static int side_for(const Vec3d& d) {
    const double ax = std::abs(d[0]), ay = std::abs(d[1]), az = std::abs(d[2]);
    int k = 0;
    if (ay > ax && ay >= az) k = 1;
    else if (az > ax && az > ay) k = 2;
    return d[k] >= 0 ? k : k + 3;
  }
  FaceContext face_context(const Vec3d& dir) const { return FaceContext{side_for(dir), -1}; }
  static int axis_of(int side) { return side % 3; }
  double plane_coord(int side) const { return side < 3 ? hi[side] : lo[side - 3]; }

  // (u, v) of a local point on side cx.side (its coordinate along the side's axis is ignored).
  SurfaceUV map(const SurfacePoint& p, const FaceContext& cx = {}) const {
    const Vec3d& l = p.q;
    const int side = cx.side;
    // In-side coordinates a, b in [0,1]^2 along local axes ka, kb (flipped where the side is seen mirrored).
    int ka = 0, kb = 0;
    bool fa = false, fb = false;
    switch (side) {
      case 0: ka = 1, kb = 2; break;
      case 3: ka = 1, kb = 2, fa = true; break;
      case 1: ka = 0, kb = 2, fa = true; break;
      case 4: ka = 0, kb = 2; break;
      case 2: ka = 0, kb = 1; break;
      default: ka = 0, kb = 1, fb = true; break;
    }
    auto nrm = [&](int k, bool flip) {
      const double t = (l[k] - lo[k]) / (hi[k] - lo[k]);
      return flip ? 1 - t : t;
    };
    const double a = nrm(ka, fa), b = nrm(kb, fb);
    const int col = side % 3, row = side < 3 ? 1 : 0;
    SurfaceUV s;
    s.u = (col + a) / 3.0;
    s.v = (row + b) / 2.0;
    s.du[ka] = (fa ? -1 : 1) / (3.0 * (hi[ka] - lo[ka]));
    s.dv[kb] = (fb ? -1 : 1) / (2.0 * (hi[kb] - lo[kb]));
    return s;
  }
  // The line o + t d against the plane of side cx.side.
  Roots intersect(const Vec3d& o, const Vec3d& d, const FaceContext& cx = {}, double par_tol = 0, bool = false) const {
    Roots r;
    const int k = axis_of(cx.side);
    if (std::abs(d[k]) > par_tol) r.add((plane_coord(cx.side) - o[k]) / d[k]);
    return r;
  }
  bool foot(const Vec3d& l, const FaceContext& cx, SurfacePoint& q) const {
    Vec3d p = l;
    p[axis_of(cx.side)] = plane_coord(cx.side);
    q = SurfacePoint(p);
    return true;
  }
  std::vector<SurfaceField> fields() const {
    return {{"local_min", {lo[0], lo[1], lo[2]}}, {"local_max", {hi[0], hi[1], hi[2]}}};
  }
};

}  // namespace texmap
