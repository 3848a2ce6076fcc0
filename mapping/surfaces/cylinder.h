// S-mapping onto a cylinder (seed: point (r cos t, r sin t, h z), (u, v) = (t / 2pi, z)): axis a through the centre
// c of the base circle, radius R, height H;  theta = atan2(y, x) in [0, 2pi),  u = theta / 2pi,  v = z / H.
// Points on the axis have no theta (theta_defined = false).
#pragma once

#include "mapping/frame.h"
#include "surface_point.h"

#include <cmath>

namespace texmap {

struct CylinderSurface {
  Frame frame;
  double R = 1, H = 1;
  // Below this distance from the axis a point counts as on it: the rounding error of local coordinates
  // (set by fit_surface from the magnitude of the coordinates), under which theta carries no information.
  double axis_eps = 0;

  NoiseLevel noise;
  static constexpr bool periodic = true;
  double theta0() const { return 0; }
  double theta_span() const { return 2 * M_PI; }

  // True when the local point is on the axis to within rounding: it has no angle.
  bool on_axis(const Vec3d& l) const {
    return !(std::hypot(l[0], l[1]) > std::max(axis_eps, 1e-14 * std::max(R, std::abs(l[2]))));
  }

  SurfaceUV map(const Vec3d& l) const {
    SurfaceUV s;
    s.theta_defined = !on_axis(l);
    double th = s.theta_defined ? std::atan2(l[1], l[0]) : 0.0;
    if (th < 0) th += 2 * M_PI;
    if (th >= 2 * M_PI) th -= 2 * M_PI;  // atan2 of -0 and rounding
    s.theta = th;
    s.u = th / (2 * M_PI);
    s.v = l[2] / H;
    return s;
  }
  Vec3d point(double u, double v, Vec3d* dpdu = nullptr, Vec3d* dpdv = nullptr) const {
    const double th = 2 * M_PI * u, c = std::cos(th), sn = std::sin(th);
    if (dpdu) *dpdu = frame.world_dir(Vec3d(-2 * M_PI * R * sn, 2 * M_PI * R * c, 0));
    if (dpdv) *dpdv = H * frame.a;
    return frame.world(Vec3d(R * c, R * sn, H * v));
  }
  // Line o + t d against the infinite cylinder x^2 + y^2 = R^2 (local coordinates); a line parallel to the axis
  // misses.
  // A direction whose part across the axis is not above `par_tol` (its rounding noise) is parallel to the axis:
  // a miss, rather than a hit at a distance made of noise.
  int intersect(const Vec3d& o, const Vec3d& d, double t[2], double par_tol = 0) const {
    const double A = d[0] * d[0] + d[1] * d[1];
    if (!(std::sqrt(A) > par_tol)) return 0;
    const double B = o[0] * d[0] + o[1] * d[1];
    const double C = o[0] * o[0] + o[1] * o[1] - R * R;
    return solve_quadratic(A, B, C, t);
  }
  // Radially, perpendicular to the axis. A point on the axis stays there (its theta is undefined).
  bool foot(const Vec3d& l, Vec3d& q) const {
    const double rho = std::hypot(l[0], l[1]);
    q = on_axis(l) ? l : Vec3d(R * l[0] / rho, R * l[1] / rho, l[2]);
    return true;
  }
};

}  // namespace texmap
