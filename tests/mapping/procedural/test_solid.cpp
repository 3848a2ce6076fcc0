// Solid textures: noise properties, band-limiting against a supersampled reference, object-space invariance,
// turbulence's mean kept, and displacement through the adaptive code.
#include "mapping/displace/displace.h"
#include "mapping/procedural/solid_texture.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace texmap {
namespace {

TEST(Solid, NoiseIsDeterministicBoundedAndZeroOnTheLattice) {
  const PerlinNoise a(7), b(7), c(8);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-50, 50);
  int differ = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3d p(U(rng), U(rng), U(rng));
    ASSERT_EQ(a(p), b(p));
    ASSERT_LE(std::abs(a(p)), 1.0);
    differ += a(p) != c(p);
  }
  EXPECT_GT(differ, 19000);
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int z = -3; z <= 3; ++z) EXPECT_EQ(a(Vec3d(x, y, z)), 0.0);
  EXPECT_GT(a.mean_abs(), 0.1);
  EXPECT_LT(a.mean_abs(), 0.4);
}

TEST(Solid, BandLimitingBeatsTheUnlimitedSumOnACoarseMesh) {
  // A coarse grid (spacing 1/8) with 8 octaves from frequency 2: octaves above 4 cycles per unit cannot be carried.
  SolidOptions so;
  so.kind = NoiseKind::FBm;
  so.params = NoiseParams{2, 8, 2, 0.7};
  so.seed = 3;
  const SolidTexture limited(so);
  so.band_limit = false;
  const SolidTexture unlimited(so);
  const double h = 1.0 / 8;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(0, 1);
  double el = 0, eu = 0;
  int n = 0;
  for (int iy = 0; iy <= 8; ++iy)
    for (int ix = 0; ix <= 8; ++ix, ++n) {
      const Vec3d p(ix * h, iy * h, 0.37);
      // Reference: the full sum averaged over the vertex's footprint (a box of side h, 400 samples).
      double ref = 0;
      for (int s = 0; s < 400; ++s) ref += unlimited.value(p + Vec3d((U(rng) - 0.5) * h, (U(rng) - 0.5) * h, 0), 0);
      ref /= 400;
      el += std::pow(limited.value(p, h) - ref, 2);
      eu += std::pow(unlimited.value(p, h) - ref, 2);
    }
  el = std::sqrt(el / n), eu = std::sqrt(eu / n);
  std::printf("RMS deviation from the footprint average: band-limited %.4f, unlimited %.4f\n", el, eu);
  EXPECT_LT(el, 0.8 * eu);
}

TEST(Solid, MovingTheObjectWithItsFrameChangesNothing) {
  Mesh m = shapes::grid(8, 8);
  for (auto v : m.om.vertices()) m.om.set_point(v, m.om.point(v) + Vec3d(0, 0, 0.25));
  SolidOptions so;
  so.kind = NoiseKind::Turbulence;
  so.offset = Vec3d(0.5, -1, 2);
  so.scale = Vec3d(2, 2, 4);
  Mesh a = m;
  bake_solid_color(a, SolidTexture(so));
  // Translate by a vector whose sums with these coordinates are exact in binary.
  const Vec3d t(8, -16, 4);
  Mesh b = m;
  for (auto v : b.om.vertices()) b.om.set_point(v, b.om.point(v) + t);
  so.offset += t;
  bake_solid_color(b, SolidTexture(so));
  for (auto v : a.om.vertices()) EXPECT_EQ(a.om.color(v), b.om.color(v));
}

TEST(Solid, TurbulenceKeepsItsMeanWhenOctavesAreDropped) {
  SolidOptions so;
  so.kind = NoiseKind::Turbulence;
  so.params = NoiseParams{4, 8, 2, 0.6};
  const SolidTexture t(so);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 20);
  double full = 0, coarse = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const Vec3d p(U(rng), U(rng), U(rng));
    full += t.value(p, 0);
    coarse += t.value(p, 0.05);  // only the first octaves survive
  }
  EXPECT_NEAR(coarse / n, full / n, 0.01 * full / n + 2e-3);
}

TEST(Solid, DisplacesThroughTheAdaptiveCode) {
  Mesh s = shapes::uv_sphere(16, 8);
  SolidOptions so;
  so.params = NoiseParams{2, 4, 2, 0.5};
  const SolidTexture tex(so);
  DisplaceOptions o;
  o.scale = 0.1;
  o.tolerance = 0.01;
  const HeightSource src = [&tex](const Vec3d& p, const Vec2d&, double, double h) { return tex.value(p, h); };
  const DisplaceReport r = displace_mesh(s, src, false, o);
  EXPECT_TRUE(r.tolerance_reached);
  EXPECT_GT(r.faces_out, r.faces_in);
  EXPECT_FALSE(s.attrs.corner_uvs);  // no UVs were needed nor invented
  for (auto h : s.om.halfedges()) ASSERT_FALSE(s.om.is_boundary(h));
}

}  // namespace
}  // namespace texmap
