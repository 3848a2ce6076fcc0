// Displacement against closed forms: nothing moves when nothing should, the output lies on the exact displaced
// surface, the measured error (dense sampling, independent of the refinement's test points) is within the tolerance,
// closed meshes stay closed across UV seams, and the extremes stop and report.
#include "mapping/displace/displace.h"
#include "mapping/project/project_mesh.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace texmap {
namespace {

Texture map_of(int n, const std::function<double(double, double)>& f, WrapMode w = {Wrap::Periodic, Wrap::Periodic}) {
  Image img;
  img.width = img.height = n, img.channels = 1;
  img.texels.resize(static_cast<size_t>(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) img.at(x, y, 0) = static_cast<float>(f((x + 0.5) / n, (y + 0.5) / n));
  return Texture(img, w);
}

// A Gaussian bump plus a sinusoid, periodic in both axes (so the plane's edges see no clamping).
double plane_height(double x, double y) {
  auto wrapd = [](double d) { return d - std::nearbyint(d); };
  const double dx = wrapd(x - 0.5), dy = wrapd(y - 0.5);
  return std::exp(-(dx * dx + dy * dy) / (2 * 0.08 * 0.08)) + 0.2 * std::sin(2 * M_PI * 3 * x);
}

TEST(Displace, NothingMovesWhenNothingShould) {
  const Mesh base = shapes::grid(3, 3);
  const Texture m = map_of(64, plane_height);
  Mesh a = base;
  DisplaceOptions o;
  o.scale = 0;
  displace_mesh(a, m, o);
  ASSERT_EQ(a.om.n_faces(), base.om.n_faces());
  for (auto v : a.om.vertices()) EXPECT_EQ(a.om.point(v), base.om.point(v));
  // A map equal to the midlevel everywhere.
  const Texture flat = map_of(16, [](double, double) { return 0.5; });
  Mesh b = base;
  o.scale = 3;
  o.midlevel = 0.5;
  const DisplaceReport r = displace_mesh(b, flat, o);
  EXPECT_EQ(r.faces_out, base.om.n_faces());
  for (auto v : b.om.vertices()) EXPECT_EQ(b.om.point(v), base.om.point(v));
}

// Largest vertical distance between the output (random points of every triangle) and the exact height field.
double dense_error(const Mesh& m, double a, std::function<double(double, double)> h) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  double worst = 0;
  for (auto f : m.om.faces()) {
    std::vector<Vec3d> p;
    for (auto v : m.om.fv_range(f)) p.push_back(m.om.point(v));
    for (size_t k = 1; k + 1 < p.size(); ++k)
      for (int s = 0; s < 12; ++s) {
        double b1 = U(rng), b2 = U(rng);
        if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
        const Vec3d q = (1 - b1 - b2) * p[0] + b1 * p[k] + b2 * p[k + 1];
        worst = std::max(worst, std::abs(q[2] - a * h(q[0], q[1])));
      }
  }
  return worst;
}

TEST(Displace, PlaneLiesOnTheExactSurfaceWithinTheTolerance) {
  const double a = 0.05;
  const Texture m = map_of(1024, plane_height);
  for (double T : {3e-3, 1e-3}) {
    Mesh g = shapes::grid(2, 2);
    DisplaceOptions o;
    o.scale = a;
    o.tolerance = T;
    o.filter = Filter::Bilinear;
    const DisplaceReport r = displace_mesh(g, m, o);
    EXPECT_TRUE(r.tolerance_reached);
    EXPECT_LE(r.estimated_error, T);
    EXPECT_EQ(r.flipped_faces, 0u);
    // Every vertex on the exact surface, within the bilinear reconstruction of a 1024^2 map (~(pi k / n)^2 / 8 of
    // the height's scale, 1e-5 here).
    double on = 0;
    for (auto v : g.om.vertices()) {
      const Vec3d p = g.om.point(v);
      on = std::max(on, std::abs(p[2] - a * plane_height(p[0], p[1])));
    }
    EXPECT_LT(on, 2e-5);
    // Between the test points the error can exceed T a little (curvature between them); dense sampling bounds it.
    EXPECT_LT(dense_error(g, a, plane_height), 1.5 * T) << T;
    // Flat regions stay coarse: far fewer faces than a uniform subdivision fine enough everywhere.
    EXPECT_LT(r.faces_out, 2u * 4096u);
  }
}

TEST(Displace, ClosedSphereStaysClosedAcrossTheSeam) {
  Mesh s = shapes::uv_sphere(24, 12);
  ProjectOptions po;
  po.onto = "sphere";
  project_mesh(s, po);
  // Smooth on the sphere: depends on v only (constant at each pole).
  const Texture m = map_of(256, [](double, double v) { return 0.5 + 0.5 * std::cos(2 * M_PI * 2 * v); }, {Wrap::Periodic, Wrap::Clamp});
  DisplaceOptions o;
  o.scale = 0.1;
  o.tolerance = 2e-3;
  const DisplaceReport r = displace_mesh(s, m, o);
  EXPECT_TRUE(r.tolerance_reached);
  EXPECT_GT(r.seam_positions, 0u);
  EXPECT_GT(r.faces_out, r.faces_in);
  for (auto h : s.om.halfedges()) ASSERT_FALSE(s.om.is_boundary(h));
  for (auto v : s.om.vertices()) ASSERT_TRUE(std::isfinite(s.om.point(v)[0]));
}

TEST(Displace, ExtremesStopAndReport) {
  // A 1 x 1 map: every point moves by the same amount along its normal; a sphere of radius 1 becomes one of 1.25.
  Mesh s = shapes::uv_sphere(16, 8);
  ProjectOptions po;
  po.onto = "sphere";
  project_mesh(s, po);
  s.attrs.vertex_normals = true;
  request_attributes(s);
  for (auto v : s.om.vertices()) s.om.set_normal(v, s.om.point(v).normalized());
  Image one;
  one.width = one.height = 1, one.channels = 1;
  one.texels = {1.0f};
  DisplaceOptions o;
  o.scale = 0.25;
  o.tolerance = 1.0;  // coarse: the uniform offset alone is tested
  Mesh a = s;
  displace_mesh(a, Texture(one), o);
  for (auto v : a.om.vertices()) EXPECT_NEAR(a.om.point(v).norm(), 1.25, 1e-12);
  // Values of 0 and 1 only (a hard checker) with a tolerance below what double precision resolves: stops at
  // max_faces, says so, never runs forever.
  const Texture hard = map_of(8, [](double x, double y) { return ((static_cast<int>(x * 8) + static_cast<int>(y * 8)) & 1) ? 1.0 : 0.0; });
  Mesh g = shapes::grid(2, 2);
  o.scale = 0.1;
  o.tolerance = 1e-300;
  o.max_faces = 3000;
  o.filter = Filter::Nearest;
  const DisplaceReport r = displace_mesh(g, hard, o);
  EXPECT_FALSE(r.tolerance_reached);
  // --max-faces is a limit, never overshot (issue 15): the round that would pass it is not taken, and a round at most
  // quadruples the faces, so the output has more than a quarter of the limit.
  EXPECT_LE(r.faces_out, 3000u);
  EXPECT_GT(r.faces_out, 3000u / 4);
  EXPECT_EQ(r.stop_reason, "face limit");
  // Displacement that folds the surface is reported: a cylinder pushed inwards by more than its radius turns over
  // around its axis (one principal direction inverts). (A sphere pushed through its centre does not count: both
  // directions invert and every face keeps its orientation.)
  Mesh f = shapes::cylinder(16, 2, 1.0, 2.0);
  ProjectOptions pc;
  pc.onto = "cylinder";
  project_mesh(f, pc);
  o = DisplaceOptions{};
  o.scale = -2.5;
  o.tolerance = 1.0;
  const DisplaceReport rf = displace_mesh(f, Texture(one), o);
  EXPECT_EQ(rf.flipped_faces, f.om.n_faces());
  // --uniform: a single quad, fan-split into 2 triangles, each split into 4^2 at level 2.
  Mesh q = shapes::grid(1, 1);
  o = DisplaceOptions{};
  o.scale = 0.01;
  o.uniform = 2;
  const DisplaceReport ru = displace_mesh(q, map_of(16, plane_height), o);
  EXPECT_EQ(ru.faces_out, 32u);
}

}  // namespace
}  // namespace texmap
