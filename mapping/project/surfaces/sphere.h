// S-mapping onto a sphere or a part of one (seed: point (r cos t sin f, r sin t sin f, r cos f); for the part
// theta in [0, pi/2], phi in [pi/4, pi/2], (u, v) = (theta / (pi/2), ((pi/2) - phi) / (pi/4))).
// theta = atan2(y, x) taken in [t0, t0 + 2pi), phi = angle from the axis a (0 at the pole c + R a):
//   u = (theta - t0) / (t1 - t0),  v = (f1 - phi) / (f1 - f0).
// The whole sphere is t in [0, 2pi], f in [0, pi], so v = 1 at the pole in direction a. u is periodic with period
// 2pi / (t1 - t0) (1 for the whole sphere).
#pragma once

#include "mapping/project/fit_input.h"
#include "mapping/project/project_options.h"
#include "mesh/diagnostics.h"
#include "mesh/numeric.h"
#include "mesh/parallel_each.h"

#include <cmath>

namespace texmap {

struct SphereSurface {
  static constexpr const char* name = "sphere";
  static constexpr unsigned accepts = PinRadius | PinTheta | PinPhi;
  static constexpr bool poles_on_axis = true;
  static constexpr bool face_dependent = false;  // the face context is not needed to sample a point
  static constexpr bool has_charts = false;
  Frame frame;
  double R = 1;
  double t0 = 0, t1 = 2 * M_PI;  // theta range (radians)
  double f0 = 0, f1 = M_PI;      // phi range (radians)
  double axis_eps = 0;           // as CylinderSurface::axis_eps
  NoiseLevel noise;

  double u_period() const { return 2 * M_PI / (t1 - t0); }
  double v_period() const { return 0; }

  static SphereSurface fit(const FitInput& in, const ProjectOptions& opt) {
    SphereSurface s;
    s.frame = in.frame;
    const double rmax = opt.radius ? 0 : parallel_max(in.om.n_vertices(), [&](size_t i) {
      return (in.om.point(OpenMesh::VertexHandle(static_cast<int>(i))) - s.frame.c).norm();
    });
    s.R = opt.radius.value_or(rmax > 0 ? rmax : in.size);
    s.axis_eps = in.pole_eps;
    s.noise = in.noise;
    check_positive(s.R, "ProjectOptions::radius");
    if (opt.theta_deg) {
      s.t0 = (*opt.theta_deg)[0] * M_PI / 180, s.t1 = (*opt.theta_deg)[1] * M_PI / 180;
      if (!(s.t1 > s.t0) || s.t1 - s.t0 > 2 * M_PI + 1e-12)
        throw UsageError(field("ProjectOptions::theta_deg") + " T0:T1 needs T0 < T1 and T1 - T0 <= 360 degrees");
    }
    if (opt.phi_deg) {
      s.f0 = (*opt.phi_deg)[0] * M_PI / 180, s.f1 = (*opt.phi_deg)[1] * M_PI / 180;
      if (!(s.f1 > s.f0) || s.f0 < 0 || s.f1 > M_PI + 1e-12)
        throw UsageError(field("ProjectOptions::phi_deg") + " F0:F1 needs 0 <= F0 < F1 <= 180 degrees");
    }
    return s;
  }
  FaceContext face_context(const Vec3d&) const { return {}; }

  // On the axis (a pole direction) or at the centre, to within rounding.
  bool on_axis(const Vec3d& l) const { return on_axis_at(hypot_fast(l[0], l[1]), l[2]); }
  bool on_axis_at(double rho, double z) const { return !(rho > std::max(axis_eps, 1e-14 * hypot_fast(rho, z))); }
  bool at_centre(const Vec3d& l) const { return !(l.norm() > axis_eps); }

  SurfaceUV map(const SurfacePoint& p, const FaceContext& = {}) const {
    const Vec3d& l = p.q;
    SurfaceUV s;
    const double rho = hypot_fast(l[0], l[1]);
    s.v_defined = !at_centre(l);
    s.u_defined = !on_axis_at(rho, l[2]);
    // phi from atan2 is accurate everywhere, unlike acos(z / len) near the poles.
    const double phi = s.v_defined ? std::atan2(rho, l[2]) : 0.5 * (f0 + f1);
    double th = s.u_defined ? std::atan2(l[1], l[0]) : t0;
    // (fmod(a, 2 pi) is a itself when |a| < 2 pi, as on a whole sphere: the library call only past that)
    const double a = th - t0;
    th = t0 + (std::abs(a) < 2 * M_PI ? a : std::fmod(a, 2 * M_PI));
    if (th < t0) th += 2 * M_PI;
    if (th >= t0 + 2 * M_PI) th -= 2 * M_PI;
    s.u = (th - t0) / (t1 - t0);
    s.v = (f1 - phi) / (f1 - f0);
    if (s.u_defined) s.du = Vec3d(-l[1], l[0], 0) / ((t1 - t0) * rho * rho);
    if (s.v_defined && rho > 0) {
      const double r2 = l.sqrnorm();
      s.dv = -Vec3d(l[2] * l[0] / rho, l[2] * l[1] / rho, -rho) / (r2 * (f1 - f0));  // -dphi / (f1 - f0)
    }
    return s;
  }
  Vec3d point(double u, double v, Vec3d* dpdu = nullptr, Vec3d* dpdv = nullptr) const {
    const double th = t0 + u * (t1 - t0), phi = f1 - v * (f1 - f0);
    const double ct = std::cos(th), st = std::sin(th), cf = std::cos(phi), sf = std::sin(phi);
    if (dpdu) *dpdu = frame.world_dir((t1 - t0) * R * Vec3d(-st * sf, ct * sf, 0));
    if (dpdv) *dpdv = frame.world_dir(-(f1 - f0) * R * Vec3d(ct * cf, st * cf, -sf));
    return frame.world(R * Vec3d(ct * sf, st * sf, cf));
  }
  Roots intersect(const Vec3d& o, const Vec3d& d, const FaceContext& = {}, double par_tol = 0, bool = false) const {
    if (!(d.norm() > par_tol)) return {};
    return solve_quadratic(dot(d, d), dot(o, d), dot(o, o) - R * R);
  }
  // Through the centre. The centre itself has no direction (v_defined = false in map()).
  bool foot(const Vec3d& l, const FaceContext&, SurfacePoint& q) const {
    // Scaling keeps the direction, so a point on the axis stays on it; the centre stays the centre.
    q = SurfacePoint(at_centre(l) ? l : l * (R / l.norm()));
    return true;
  }
  std::vector<SurfaceField> fields() const {
    const double k = 180 / M_PI;
    return {{"radius", {R}, "ProjectOptions::radius"}, {"theta_deg", {t0 * k, t1 * k}, "ProjectOptions::theta_deg", ':'}, {"phi_deg", {f0 * k, f1 * k}, "ProjectOptions::phi_deg", ':'}};
  }
};

}  // namespace texmap
