// Bump mapping against closed forms: a sinusoid on a plane, a smooth height on a sphere, the seed's own argument
// (bump normals approach the displaced surface's normals; on a sphere the dropped term B (N/|N|)_u is parallel to N,
// so the difference falls like e^2), normal-map round trips, and extremes.
#include "mapping/bump/normal_map.h"
#include "mapping/project/project_mesh.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace texmap {
namespace {

// A map whose value depends on u only: f(u) at texel centres, N texels wide (and 2 rows).
Texture u_map(int n, const std::function<double(double)>& f, Wrap wu = Wrap::Periodic) {
  Image img;
  img.width = n, img.height = 2, img.channels = 1;
  img.texels.resize(2 * n);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < n; ++x) img.at(x, y, 0) = static_cast<float>(f((x + 0.5) / n));
  return Texture(img, {wu, Wrap::Clamp});
}
double sinc(double x) { return x == 0 ? 1 : std::sin(x) / x; }

TEST(Bump, SinusoidOnAPlaneMatchesTheClosedForm) {
  const double a = 0.02, k = 3;
  const Texture map = u_map(4096, [&](double u) { return std::sin(2 * M_PI * k * u); });
  const int nx = 32;
  Mesh g = shapes::grid(nx, nx);
  BumpOptions o;
  o.scale = a;
  o.filter = Filter::Bilinear;
  const BumpReport r = bump_normals(g, map, o);
  EXPECT_TRUE(r.per_vertex);
  EXPECT_EQ(r.corners_unperturbed, 0u);
  // Central differences over +-h, h = half the UV spacing (1/32): B_u = a 2 pi k cos(2 pi k u) sinc(2 pi k h) exactly
  // for a sinusoid; the bilinear reconstruction of a 4096-texel map adds ~1e-5 relative. N' = (-B_u, 0, 1) normalized.
  const double h = 0.5 / nx;
  double worst = 0;
  for (auto v : g.om.vertices()) {
    const double u = g.om.point(v)[0];
    const double Bu = a * 2 * M_PI * k * std::cos(2 * M_PI * k * u) * sinc(2 * M_PI * k * h);
    const Vec3d want = Vec3d(-Bu, 0, 1).normalized();
    worst = std::max(worst, (g.om.normal(v) - want).norm());
  }
  EXPECT_LT(worst, 2e-5);
  EXPECT_GT(r.max_tilt_deg, 10);  // the bump is really there: atan(0.02 * 2 pi * 3 * 0.99) = 20 degrees
}

TEST(Bump, ClampedBorderUsesTheOneSidedDifference) {
  // A clamped map is flat past its border: a central difference across u = 0 or u = 1 would halve the derivative.
  // There the one-sided difference on the map's side is taken: B_u = a (F(1) - F(1 - h)) / h at u = 1 and
  // a (F(h) - F(0)) / h at u = 0, where F is the clamped map: F(1) = f(1 - 0.5/4096) and F(0) = f(0.5/4096), the
  // outermost texel centres (bilinear reconstruction of 4096 texels inside).
  const double a = 0.02, k = 1;
  auto f = [&](double u) { return std::sin(2 * M_PI * k * u); };
  const Texture map = u_map(4096, f, Wrap::Clamp);
  const int nx = 32;
  Mesh g = shapes::grid(nx, nx);
  BumpOptions o;
  o.scale = a;
  o.filter = Filter::Bilinear;
  bump_normals(g, map, o);
  const double h = 0.5 / nx;
  double worst_border = 0, worst_inside = 0;
  int border = 0;
  for (auto v : g.om.vertices()) {
    const double u = g.om.point(v)[0];
    double Bu;
    if (u == 1) Bu = a * (f(1 - 0.5 / 4096) - f(1 - h)) / h, ++border;
    else if (u == 0) Bu = a * (f(h) - f(0.5 / 4096)) / h, ++border;
    else Bu = a * (f(u + h) - f(u - h)) / (2 * h);
    const Vec3d want = Vec3d(-Bu, 0, 1).normalized();
    double& worst = (u == 0 || u == 1) ? worst_border : worst_inside;
    worst = std::max(worst, (g.om.normal(v) - want).norm());
    if (u == 1) {
      // Against the true derivative 2 pi a k cos(2 pi k): within the one-sided difference's O(h) error, where the
      // central difference across the clamp gave about half of it.
      const double true_bu = a * 2 * M_PI * k * std::cos(2 * M_PI * k);
      const Vec3d n = g.om.normal(v);
      EXPECT_NEAR(-n[0] / n[2], true_bu, 0.1 * true_bu);
    }
  }
  EXPECT_EQ(border, 2 * (nx + 1));
  EXPECT_LT(worst_border, 1e-4);
  EXPECT_LT(worst_inside, 1e-4);
}

