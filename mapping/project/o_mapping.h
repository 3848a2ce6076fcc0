// The exact two-stage mapping of one point: the O-mapping (p, n) -> a point on the intermediate surface (through the
// object's normal, the line from the centroid, or along the surface's own normal), then the surface's S-mapping to
// (u, v). In the surface's local coordinates; project_mesh.cpp runs it over a mesh, the tests over single points.
#pragma once

#include "mapping/project/project_options.h"
#include "mapping/project/surfaces/registry.h"

namespace texmap {

// Of the line's intersections (ascending) take the smallest t >= 0, else the largest t < 0.
inline int pick_line_root(const Roots& r) {
  if (r.n == 0) return -1;
  for (int i = 0; i < r.n; ++i)
    if (r.t[i] >= 0) return i;
  return r.n - 1;
}
// On the ray from the centroid (t > 0), the nearest intersection.
inline int pick_ray_root(const Roots& r) {
  for (int i = 0; i < r.n; ++i)
    if (r.t[i] > 0) return i;
  return -1;
}

// l, ln: the point and its normal in the surface's local frame; lc: the centroid there.
template <class S>
bool o_map(const S& s, Via via, const FaceContext& fc, const Vec3d& l, const Vec3d& ln, const Vec3d& lc, SurfacePoint& q) {
  switch (via) {
    case Via::Normal: {
      if (!(ln.sqrnorm() > 0)) return false;
      const Roots r = s.intersect(l, ln, fc, s.noise.direction * ln.norm(), false);
      const int i = pick_line_root(r);
      if (i < 0) return false;
      q = SurfacePoint(l + r.t[i] * ln, r.element[i]);
      return true;
    }
    case Via::Centroid: {
      const Vec3d d = l - lc;
      if (!(d.sqrnorm() > 0)) return false;
      const Roots r = s.intersect(lc, d, fc, s.noise.position, true);
      const int i = pick_ray_root(r);
      if (i < 0) return false;
      q = SurfacePoint(lc + r.t[i] * d, r.element[i]);
      return true;
    }
    case Via::Surface: return s.foot(l, fc, q);
  }
  return false;
}

// The exact mapping of one point p (world coordinates) with its normal n, in face context fc: where it lands (q,
// local coordinates), its (u, v) and its distance to q. False on a miss of the asked-for O-mapping (the caller
// applies --on-miss).
template <class S>
bool map_exact(const S& s, const Vec3d& centroid_local, Via via, const Vec3d& p, const Vec3d& n, const FaceContext& fc,
               SurfacePoint& q, SurfaceUV& uv, double& dist) {
  const Vec3d l = s.frame.local(p);
  const Vec3d ln = s.frame.local_dir(n);
  if (!o_map(s, via, fc, l, ln, centroid_local, q)) return false;
  uv = s.map(q, fc);
  dist = (q.q - l).norm();
  return true;
}

}  // namespace texmap
