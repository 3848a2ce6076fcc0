// The torus, seed-style: points built from (u, v) by the closed form map back to (u, v); lines meet it where the
// closed form says; a torus mesh projected onto it gets its grid's (u, v) with seams in both directions. And every
// analytic surface's gradients of (u, v) against central differences.
#include "mapping/project/project_mesh.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

TorusSurface unit_torus(double R, double r) {
  TorusSurface t;
  t.frame = make_frame(Vec3d(0.5, -2, 1e3), Vec3d(1, 2, 2), Vec3d(1, 0, 0));
  t.R = R, t.r = r;
  return t;
}

TEST(Torus, PointsFromUVMapBackAndLinesMeetItWhereTheClosedFormSays) {
  const TorusSurface t = unit_torus(2.0, 0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const double u = U(rng), v = U(rng);
    Vec3d du, dv;
    const Vec3d p = t.point(u, v, &du, &dv);  // (R + r cos 2pi v) (cos 2pi u, sin 2pi u), r sin 2pi v in the frame
    const double th = 2 * M_PI * u, ps = 2 * M_PI * v;
    const Vec3d closed = t.frame.world(Vec3d((2.0 + 0.5 * std::cos(ps)) * std::cos(th), (2.0 + 0.5 * std::cos(ps)) * std::sin(th), 0.5 * std::sin(ps)));
    EXPECT_LT((p - closed).norm(), 1e-12);
    const SurfaceUV m = t.map(t.frame.local(p));
    EXPECT_NEAR(std::remainder(m.u - u, 1.0), 0, 1e-12);
    EXPECT_NEAR(std::remainder(m.v - v, 1.0), 0, 1e-12);
    // Foot: a point moved off the surface along the normal comes back to p.
    const Vec3d n = cross(du, dv).normalized();
    SurfacePoint q;
    t.foot(t.frame.local(p + 0.2 * n), {}, q);
    EXPECT_LT((t.frame.world(q.q) - p).norm(), 1e-12);
    // A line through p along the normal meets the torus at p (t = -0.3 from the point 0.3 out).
    const Vec3d o = t.frame.local(p + 0.3 * n), d = t.frame.local_dir(n);
    const Roots r = t.intersect(o, d);
    ASSERT_GE(r.n, 2) << "every normal line meets the torus at least twice";
    bool found = false;
    for (int k = 0; k < r.n; ++k) found |= std::abs(r.t[k] + 0.3) < 1e-9;
    EXPECT_TRUE(found) << u << " " << v;
  }
  // Along the axis: no intersection; through the hole in the plane z = 0: four, at R -+ r on both sides.
  const Roots axis = t.intersect(Vec3d(0, 0, -5), Vec3d(0, 0, 1));
  EXPECT_EQ(axis.n, 0);
  const Roots across = t.intersect(Vec3d(-5, 0, 0), Vec3d(1, 0, 0));
  ASSERT_EQ(across.n, 4);
  const double expect[4] = {5 - 2.5, 5 - 1.5, 5 + 1.5, 5 + 2.5};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(across.t[k], expect[k], 1e-12);
  // Grazing the top of the tube (z = r): one double root per side, counted once.
  const Roots top = t.intersect(Vec3d(-5, 0, 0.5), Vec3d(1, 0, 0));
  EXPECT_EQ(top.n, 2);
}

