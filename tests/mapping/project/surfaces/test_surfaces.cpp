// S-mappings against the seed's formulas verbatim, and point -> (u,v) -> point round trips.
#include "mapping/project/surfaces/box.h"
#include "mapping/project/surfaces/cylinder.h"
#include "mapping/project/surfaces/plane.h"
#include "mapping/project/surfaces/sphere.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

TEST(Surfaces, SeedCylinder) {
  // Seed: a point (r cos t, r sin t, h z), 0 < t < 2pi, 0 < z < 1, maps to (t / 2pi, z).
  CylinderSurface c;
  c.R = 2.5;
  c.H = 4.0;  // h
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 1000; ++i) {
    const double t = 2 * M_PI * U(rng), z = U(rng);
    const SurfaceUV s = c.map(c.frame.local(Vec3d(c.R * std::cos(t), c.R * std::sin(t), c.H * z)));
    EXPECT_NEAR(s.u, t / (2 * M_PI), 1e-15);
    EXPECT_NEAR(s.v, z, 1e-15);
  }
}

TEST(Surfaces, SeedPartSphere) {
  // Seed: theta in [0, pi/2], phi in [pi/4, pi/2], (u, v) = (theta / (pi/2), ((pi/2) - phi) / (pi/4)).
  SphereSurface s;
  s.R = 3;
  s.t0 = 0, s.t1 = M_PI / 2, s.f0 = M_PI / 4, s.f1 = M_PI / 2;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 1000; ++i) {
    const double th = U(rng) * M_PI / 2, ph = M_PI / 4 + U(rng) * M_PI / 4;
    const Vec3d p(s.R * std::cos(th) * std::sin(ph), s.R * std::sin(th) * std::sin(ph), s.R * std::cos(ph));
    const SurfaceUV m = s.map(s.frame.local(p));
    EXPECT_NEAR(m.u, th / (M_PI / 2), 1e-14);
    EXPECT_NEAR(m.v, ((M_PI / 2) - ph) / (M_PI / 4), 1e-14);
  }
}

TEST(Surfaces, SeedYZPlaneWithBounds) {
  // Seed: the y-z plane, (u, v) = ((y - yl) / (yr - yl), (z - zl) / (zr - zl)). Normal +x, u along +y: v along
  // x cross y = +z.
  PlaneSurface p;
  p.frame.a = Vec3d(1, 0, 0), p.frame.r = Vec3d(0, 1, 0), p.frame.s = cross(p.frame.a, p.frame.r);
  ASSERT_EQ(p.frame.s, Vec3d(0, 0, 1));
  const double yl = -2, yr = 3, zl = 1, zr = 1.5;
  p.ul = yl, p.ur = yr, p.vl = zl, p.vr = zr;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-5, 5);
  for (int i = 0; i < 1000; ++i) {
    const double y = U(rng), z = U(rng);
    const SurfaceUV m = p.map(p.frame.local(Vec3d(0, y, z)));
    EXPECT_NEAR(m.u, (y - yl) / (yr - yl), 1e-15);
    EXPECT_NEAR(m.v, (z - zl) / (zr - zl), 1e-14);
  }
}

Frame random_frame(std::mt19937& rng) {
  std::normal_distribution<double> N(0, 1);
  Frame f;
  f.c = Vec3d(N(rng), N(rng), N(rng)) * 10;
  f.a = Vec3d(N(rng), N(rng), N(rng)).normalized();
  Vec3d r = Vec3d(N(rng), N(rng), N(rng));
  f.r = (r - dot(r, f.a) * f.a).normalized();
  f.s = cross(f.a, f.r);
  return f;
}

TEST(Surfaces, RoundTripsPointUVPoint) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(0.001, 0.999);
  for (int i = 0; i < 2000; ++i) {
    const Frame f = random_frame(rng);
    const double u = U(rng), v = U(rng);
    auto check = [&](const auto& s, double scale) {
      const Vec3d p = s.point(u, v);
      const SurfaceUV m = s.map(s.frame.local(p));
      EXPECT_NEAR(m.u, u, 1e-12) << i;
      EXPECT_NEAR(m.v, v, 1e-12) << i;
      EXPECT_LE((s.point(m.u, m.v) - p).norm(), 1e-12 * scale) << i;
    };
    PlaneSurface pl;
    pl.frame = f;
    pl.ul = -3, pl.ur = 4, pl.vl = 1, pl.vr = 9;
    check(pl, 20);
    CylinderSurface cy;
    cy.frame = f;
    cy.R = 0.5 + U(rng);
    cy.H = 2;
    check(cy, 20);
    SphereSurface sp;
    sp.frame = f;
    sp.R = 1 + U(rng);
    check(sp, 20);
    sp.t0 = -0.3, sp.t1 = 1.2, sp.f0 = 0.5, sp.f1 = 2.0;
    check(sp, 20);
  }
}

