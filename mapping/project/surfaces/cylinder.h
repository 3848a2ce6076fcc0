// S-mapping onto a cylinder (seed: point (r cos t, r sin t, h z), (u, v) = (t / 2pi, z)): axis a through the centre
// c of the base circle, radius R, height H;  theta = atan2(y, x) in [0, 2pi),  u = theta / 2pi,  v = z / H.
// Points on the axis have no theta (u_defined = false).
#pragma once

#include "mapping/project/fit_input.h"
#include "mapping/project/project_options.h"
#include "mesh/numeric.h"

#include <cmath>

namespace texmap {

struct CylinderSurface {
  static constexpr const char* name = "cylinder";
  static constexpr unsigned accepts = PinRadius | PinHeight;
  static constexpr bool poles_on_axis = true;
  static constexpr bool face_dependent = false;  // the face context is not needed to sample a point
  static constexpr bool has_charts = false;
  Frame frame;
  double R = 1, H = 1;
  // Below this distance from the axis a point counts as on it: the rounding error of local coordinates
  // (set by fit from the magnitude of the coordinates), under which theta carries no information.
  double axis_eps = 0;
  NoiseLevel noise;

  double u_period() const { return 1; }
  double v_period() const { return 0; }

  static CylinderSurface fit(const FitInput& in, const ProjectOptions& opt) {
    CylinderSurface s;
    Frame frame = in.frame;
    Vec3d lo = in.lo, hi = in.hi;
    if (!in.center_given) {
      // Axis through the centroid; the base circle's centre at the lowest point along the axis. Moving the centre
      // rounds: the lowest point may land an ulp below the base (v < 0). Step the centre down until it is not.
      const Vec3d c0 = frame.c;
      double step = lo[2];
      for (int it = 0; it < 64; ++it) {
        frame.c = c0 + step * frame.a;
        local_extent(in.om, frame, lo, hi);
        if (lo[2] >= 0) break;
        step += 2 * lo[2] - std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(step)) * (it + 1);
      }
    }
    s.frame = frame;
    double rmax = 0;
    for (auto v : in.om.vertices()) {
      const Vec3d l = frame.local(in.om.point(v));
      rmax = std::max(rmax, hypot_fast(l[0], l[1]));
    }
    s.R = opt.radius.value_or(rmax > 0 ? rmax : in.size);
    s.axis_eps = in.pole_eps;
    s.noise = in.noise;
    s.H = opt.height.value_or(hi[2] - lo[2] > 0 ? hi[2] - std::min(0.0, lo[2]) : in.size);
    check_positive(s.R, "ProjectOptions::radius");
    check_positive(s.H, "ProjectOptions::height");
    return s;
  }
  FaceContext face_context(const Vec3d&) const { return {}; }

  // True when the local point is on the axis to within rounding: it has no angle.
  bool on_axis(const Vec3d& l) const {
    return !(hypot_fast(l[0], l[1]) > std::max(axis_eps, 1e-14 * std::max(R, std::abs(l[2]))));
  }

  SurfaceUV map(const SurfacePoint& p, const FaceContext& = {}) const {
    const Vec3d& l = p.q;
    SurfaceUV s;
    s.u_defined = !on_axis(l);
    if (s.u_defined) {
      s.u = angle_2pi(l[0], l[1]) / (2 * M_PI);
      const double rho2 = l[0] * l[0] + l[1] * l[1];
      s.du = Vec3d(-l[1], l[0], 0) / (2 * M_PI * rho2);
    }
    s.v = l[2] / H;
    s.dv = Vec3d(0, 0, 1 / H);
    return s;
  }
  Vec3d point(double u, double v, Vec3d* dpdu = nullptr, Vec3d* dpdv = nullptr) const {
    const double th = 2 * M_PI * u, c = std::cos(th), sn = std::sin(th);
    if (dpdu) *dpdu = frame.world_dir(Vec3d(-2 * M_PI * R * sn, 2 * M_PI * R * c, 0));
    if (dpdv) *dpdv = H * frame.a;
    return frame.world(Vec3d(R * c, R * sn, H * v));
  }
  // The line o + t d against the infinite cylinder x^2 + y^2 = R^2 (local coordinates). A direction whose part
  // across the axis is not above `par_tol` (its rounding noise) is parallel to the axis: a miss, rather than a hit
  // at a distance made of noise.
  Roots intersect(const Vec3d& o, const Vec3d& d, const FaceContext& = {}, double par_tol = 0, bool = false) const {
    const double A = d[0] * d[0] + d[1] * d[1];
    if (!(std::sqrt(A) > par_tol)) return {};
    return solve_quadratic(A, o[0] * d[0] + o[1] * d[1], o[0] * o[0] + o[1] * o[1] - R * R);
  }
  // Radially, perpendicular to the axis. A point on the axis stays there (its theta is undefined).
  bool foot(const Vec3d& l, const FaceContext&, SurfacePoint& q) const {
    const double rho = hypot_fast(l[0], l[1]);
    q = SurfacePoint(on_axis(l) ? l : Vec3d(R * l[0] / rho, R * l[1] / rho, l[2]));
    return true;
  }
  std::vector<SurfaceField> fields() const { return {{"radius", {R}, "ProjectOptions::radius"}, {"height", {H}, "ProjectOptions::height"}}; }
};

}  // namespace texmap