TEST(Torus, ProjectedTorusMeshGetsItsGridUVsWithSeamsBothWays) {
  // shapes::torus: vertex (i, j) at u = i / segments, v = j / sides (v from the outer equator, upwards).
  const int segs = 24, sides = 12;
  Mesh m = shapes::torus(segs, sides, 1.0, 0.35);
  for (auto v : m.om.vertices()) m.om.set_point(v, m.om.point(v) + Vec3d(1e4, -3e4, 2e4));
  ProjectOptions o;
  o.onto = "torus";
  const ProjectReport rep = project_mesh(m, o);
  const auto& t = std::get<TorusSurface>(rep.surface);
  EXPECT_NEAR(t.R, 1.0, 1e-9);
  EXPECT_NEAR(t.r, 0.35, 1e-9);
  for (auto f : m.om.faces()) {
    double ulo = 1e9, uhi = -1e9, vlo = 1e9, vhi = -1e9;
    for (auto h : m.om.fh_range(f)) {
      const Vec2d uv = m.om.texcoord2D(h);
      const Vec3d l = t.frame.local(m.om.point(m.om.to_vertex_handle(h)));
      double th = std::atan2(l[1], l[0]) / (2 * M_PI), ps = std::atan2(l[2], std::hypot(l[0], l[1]) - 1.0) / (2 * M_PI);
      EXPECT_NEAR(std::remainder(uv[0] - th, 1.0), 0, 1e-9);
      EXPECT_NEAR(std::remainder(uv[1] - ps, 1.0), 0, 1e-9);
      ulo = std::min(ulo, uv[0]), uhi = std::max(uhi, uv[0]), vlo = std::min(vlo, uv[1]), vhi = std::max(vhi, uv[1]);
    }
    // Continuous in both directions: one grid step wide, never the long way round.
    EXPECT_NEAR(uhi - ulo, 1.0 / segs, 1e-6);
    EXPECT_NEAR(vhi - vlo, 1.0 / sides, 1e-6);
  }
  // The faces on the u = 0 seam (one ring of `sides`) and on the v = 0 seam (one ring of `segs`) were unwrapped.
  EXPECT_EQ(rep.seam_faces, static_cast<size_t>(segs + sides - 1));
  EXPECT_EQ(rep.pole_corners, 0u);
  EXPECT_EQ(rep.outside, 0u);  // both periodic over a whole turn: nothing is outside
}

// Central differences of map() against its gradients, for every analytic surface of the registry.
template <class S>
void check_gradients(const S& s, const FaceContext& cx, const char* name) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3d l(U(rng), U(rng), U(rng));
    const SurfaceUV m = s.map(l, cx);
    if (!m.u_defined || !m.v_defined || std::hypot(l[0], l[1]) < 0.05) continue;
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      Vec3d a = l, b = l;
      a[k] -= h, b[k] += h;
      const SurfaceUV ma = s.map(a, cx), mb = s.map(b, cx);
      const double fu = std::remainder(mb.u - ma.u, s.u_period() > 0 ? s.u_period() : 1e300) / (2 * h);
      const double fv = std::remainder(mb.v - ma.v, s.v_period() > 0 ? s.v_period() : 1e300) / (2 * h);
      EXPECT_NEAR(m.du[k], fu, 1e-6 * (1 + std::abs(fu))) << name << " du/dx" << k << " at " << l;
      EXPECT_NEAR(m.dv[k], fv, 1e-6 * (1 + std::abs(fv))) << name << " dv/dx" << k << " at " << l;
    }
    ++checked;
  }
  EXPECT_GT(checked, 100) << name;
}

TEST(Surfaces, GradientsOfUVMatchCentralDifferences) {
  PlaneSurface p;
  p.ul = -1, p.ur = 3, p.vl = 0.5, p.vr = 2;
  check_gradients(p, {}, "plane");
  CylinderSurface c;
  c.R = 1.2, c.H = 3;
  check_gradients(c, {}, "cylinder");
  SphereSurface s;
  s.t0 = 0.3, s.t1 = 2.0, s.f0 = 0.2, s.f1 = 2.5;
  check_gradients(s, {}, "sphere part");
  check_gradients(SphereSurface{}, {}, "sphere");
  BoxSurface b;
  b.lo = Vec3d(-1, -2, -0.5), b.hi = Vec3d(2, 1, 3);
  for (int side = 0; side < 6; ++side) check_gradients(b, FaceContext{side, -1, Vec3d(0, 0, 0), 0}, "box side");
  check_gradients(unit_torus(1.0, 0.4), {}, "torus");
}

}  // namespace
}  // namespace texmap
