// S-mapping onto a sphere or a part of one (seed: point (r cos t sin f, r sin t sin f, r cos f); for the part
// theta in [0, pi/2], phi in [pi/4, pi/2], (u, v) = (theta / (pi/2), ((pi/2) - phi) / (pi/4))).
// theta = atan2(y, x) taken in [t0, t0 + 2pi), phi = angle from the axis a (0 at the pole c + R a):
//   u = (theta - t0) / (t1 - t0),  v = (f1 - phi) / (f1 - f0).
// The whole sphere is t in [0, 2pi], f in [0, pi], so v = 1 at the pole in direction a.
#pragma once

#include "mapping/frame.h"
#include "surface_point.h"

#include <cmath>

namespace texmap {

struct SphereSurface {
  Frame frame;
  double R = 1;
  double t0 = 0, t1 = 2 * M_PI;  // theta range (radians)
  double f0 = 0, f1 = M_PI;      // phi range (radians)
  double axis_eps = 0;           // as CylinderSurface::axis_eps

  NoiseLevel noise;
  static constexpr bool periodic = true;
  double theta0() const { return t0; }
  double theta_span() const { return t1 - t0; }

  // On the axis (a pole direction) or at the centre, to within rounding.
  bool on_axis(const Vec3d& l) const {
    const double rho = std::hypot(l[0], l[1]);
    return !(rho > std::max(axis_eps, 1e-14 * std::hypot(rho, l[2])));
  }
  bool at_centre(const Vec3d& l) const { return !(l.norm() > axis_eps); }

  SurfaceUV map(const Vec3d& l) const {
    SurfaceUV s;
    const double rho = std::hypot(l[0], l[1]);
    s.v_defined = !at_centre(l);
    s.theta_defined = !on_axis(l);
    // phi from atan2 is accurate everywhere, unlike acos(z / len) near the poles.
    const double phi = s.v_defined ? std::atan2(rho, l[2]) : 0.5 * (f0 + f1);
    double th = s.theta_defined ? std::atan2(l[1], l[0]) : t0;
    th = t0 + std::fmod(th - t0, 2 * M_PI);
    if (th < t0) th += 2 * M_PI;
    if (th >= t0 + 2 * M_PI) th -= 2 * M_PI;
    s.theta = th;
    s.u = (th - t0) / (t1 - t0);
    s.v = (f1 - phi) / (f1 - f0);
    return s;
  }
  Vec3d point(double u, double v, Vec3d* dpdu = nullptr, Vec3d* dpdv = nullptr) const {
    const double th = t0 + u * (t1 - t0), phi = f1 - v * (f1 - f0);
    const double ct = std::cos(th), st = std::sin(th), cf = std::cos(phi), sf = std::sin(phi);
    if (dpdu) *dpdu = frame.world_dir((t1 - t0) * R * Vec3d(-st * sf, ct * sf, 0));
    if (dpdv) *dpdv = frame.world_dir(-(f1 - f0) * R * Vec3d(ct * cf, st * cf, -sf));
    return frame.world(R * Vec3d(ct * sf, st * sf, cf));
  }
  int intersect(const Vec3d& o, const Vec3d& d, double t[2], double par_tol = 0) const {
    if (!(d.norm() > par_tol)) return 0;
    const double A = dot(d, d), B = dot(o, d), C = dot(o, o) - R * R;
    return solve_quadratic(A, B, C, t);
  }
  // Through the centre. The centre itself has no direction (v_defined = false in map()).
  bool foot(const Vec3d& l, Vec3d& q) const {
    // Scaling keeps the direction, so a point on the axis stays on it; the centre stays the centre.
    const double len = l.norm();
    q = at_centre(l) ? l : l * (R / len);
    return true;
  }
};

}  // namespace texmap
