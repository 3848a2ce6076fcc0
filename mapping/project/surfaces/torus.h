// S-mapping onto a torus: axis a through the centre c, core circle of radius R in the plane z = 0, tube radius r.
// A point (x, y, z) in the frame has theta = atan2(y, x) around the axis and psi = atan2(z, rho - R) around the tube
// (rho = hypot(x, y); psi = 0 on the outer equator, pi/2 on top), both in [0, 2pi):
//   u = theta / 2pi,  v = psi / 2pi,  the point of (u, v) is ((R + r cos psi) cos theta, (R + r cos psi) sin theta, r sin psi).
// Periodic in u and in v (period 1). u is undefined on the axis, v on the core circle.
#pragma once

#include "mapping/project/fit_input.h"
#include "mapping/project/project_options.h"
#include "mesh/numeric.h"

#include <cmath>

namespace texmap {

// The real roots of c[0] t^4 + c[1] t^3 + c[2] t^2 + c[3] t + c[4] (c[0] != 0), ascending, polished by Newton's
// method in double; a double root (a grazing line) counts once. Returns how many (0..4). In quartic.cpp.
int solve_quartic(const double c[5], double roots[4]);

struct TorusSurface {
  static constexpr const char* name = "torus";
  static constexpr unsigned accepts = PinRadius | PinTube;
  static constexpr bool poles_on_axis = false;
  static constexpr bool face_dependent = false;  // the face context is not needed to sample a point
  static constexpr bool has_charts = false;
  Frame frame;
  double R = 1, r = 0.25;
  double eps = 0;  // closer than this to the axis (to the core circle) a point has no u (no v)
  NoiseLevel noise;

  double u_period() const { return 1; }
  double v_period() const { return 1; }

  static TorusSurface fit(const FitInput& in, const ProjectOptions& opt) {
    TorusSurface t;
    t.frame = in.frame;
    t.noise = in.noise;
    t.eps = in.pole_eps;
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (auto v : in.om.vertices()) {
      const Vec3d l = t.frame.local(in.om.point(v));
      const double rho = hypot_fast(l[0], l[1]);
      lo = std::min(lo, rho), hi = std::max(hi, rho);
    }
    // The core circle midway between the mesh's nearest and farthest distances from the axis; the tube just
    // enclosing the mesh around it.
    t.R = opt.radius.value_or(hi > 0 ? 0.5 * (lo + hi) : in.size);
    check_positive(t.R, "ProjectOptions::radius");
    double tube = 0;
    for (auto v : in.om.vertices()) {
      const Vec3d l = t.frame.local(in.om.point(v));
      tube = std::max(tube, hypot_fast(hypot_fast(l[0], l[1]) - t.R, l[2]));
    }
    t.r = opt.tube.value_or(tube > 0 ? tube : 0.25 * t.R);
    check_positive(t.r, "ProjectOptions::tube");
    return t;
  }
  FaceContext face_context(const Vec3d&) const { return {}; }

  SurfaceUV map(const SurfacePoint& p, const FaceContext& = {}) const {
    const Vec3d& l = p.q;
    SurfaceUV s;
    const double rho = hypot_fast(l[0], l[1]);
    const double w = rho - R, tube = hypot_fast(w, l[2]);
    s.u_defined = rho > std::max(eps, 1e-14 * R);
    s.v_defined = tube > std::max(eps, 1e-14 * R);
    if (s.u_defined) {
      s.u = angle_2pi(l[0], l[1]) / (2 * M_PI);
      s.du = Vec3d(-l[1], l[0], 0) / (2 * M_PI * rho * rho);
    }
    if (s.v_defined) {
      s.v = angle_2pi(w, l[2]) / (2 * M_PI);
      const double k = 1 / (2 * M_PI * tube * tube);  // d psi = (w dz - z dw) / tube^2, dw = (x dx + y dy) / rho
      const Vec3d dw = rho > 0 ? Vec3d(l[0] / rho, l[1] / rho, 0) : Vec3d(0, 0, 0);
      s.dv = k * (w * Vec3d(0, 0, 1) - l[2] * dw);
    }
    return s;
  }
  Vec3d point(double u, double v, Vec3d* dpdu = nullptr, Vec3d* dpdv = nullptr) const {
    const double th = 2 * M_PI * u, ps = 2 * M_PI * v;
    const double ct = std::cos(th), st = std::sin(th), cp = std::cos(ps), sp = std::sin(ps);
    const double rr = R + r * cp;
    if (dpdu) *dpdu = frame.world_dir(2 * M_PI * Vec3d(-rr * st, rr * ct, 0));
    if (dpdv) *dpdv = frame.world_dir(2 * M_PI * r * Vec3d(-sp * ct, -sp * st, cp));
    return frame.world(Vec3d(rr * ct, rr * st, r * sp));
  }
  // The line o + t d against the torus (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2): a quartic in t, solved in units of
  // R from the line's point nearest the centre (which keeps its coefficients of one magnitude).
  Roots intersect(const Vec3d& o, const Vec3d& d, const FaceContext& = {}, double par_tol = 0, bool = false) const {
    const double dn = d.norm();
    if (!(dn > par_tol) || !(dn > 0)) return {};
    const Vec3d e = d / dn;
    const double t0 = -dot(o, e);
    const Vec3d p = (o + t0 * e) / R;
    const double rr = r / R;
    const double b = dot(p, e), c = dot(p, p);  // |p + s e|^2 = s^2 + 2 b s + c
    const double axy = e[0] * e[0] + e[1] * e[1], bxy = p[0] * e[0] + p[1] * e[1], cxy = p[0] * p[0] + p[1] * p[1];
    const double k = c + 1 - rr * rr;
    const double coef[5] = {1, 4 * b, 4 * b * b + 2 * k - 4 * axy, 4 * b * k - 8 * bxy, k * k - 4 * cxy};
    double s[4];
    const int n = solve_quartic(coef, s);
    Roots out;
    for (int i = 0; i < n; ++i) out.add((t0 + s[i] * R) / dn);
    return out;
  }
  // The nearest point of the torus: toward the nearest point of the core circle. On the axis every point of the
  // core circle is nearest (u undefined; the reference direction is taken); on the core circle v is undefined.
  bool foot(const Vec3d& l, const FaceContext&, SurfacePoint& q) const {
    const double rho = hypot_fast(l[0], l[1]);
    const Vec3d core = rho > 0 ? Vec3d(R * l[0] / rho, R * l[1] / rho, 0) : Vec3d(R, 0, 0);
    const Vec3d off = l - core;
    const double len = off.norm();
    q = SurfacePoint(len > 0 ? core + off * (r / len) : l);
    return true;
  }
  std::vector<SurfaceField> fields() const { return {{"radius", {R}, "ProjectOptions::radius"}, {"tube", {r}, "ProjectOptions::tube"}}; }
};

}  // namespace texmap
