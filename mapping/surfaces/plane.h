// S-mapping onto a plane (the seed's y-z projection, generalized): the plane through the frame's origin with
// normal a; u runs along r, v along s = a x r, over bounds [ul, ur] x [vl, vr] in object units:
//   (u, v) = ((x - ul) / (ur - ul), (y - vl) / (vr - vl)).
#pragma once

#include "mapping/frame.h"
#include "surface_point.h"

namespace texmap {

struct PlaneSurface {
  Frame frame;
  double ul = 0, ur = 1, vl = 0, vr = 1;

  NoiseLevel noise;
  static constexpr bool periodic = false;

  // (u, v) of a point given in local coordinates (its z is ignored: the point is on the plane).
  SurfaceUV map(const Vec3d& l) const {
    SurfaceUV s;
    s.u = (l[0] - ul) / (ur - ul);
    s.v = (l[1] - vl) / (vr - vl);
    return s;
  }
  // The surface point of (u, v), in world coordinates, with dP/du and dP/dv.
  Vec3d point(double u, double v, Vec3d* dpdu = nullptr, Vec3d* dpdv = nullptr) const {
    if (dpdu) *dpdu = (ur - ul) * frame.r;
    if (dpdv) *dpdv = (vr - vl) * frame.s;
    return frame.world(Vec3d(ul + u * (ur - ul), vl + v * (vr - vl), 0));
  }
  // Intersections of the line o + t d (local coordinates) with the plane z = 0; a direction whose part along the
  // normal is not above par_tol (its rounding noise) is parallel to the plane: a miss.
  int intersect(const Vec3d& o, const Vec3d& d, double t[2], double par_tol = 0) const {
    if (!(std::abs(d[2]) > par_tol)) return 0;
    t[0] = -o[2] / d[2];
    return 1;
  }
  // The foot of p along the surface's own normal: orthographic projection.
  bool foot(const Vec3d& l, Vec3d& q) const {
    q = Vec3d(l[0], l[1], 0);
    return true;
  }
};

}  // namespace texmap