// The unit sphere with sphere UVs and exactly radial input normals, B = A sin(2 pi u).
Mesh unit_sphere_with_uvs(int seg) {
  Mesh m = shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0, 0, 0), true);
  ProjectOptions po;
  po.onto = "sphere";
  po.center = Vec3d(0, 0, 0);
  po.radius = 1;
  project_mesh(m, po);
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) m.om.set_normal(v, m.om.point(v).normalized());
  return m;
}

// Analytic derivatives of P(u, v) = (cos t sin f, sin t sin f, cos f), t = 2 pi u, f = pi (1 - v).
void sphere_frame(double u, double v, Vec3d& P, Vec3d& Ou, Vec3d& Ov) {
  const double t = 2 * M_PI * u, f = M_PI * (1 - v);
  P = Vec3d(std::cos(t) * std::sin(f), std::sin(t) * std::sin(f), std::cos(f));
  Ou = 2 * M_PI * Vec3d(-std::sin(t) * std::sin(f), std::cos(t) * std::sin(f), 0);
  Ov = -M_PI * Vec3d(std::cos(t) * std::cos(f), std::sin(t) * std::cos(f), -std::sin(f));
}

TEST(Bump, SmoothHeightOnASphereMatchesTheClosedForm) {
  const int seg = 160;
  Mesh m = unit_sphere_with_uvs(seg);
  const double A = 0.05;
  const Texture map = u_map(8192, [](double u) { return std::sin(2 * M_PI * u); });
  BumpOptions o;
  o.scale = A;
  o.filter = Filter::Bilinear;
  bump_normals(m, map, o);
  double worst = 0;
  for (auto f : m.om.faces())
    for (auto he : m.om.fh_range(f)) {
      const auto v = m.om.to_vertex_handle(he);
      const Vec2d uv = m.om.texcoord2D(he);
      if (uv[1] < 0.25 || uv[1] > 0.75) continue;  // near the poles the lat-long triangles' error grows like cot(phi)
      Vec3d P, Ou, Ov;
      sphere_frame(uv[0], uv[1], P, Ou, Ov);
      // The corner's step: half the mean UV length of its two edges.
      const Vec2d pa = m.om.texcoord2D(m.om.prev_halfedge_handle(he)), pb = m.om.texcoord2D(m.om.next_halfedge_handle(he));
      const double h = 0.25 * ((pa - uv).norm() + (pb - uv).norm());
      const double Bu = A * 2 * M_PI * std::cos(2 * M_PI * uv[0]) * sinc(2 * M_PI * h);
      const Vec3d N = P;  // unit outward normal; |O_u x O_v| = 2 pi^2 sin f
      const Vec3d want = (cross(Ou, Ov).norm() * N + Bu * cross(N, Ov)).normalized();
      const Vec3d got = m.attrs.corner_normals ? m.om.normal(he) : m.om.normal(v);
      worst = std::max(worst, (got - want).norm());
    }
  // The mesh's own O_u, O_v (chords, least squares per face, averaged) differ from the analytic ones by O(spacing^2).
  EXPECT_LT(worst, 2e-3);
}