TEST(Surfaces, DerivativesMatchFiniteDifferences) {
  SphereSurface s;
  s.R = 2;
  s.t0 = 0.2, s.t1 = 5.0, s.f0 = 0.3, s.f1 = 2.9;
  CylinderSurface c;
  c.R = 1.5, c.H = 3;
  const double h = 1e-6;
  for (double u : {0.1, 0.45, 0.8})
    for (double v : {0.2, 0.5, 0.7}) {
      Vec3d du, dv;
      s.point(u, v, &du, &dv);
      EXPECT_LE((du - (s.point(u + h, v) - s.point(u - h, v)) / (2 * h)).norm(), 1e-6);
      EXPECT_LE((dv - (s.point(u, v + h) - s.point(u, v - h)) / (2 * h)).norm(), 1e-6);
      c.point(u, v, &du, &dv);
      EXPECT_LE((du - (c.point(u + h, v) - c.point(u - h, v)) / (2 * h)).norm(), 1e-6);
      EXPECT_LE((dv - (c.point(u, v + h) - c.point(u, v - h)) / (2 * h)).norm(), 1e-6);
    }
}

TEST(Surfaces, PolesAndAxisHaveNoThetaAndNoNaN) {
  SphereSurface s;
  for (const Vec3d& p : {Vec3d(0, 0, 1), Vec3d(0, 0, -1), Vec3d(0, 0, 0), Vec3d(-0.0, 0, 1)}) {
    const SurfaceUV m = s.map(p);
    EXPECT_FALSE(m.u_defined);
    EXPECT_TRUE(std::isfinite(m.u) && std::isfinite(m.v));
  }
  EXPECT_NEAR(s.map(Vec3d(0, 0, 1)).v, 1.0, 0);   // v = 1 at the pole in direction a
  EXPECT_NEAR(s.map(Vec3d(0, 0, -1)).v, 0.0, 0);
  EXPECT_FALSE(s.map(Vec3d(0, 0, 0)).v_defined);
  CylinderSurface c;
  const SurfaceUV m = c.map(Vec3d(0, 0, 0.5));
  EXPECT_FALSE(m.u_defined);
  EXPECT_NEAR(m.v, 0.5, 0);
  // theta in [0, 2pi): the seam itself maps to u = 0, never to 1.
  EXPECT_EQ(c.map(Vec3d(1, -0.0, 0)).u, 0.0);
  EXPECT_LT(c.map(Vec3d(1, -1e-300, 0)).u, 1.0);
}

TEST(Surfaces, BoxSidesAreDisjointCellsSeenFromOutside) {
  BoxSurface b;
  b.lo = Vec3d(-1, -2, -3), b.hi = Vec3d(1, 2, 3);
  const Vec3d dirs[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  for (int side = 0; side < 6; ++side) {
    EXPECT_EQ(BoxSurface::side_for(dirs[side]), side);
    // The side's own centre maps to its cell's centre.
    const Vec3d centre = Vec3d(dirs[side][0] * (dirs[side][0] > 0 ? b.hi[0] : -b.lo[0]), dirs[side][1] * (dirs[side][1] > 0 ? b.hi[1] : -b.lo[1]),
                               dirs[side][2] * (dirs[side][2] > 0 ? b.hi[2] : -b.lo[2]));
    const SurfaceUV m = b.map(centre, FaceContext{side, -1});
    EXPECT_NEAR(m.u, (side % 3 + 0.5) / 3, 1e-15);
    EXPECT_NEAR(m.v, ((side < 3 ? 1 : 0) + 0.5) / 2, 1e-15);
    // Not mirrored: moving along (u direction) x (v direction) = outward normal. Take two small steps on the side.
    const int k = side % 3;
    Vec3d e1(0, 0, 0), e2(0, 0, 0);
    e1[(k + 1) % 3] = 0.1, e2[(k + 2) % 3] = 0.1;
    const SurfaceUV a = b.map(centre + e1, FaceContext{side, -1}), c = b.map(centre + e2, FaceContext{side, -1});
    const double du1 = a.u - m.u, dv1 = a.v - m.v, du2 = c.u - m.u, dv2 = c.v - m.v;
    // Orientation of (e1, e2) in UV times orientation of (e1, e2) w.r.t. the outward normal must be positive.
    const double uv_orient = du1 * dv2 - dv1 * du2;
    const double geo_orient = dot(cross(e1, e2), dirs[side]);
    EXPECT_GT(uv_orient * geo_orient, 0) << side;
  }
}

}  // namespace
}  // namespace texmap