TEST(Bump, ApproachesTheDisplacedSurfaceLikeESquaredOnASphere) {
  const int seg = 160;
  const Mesh base = unit_sphere_with_uvs(seg);
  const Texture map = u_map(8192, [](double u) { return std::sin(2 * M_PI * u); });
  std::vector<double> diff;
  for (double e : {0.16, 0.08, 0.04, 0.02}) {
    Mesh m = base;
    BumpOptions o;
    o.scale = e;
    o.filter = Filter::Bilinear;
    bump_normals(m, map, o);
    double worst = 0;
    for (auto f : m.om.faces())
      for (auto he : m.om.fh_range(f)) {
        const Vec2d uv = m.om.texcoord2D(he);
        if (uv[1] < 0.25 || uv[1] > 0.75) continue;
        const Vec2d pa = m.om.texcoord2D(m.om.prev_halfedge_handle(he)), pb = m.om.texcoord2D(m.om.next_halfedge_handle(he));
        const double h = 0.25 * ((pa - uv).norm() + (pb - uv).norm());
        // The displaced surface O' = O + e B N/|N| with the height whose derivative the bump step sees
        // (B sinc(2 pi h)), its normal by central differences of the closed form (step 1e-5).
        auto Op = [&](double u, double v) {
          Vec3d P, Ou, Ov;
          sphere_frame(u, v, P, Ou, Ov);
          return P + e * std::sin(2 * M_PI * u) * sinc(2 * M_PI * h) * P;
        };
        const double d = 1e-5;
        const Vec3d Npu = (Op(uv[0] + d, uv[1]) - Op(uv[0] - d, uv[1])) / (2 * d);
        const Vec3d Npv = (Op(uv[0], uv[1] + d) - Op(uv[0], uv[1] - d)) / (2 * d);
        const Vec3d want = cross(Npu, Npv).normalized();
        const Vec3d got = m.attrs.corner_normals ? m.om.normal(he) : m.om.normal(m.om.to_vertex_handle(he));
        worst = std::max(worst, (got - want).norm());
      }
    diff.push_back(worst);
  }
  // First order agrees (the dropped term is parallel to N on a sphere): halving e quarters the difference, up to the
  // mesh's own first-order error (chords), which these sizes keep small.
  for (size_t i = 0; i < diff.size(); ++i) std::printf("e = %g: largest difference %.3g\n", 0.16 / (1 << i), diff[i]);
  EXPECT_LT(diff[1] / diff[0], 0.35);
  EXPECT_LT(diff[2] / diff[1], 0.35);
  EXPECT_LT(diff[3] / diff[2], 0.45);
}

TEST(Bump, NormalMapDecodesBackToTheBumpNormal) {
  // A plane grid over [0, 1/2]^2 in UV (so the other 3/4 of the map is background, with a gutter around the chart).
  Mesh g = shapes::grid(8, 8, 1.0, 1.0);
  for (auto h : g.om.halfedges())
    if (!g.om.is_boundary(h)) g.om.set_texcoord2D(h, 0.5 * g.om.texcoord2D(h));
  const double a = 0.05, k = 2;
  const Texture map = u_map(2048, [&](double u) { return std::sin(2 * M_PI * k * u); });
  BumpOptions b;
  b.scale = a;
  b.filter = Filter::Bilinear;
  for (bool green_up : {true, false}) {
    NormalMapOptions no;
    no.size = 64;
    no.green_up = green_up;
    NormalMapReport rep;
    const Image img = bake_normal_map(g, map, b, no, rep);
    EXPECT_EQ(rep.texels_covered, 32u * 32u);
    EXPECT_GT(rep.texels_dilated, 4u * 32u);
    test::TempDir d;
    for (int bits : {8, 16}) {
      write_image(img, d.file("n.png"), bits == 16);
      const Image back = read_image(d.file("n.png"));
      // Plane frame: N = +z, T = O_u / |O_u| = +x, sign +1. UV (s, t) = (x/2, y/2): O_u = (2, 0, 0), O_v = (0, 2, 0).
      double worst = 0;
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
          const double u = (x + 0.5) / 64;
          const Vec3d t(2 * back.at(x, y, 0) - 1, 2 * back.at(x, y, 1) - 1, 2 * back.at(x, y, 2) - 1);
          // Decoded here, not by the library's decoder: on the plane T = +x, B = sign N x T = +y (green up) or its
          // negation (green down, DirectX), so the world normal is (t.x, +-t.y, t.z), normalized.
          const Vec3d dec = Vec3d(t[0], green_up ? t[1] : -t[1], t[2]).normalized();
          // Texel step h = half a normal-map texel = 1/128; the height map's u advances as s does.
          const double Bu = a * 2 * M_PI * k * std::cos(2 * M_PI * k * u) * sinc(2 * M_PI * k / 128);
          // N' = |Ou x Ov| N + B_u (N x O_v) = 4 z + B_u (-2 x): direction (-B_u / 2, 0, 1).
          const Vec3d want = Vec3d(-Bu / 2, 0, 1).normalized();
          worst = std::max(worst, (dec - want).norm());
        }
      EXPECT_LT(worst, bits == 8 ? 1.2e-2 : 1e-4) << bits << " bits, green " << (green_up ? "up" : "down");
      // Beyond the gutter: the flat background (0.5, 0.5, 1).
      EXPECT_NEAR(back.at(60, 60, 2), 1.0, 1.0 / 255);
      EXPECT_NEAR(back.at(60, 60, 0), 0.5, 1.0 / 255);
    }
  }
}

TEST(Bump, ExtremesStayFiniteAndAreCounted) {
  Mesh g = shapes::grid(4, 4);
  // Collapse face 0's UVs to a point: no O_u, O_v there.
  for (auto h : g.om.fh_range(OpenMesh::FaceHandle(0))) g.om.set_texcoord2D(h, Vec2d(0.1, 0.1));
  const Texture map = u_map(256, [](double u) { return std::sin(2 * M_PI * u); });
  BumpOptions o;
  o.scale = 1e12;  // B_u of order 1e13: the normal is almost in the surface, but finite and unit
  const BumpReport r = bump_normals(g, map, o);
  EXPECT_EQ(r.faces_without_uv_area, 1u);
  for (auto h : g.om.halfedges()) {
    if (g.om.is_boundary(h)) continue;
    const Vec3d n = g.attrs.corner_normals ? g.om.normal(h) : g.om.normal(g.om.to_vertex_handle(h));
    ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]));
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  }
  // Degenerate input normals (zero): the corner keeps them, counted as unperturbed; nothing is NaN.
  Mesh z = shapes::grid(2, 2);
  z.attrs.vertex_normals = true;
  request_attributes(z);
  for (auto v : z.om.vertices()) z.om.set_normal(v, Vec3d(0, 0, 0));
  const BumpReport rz = bump_normals(z, map, BumpOptions{});
  EXPECT_EQ(rz.corners_unperturbed, rz.corners);
  for (auto h : z.om.halfedges())
    if (!z.om.is_boundary(h)) {
      const Vec3d n = z.attrs.corner_normals ? z.om.normal(h) : z.om.normal(z.om.to_vertex_handle(h));
      EXPECT_TRUE(std::isfinite(n[0]));
    }
  // Straight perturbed_normal with infinite slope gives back N.
  EXPECT_EQ(perturbed_normal(Vec3d(0, 0, 1), Vec3d(1, 0, 0), Vec3d(0, 1, 0), INFINITY, 0), Vec3d(0, 0, 1));
}

}  // namespace
}  // namespace texmap
