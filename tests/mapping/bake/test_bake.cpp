// texmap bake against closed forms: heights of a displaced sphere solved on the analytic surface, normals of the
// analytic surface, ambient occlusion between parallel planes, a high mesh equal to the low one, misses.
#include "mapping/bake/bake.h"
#include "mapping/bump/normal_map.h"
#include "mapping/bump/surface_derivatives.h"
#include "mapping/bump/tangent_frames.h"
#include "mapping/displace/displace.h"
#include "mapping/project/project_mesh.h"
#include "mapping/texture/texture.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace texmap {
namespace {

// The displacement of the high sphere: r = 1 + h(direction).
double bump(const Vec3d& d) { return 0.02 * std::sin(3 * std::atan2(d[1], d[0])) * std::sin(std::acos(std::clamp(d[2], -1.0, 1.0))); }

// A lat-long sphere with sphere UVs and its exact radial normals as vertex normals.
Mesh low_sphere(int seg) {
  Mesh m = shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0, 0, 0), true);
  ProjectOptions o;
  o.onto = "sphere";
  o.center = Vec3d(0, 0, 0);
  project_mesh(m, o);
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) m.om.set_normal(v, m.om.point(v).normalized());
  return m;
}

Mesh high_sphere(int seg, bool displaced) {
  Mesh m = shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0, 0, 0), true);
  if (displaced)
    for (auto v : m.om.vertices()) {
      const Vec3d d = m.om.point(v).normalized();
      m.om.set_point(v, d * (1 + bump(d)));
    }
  return m;
}

// The low surface's point and normal at UV (u, v), found in the test by brute force over the low triangles.
bool low_at(const Mesh& low, const Vec2d& uv, Vec3d& P, Vec3d& N) {
  for (auto f : low.om.faces()) {
    std::vector<OpenMesh::HalfedgeHandle> hs;
    for (auto h : low.om.fh_range(f)) hs.push_back(h);
    const Vec2d a = low.om.texcoord2D(hs[0]), b = low.om.texcoord2D(hs[1]), c = low.om.texcoord2D(hs[2]);
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (area == 0) continue;
    const double l1 = ((uv[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (uv[1] - a[1])) / area;
    const double l2 = ((b[0] - a[0]) * (uv[1] - a[1]) - (uv[0] - a[0]) * (b[1] - a[1])) / area;
    const double l0 = 1 - l1 - l2;
    if (l0 < 0 || l1 < 0 || l2 < 0) continue;
    const auto pt = [&](int i) { return low.om.point(low.om.to_vertex_handle(hs[i])); };
    const auto nm = [&](int i) { return Vec3d(low.om.normal(low.om.to_vertex_handle(hs[i]))); };
    P = l0 * pt(0) + l1 * pt(1) + l2 * pt(2);
    N = (l0 * nm(0) + l1 * nm(1) + l2 * nm(2)).normalized();
    return true;
  }
  return false;
}

TEST(Bake, HeightsAndNormalsOfADisplacedSphereMatchTheAnalyticSurface) {
  const Mesh low = low_sphere(24), high = high_sphere(600, true);
  BakeOptions o;
  o.width = o.height = 64;
  o.maps = BakeHeight | BakeNormal | BakePosition;
  o.max_front = o.max_rear = 0.1;
  BakeReport rep;
  const auto maps = bake_maps(low, high, o, rep);
  EXPECT_EQ(rep.misses, 0u);
  EXPECT_GT(rep.hits, 3000u);
  const Image& hm = maps.at("height");
  const Image& nm = maps.at("normal");
  double worst_h = 0, worst_n = 0;
  int checked = 0;
  for (int y = 2; y < 62; y += 3)
    for (int x = 1; x < 64; x += 3) {
      Vec3d P, N;
      if (!low_at(low, Vec2d((x + 0.5) / 64, (y + 0.5) / 64), P, N)) continue;
      // The analytic surface along the ray: F(s) = |P + s N| - 1 - h(dir) = 0, by bisection on [-0.1, 0.1].
      auto F = [&](double s) {
        const Vec3d q = P + s * N;
        return q.norm() - 1 - bump(q.normalized());
      };
      double a = -0.1, b = 0.1;
      ASSERT_LT(F(a) * F(b), 0);
      for (int it = 0; it < 80; ++it) {
        const double m = 0.5 * (a + b);
        (F(a) * F(m) <= 0 ? b : a) = m;
      }
      const double s = 0.5 * (a + b);
      worst_h = std::max(worst_h, std::abs(hm.at(x, y, 0) - s));
      // The analytic normal: the gradient of |q| - 1 - h(q / |q|), by central differences.
      const Vec3d q = P + s * N;
      Vec3d g;
      for (int k = 0; k < 3; ++k) {
        Vec3d e(0, 0, 0);
        e[k] = 1e-6;
        g[k] = ((q + e).norm() - bump((q + e).normalized()) - (q - e).norm() + bump((q - e).normalized())) / 2e-6;
      }
      g.normalize();
      const Vec3d baked(2.0 * nm.at(x, y, 0) - 1, 2.0 * nm.at(x, y, 1) - 1, 2.0 * nm.at(x, y, 2) - 1);
      worst_n = std::max(worst_n, std::acos(std::clamp(dot(baked.normalized(), g), -1.0, 1.0)));
      ++checked;
    }
  EXPECT_GT(checked, 300);
  // The high mesh's own interpolation error: its sagitta (1 - cos(pi/600)) and the bump's curvature over a triangle
  // (amplitude 0.02 x (3 x pi/600)^2 / 8): well under 1e-4 in height; its interpolated vertex normals err by a few
  // times the angle a triangle spans of the bump's slope (0.06 x 3 x pi/600 = 1e-3 rad; measured 2.7e-5).
  EXPECT_LT(worst_h, 1e-4);
  EXPECT_LT(worst_n, 1e-3);
  std::printf("displaced sphere: height error %.3g, normal error %.3g rad over %d texels\n", worst_h, worst_n, checked);
}

// The tangent-space map, decoded by texmap's own decoder (the one texmap bump's normal maps are checked with) in the
// low mesh's frames at each texel, gives back the object-space map (largest difference over the texels checked).
double tangent_decode_error(const Mesh& low, const Mesh& high, int size, bool green_up, int& checked) {
  BakeOptions o;
  o.width = o.height = size;
  o.maps = BakeNormal;
  o.max_front = o.max_rear = 0.2;
  BakeReport rep;
  const auto object = bake_maps(low, high, o, rep).at("normal");
  const FaceDerivatives fd = face_derivatives(low.om);
  const std::vector<CornerFrame> frames = corner_frames(low, fd);
  const std::vector<CornerTangent> tangents = corner_tangents(low, fd, frames);
  o.tangent_space = true;
  o.green_up = green_up;
  const auto tangent = bake_maps(low, high, o, rep).at("normal");
  double worst = 0;
  checked = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      // The texel's triangle and barycentrics, by brute force over the fan triangles.
      const Vec2d uv((x + 0.5) / size, (y + 0.5) / size);
      bool done = false;
      for (auto f : low.om.faces()) {
        std::vector<OpenMesh::HalfedgeHandle> all;
        for (auto h : low.om.fh_range(f)) all.push_back(h);
        for (size_t k = 1; k + 1 < all.size() && !done; ++k) {
          const OpenMesh::HalfedgeHandle hs[3] = {all[0], all[k], all[k + 1]};
          const Vec2d a = low.om.texcoord2D(hs[0]), b = low.om.texcoord2D(hs[1]), c = low.om.texcoord2D(hs[2]);
          const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
          if (area == 0) continue;
          const double l1 = ((uv[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (uv[1] - a[1])) / area;
          const double l2 = ((b[0] - a[0]) * (uv[1] - a[1]) - (uv[0] - a[0]) * (b[1] - a[1])) / area;
          const double bary[3] = {1 - l1 - l2, l1, l2};
          if (bary[0] < 1e-9 || l1 < 1e-9 || l2 < 1e-9) continue;  // inside, away from edges (no tie between faces)
          Vec3d N[3], T[3];
          for (int i = 0; i < 3; ++i) N[i] = frames[static_cast<size_t>(hs[i].idx())].N, T[i] = tangents[static_cast<size_t>(hs[i].idx())].T;
          const double sign = tangents[static_cast<size_t>(hs[0].idx())].sign;
          const Vec3d t(2.0 * tangent.at(x, y, 0) - 1, 2.0 * tangent.at(x, y, 1) - 1, 2.0 * tangent.at(x, y, 2) - 1);
          const Vec3d got = decode_tangent_normal(t, N, T, sign, bary, green_up);
          const Vec3d want(2.0 * object.at(x, y, 0) - 1, 2.0 * object.at(x, y, 1) - 1, 2.0 * object.at(x, y, 2) - 1);
          worst = std::max(worst, (got - want.normalized()).norm());
          ++checked;
          done = true;
        }
        if (done) break;
      }
    }
  return worst;
}

TEST(Bake, TangentSpaceDecodesToTheObjectSpaceNormals) {
  const Mesh low = low_sphere(16), high = high_sphere(300, true);
  for (bool green_up : {true, false}) {
    int checked = 0;
    EXPECT_LT(tangent_decode_error(low, high, 48, green_up, checked), 1e-5) << "green up " << green_up;  // float texels
    EXPECT_GT(checked, 1000);
  }
}

// Mirrored UVs: the strip [0, 2] x [0, 1] whose right half is laid out mirrored beside the left (u = x / 2 on the left,
// u = 1 - (x - 1) / 2 on the right): its faces get the other bitangent sign, are counted, and decode right.
TEST(Bake, MirroredHalvesGetTheirOwnBitangentSign) {
  Mesh low = shapes::grid(8, 4, 2.0, 1.0);
  size_t mirrored = 0;
  for (auto f : low.om.faces()) {
    bool right = true;
    for (auto h : low.om.fh_range(f)) right &= low.om.point(low.om.to_vertex_handle(h))[0] >= 1 - 1e-12;
    for (auto h : low.om.fh_range(f)) {
      const Vec3d p = low.om.point(low.om.to_vertex_handle(h));
      low.om.set_texcoord2D(h, Vec2d(right ? 1 - (p[0] - 1) / 2 : p[0] / 2, p[1]));
    }
    mirrored += right ? 2 : 0;  // two fan triangles per quad
  }
  // High: a bumpy sheet over the strip.
  Mesh high = shapes::grid(120, 60, 2.0, 1.0);
  for (auto v : high.om.vertices()) {
    Vec3d p = high.om.point(v);
    p[2] = 0.03 * std::sin(3 * p[0]) * std::cos(4 * p[1]);
    high.om.set_point(v, p);
  }
  BakeOptions o;
  o.width = o.height = 8;
  o.maps = BakeHeight;
  BakeReport rep;
  bake_maps(low, high, o, rep);
  EXPECT_EQ(rep.mirrored_faces, mirrored);
  int checked = 0;
  EXPECT_LT(tangent_decode_error(low, high, 64, true, checked), 1e-5);
  EXPECT_GT(checked, 2000);
  // The frames in closed form on this flat strip: N = +z everywhere; T = +x on the left, -x on the mirrored right;
  // B = +y on both (the bitangent sign -1 on the right is what keeps it so). So the tangent-space value is
  // (n.x, n.y, n.z) of the object-space normal on the left and (-n.x, n.y, n.z) on the right.
  o.width = o.height = 64;
  o.maps = BakeNormal;
  const Image obj = bake_maps(low, high, o, rep).at("normal");
  o.tangent_space = true;
  const Image tan = bake_maps(low, high, o, rep).at("normal");
  double worst = 0;
  for (int y = 1; y < 63; ++y)
    for (int x = 1; x < 63; ++x) {
      if (x == 31 || x == 32) continue;  // the fold between the halves
      const bool right = x >= 32;
      for (int c = 0; c < 3; ++c) {
        const double n = 2.0 * obj.at(x, y, c) - 1, t = 2.0 * tan.at(x, y, c) - 1;
        worst = std::max(worst, std::abs(t - (c == 0 && right ? -n : n)));
      }
    }
  EXPECT_LT(worst, 1e-5);
}

// Bake then displace: the low sphere displaced by its baked height map lands on the analytic high surface, within
// what the map's resolution allows. The height map of a faceted low mesh has a kink at every low vertex (the flat faces
// fall away from the sphere linearly, at up to tan(sqrt(2) pi / 24) = 0.19 across a quad's diagonal), which a map
// sampled at texel centres rounds off by up to that slope times half a texel's diagonal: 0.19 x sqrt(2) pi / SIZE.
// The error must stay under that and halve when the map's size doubles.
TEST(Bake, DisplacingTheLowMeshByItsBakedHeightRebuildsTheHighSurface) {
  const Mesh low = low_sphere(24), high = high_sphere(600, true);
  double err[2] = {0, 0};
  for (int level = 0; level < 2; ++level) {
    const int size = 256 << level;
    BakeOptions o;
    o.width = o.height = size;
    o.maps = BakeHeight;
    o.max_front = o.max_rear = 0.1;
    BakeReport rep;
    Image height = bake_maps(low, high, o, rep).at("height");
    const Texture map(std::move(height), WrapMode{Wrap::Periodic, Wrap::Clamp});
    Mesh out = low;
    DisplaceOptions d;
    d.tolerance = 5e-4;
    d.filter = Filter::Bilinear;  // point samples of the map (the anti-aliasing filters average it over each vertex's footprint)
    const DisplaceReport dr = displace_mesh(out, map, d);
    EXPECT_TRUE(dr.tolerance_reached) << dr.stop_reason;
    size_t checked = 0;
    for (auto v : out.om.vertices()) {
      const Vec3d p = out.om.point(v);
      if (std::hypot(p[0], p[1]) < 0.3) continue;  // the pole caps: a whole turn of u within a few texel rows
      err[level] = std::max(err[level], std::abs(p.norm() - 1 - bump(p.normalized())));
      ++checked;
    }
    EXPECT_GT(checked, 1000u);
    EXPECT_LT(err[level], 0.19 * std::sqrt(2.0) * M_PI / size) << size;
    std::printf("bake %d -> displace: %zu faces, vertices within %.3g of the analytic high surface\n", size, dr.faces_out, err[level]);
  }
  EXPECT_LT(err[1], 0.6 * err[0]);
}

TEST(Bake, NormalsOfASmoothSphereWithinAMilliradian) {
  const Mesh low = low_sphere(24), high = high_sphere(600, false);
  BakeOptions o;
  o.width = o.height = 32;
  o.maps = BakeNormal | BakePosition;
  BakeReport rep;
  const auto maps = bake_maps(low, high, o, rep);
  const Image& nm = maps.at("normal");
  const Image& pm = maps.at("position");
  double worst = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const Vec3d p(pm.at(x, y, 0), pm.at(x, y, 1), pm.at(x, y, 2));
      if (!(p.norm() > 0.5)) continue;  // gutter or background
      const Vec3d n(2.0 * nm.at(x, y, 0) - 1, 2.0 * nm.at(x, y, 1) - 1, 2.0 * nm.at(x, y, 2) - 1);
      worst = std::max(worst, std::acos(std::clamp(dot(n.normalized(), p.normalized()), -1.0, 1.0)));
    }
  EXPECT_LT(worst, 1e-3);
}

TEST(Bake, AmbientOcclusionBetweenParallelPlanesIsTheClosedForm) {
  // Low and high: the unit square at z = 0 (40 x 40 quads); above it, facing it, a plane at z = h, wide enough that
  // every ray that could reach it within D does. Cosine-weighted rays are occluded when cos(theta) > h / D:
  // the occluded fraction is 1 - (h / D)^2.
  const double h = 0.1, D = 0.2;
  Mesh low = shapes::grid(40, 40);
  Mesh high = shapes::grid(40, 40);
  {
    std::vector<OpenMesh::VertexHandle> v;
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i) v.push_back(high.om.add_vertex(Vec3d(-1 + 3 * i, -1 + 3 * j, h)));
    high.om.add_face({v[0], v[2], v[3], v[1]});  // facing down
  }
  BakeOptions o;
  o.width = o.height = 32;
  o.maps = BakeAO | BakeHeight;
  o.max_front = o.max_rear = 0.5 * h;
  o.ao_rays = 256;
  o.ao_distance = D;
  BakeReport rep;
  const auto maps = bake_maps(low, high, o, rep);
  EXPECT_EQ(rep.misses, 0u);
  const Image& ao = maps.at("ao");
  double sum = 0, worst = 0;
  int n = 0;
  const double expect = (h / D) * (h / D);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      sum += ao.at(x, y, 0), ++n;
      worst = std::max(worst, std::abs(ao.at(x, y, 0) - expect));
      EXPECT_NEAR(maps.at("height").at(x, y, 0), 0.0, 1e-12);
    }
  // Monte-Carlo error of one texel: sqrt(p (1 - p) / rays) = 0.027 (3 sigma 0.08); the mean over 1024 texels
  // (rotated point sets, independent) within 3 sigma / 32.
  EXPECT_LT(worst, 0.08);
  EXPECT_NEAR(sum / n, expect, 0.0025 + 0.08 / 32);
  // The plane alone: nothing occludes.
  Mesh open = shapes::grid(40, 40);
  const auto alone = bake_maps(low, open, o, rep);
  for (float a : alone.at("ao").texels) EXPECT_EQ(a, 1.0f);
}

TEST(Bake, HighEqualToLowGivesZeroHeightAndItsOwnNormals) {
  const Mesh low = low_sphere(16);
  BakeOptions o;
  o.width = o.height = 48;
  o.maps = BakeHeight | BakeNormal;
  BakeReport rep;
  const auto maps = bake_maps(low, low, o, rep);
  EXPECT_EQ(rep.misses, 0u);
  double worst_h = 0, worst_n = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      Vec3d P, N;
      if (!low_at(low, Vec2d((x + 0.5) / 48, (y + 0.5) / 48), P, N)) continue;
      worst_h = std::max(worst_h, std::abs(static_cast<double>(maps.at("height").at(x, y, 0))));
      const Image& nm = maps.at("normal");
      const Vec3d n(2.0 * nm.at(x, y, 0) - 1, 2.0 * nm.at(x, y, 1) - 1, 2.0 * nm.at(x, y, 2) - 1);
      worst_n = std::max(worst_n, (n - N).norm());
    }
  EXPECT_LT(worst_h, 1e-9);
  EXPECT_LT(worst_n, 1e-6);  // float texels
}

TEST(Bake, ACageFileGivesTheRaysTheirStart) {
  const Mesh low = low_sphere(24), high = high_sphere(400, true);
  Mesh cage = low;
  for (auto v : cage.om.vertices()) cage.om.set_point(v, 1.1 * cage.om.point(v));
  BakeOptions o;
  o.width = o.height = 48;
  o.maps = BakeHeight;
  o.max_front = o.max_rear = 0.1;
  BakeReport ra, rb;
  const Image offset = bake_maps(low, high, o, ra).at("height");
  o.cage = &cage;
  const Image caged = bake_maps(low, high, o, rb).at("height");
  EXPECT_EQ(rb.misses, 0u);
  EXPECT_EQ(rb.hits, ra.hits);
  // Rays from 1.1 P toward P run radially, the offset's along the interpolated normal: both within the bump's slope
  // (0.06) times the angle between them (at most the normal interpolation's, 1e-2) of each other.
  double worst = 0;
  for (size_t i = 0; i < offset.texels.size(); ++i) worst = std::max(worst, std::abs(double(offset.texels[i]) - caged.texels[i]));
  EXPECT_LT(worst, 1e-3);
  // Another topology is refused, naming the cage.
  Mesh other = low_sphere(16);
  other.source = "wrong_cage.obj";
  o.cage = &other;
  try {
    bake_maps(low, high, o, rb);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("wrong_cage.obj"), std::string::npos);
  }
}

TEST(Bake, ACheckerTextureMovesToANewLayoutWhereTheGeometrySays) {
  // High: the unit square with UV = (x, y) and an 8 x 8 checker (64 x 64 texels). Low: the same square with the
  // layout turned a quarter (UV = (y, 1 - x)). A low texel at (u, v) is the point (x, y) = (1 - v, u): its colour
  // must be the checker's there, away from the checker's edges (within two of its texels, the filter's reach).
  Mesh high = shapes::grid(20, 20);
  Mesh low = shapes::grid(7, 7);
  for (auto h : low.om.halfedges()) {
    if (low.om.is_boundary(h)) continue;
    const Vec3d p = low.om.point(low.om.to_vertex_handle(h));
    low.om.set_texcoord2D(h, Vec2d(p[1], 1 - p[0]));
  }
  Image checker;
  checker.width = checker.height = 64, checker.channels = 3;
  checker.texels.resize(64 * 64 * 3);
  auto cell = [](double x, double y) { return (static_cast<int>(std::floor(8 * x)) + static_cast<int>(std::floor(8 * y))) % 2; };
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) checker.at(x, y, c) = static_cast<float>(cell((x + 0.5) / 64, (y + 0.5) / 64));
  const Texture tex(checker);
  BakeOptions o;
  o.width = o.height = 32;
  o.maps = BakeColor;
  o.high_map = &tex;
  BakeReport rep;
  const Image got = bake_maps(low, high, o, rep).at("color");
  EXPECT_EQ(rep.misses, 0u);
  int checked = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double u = (x + 0.5) / 32, v = (y + 0.5) / 32;
      const double px = 1 - v, py = u;
      const double ex = std::abs(8 * px - std::round(8 * px)) / 8, ey = std::abs(8 * py - std::round(8 * py)) / 8;
      if (std::min(ex, ey) < 2.0 / 64) continue;
      EXPECT_NEAR(got.at(x, y, 0), cell(px, py), 0.02) << x << " " << y;
      EXPECT_NEAR(got.at(x, y, 3), 1.0, 1e-6);
      ++checked;
    }
  EXPECT_GT(checked, 200);
}

TEST(Bake, OverlappingUVsAreCounted) {
  // Two unit quads side by side in space, both laid out on the whole UV square: every texel is under both.
  Mesh low;
  low.attrs.corner_uvs = true;
  request_attributes(low);
  std::vector<OpenMesh::VertexHandle> v;
  for (int i = 0; i < 6; ++i) v.push_back(low.om.add_vertex(Vec3d(i % 3, i / 3, 0)));
  const Vec2d uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int q = 0; q < 2; ++q) {
    auto f = low.om.add_face({v[q], v[q + 1], v[q + 4], v[q + 3]});
    int k = 0;
    for (auto h : low.om.fh_range(f)) {
      // fh_range starts at the halfedge to the second vertex given.
      low.om.set_texcoord2D(h, uvs[(k + 1) % 4]);
      ++k;
    }
  }
  Mesh high = shapes::grid(10, 5, 2.0, 1.0);
  BakeOptions o;
  o.width = o.height = 16;
  o.maps = BakeHeight;
  BakeReport rep;
  bake_maps(low, high, o, rep);
  // Every texel centre inside both quads' triangles except those on a diagonal (16 of 256 here, shared by a quad's
  // two triangles and so inside neither strictly).
  EXPECT_EQ(rep.overlapping_texels, 256u - 16u);
  EXPECT_EQ(rep.overlapping_faces, 4u);
  const Mesh single = shapes::grid(4, 4);
  bake_maps(single, high, o, rep = BakeReport{});
  EXPECT_EQ(rep.overlapping_texels, 0u);
}

// The gutter wraps along a periodic axis: a chart against the map's right edge (u 0.75..1) dilates into the columns
// at its left edge too, with the chart's values; clamped, only into the columns beside it.
TEST(Bake, TheGutterWrapsAlongAPeriodicAxis) {
  Mesh low = shapes::grid(1, 1);
  for (auto h : low.om.halfedges())
    if (!low.om.is_boundary(h)) low.om.set_texcoord2D(h, Vec2d(0.75 + 0.25 * low.om.texcoord2D(h)[0], low.om.texcoord2D(h)[1]));
  Mesh high = shapes::grid(1, 1);
  for (auto v : high.om.vertices()) high.om.set_point(v, high.om.point(v) + Vec3d(0, 0, 0.01));
  BakeOptions o;
  o.width = o.height = 16;
  o.maps = BakeHeight;
  o.gutter = 2;
  BakeReport rc, rw;
  const Image clamped = bake_maps(low, high, o, rc).at("height");
  o.wrap.u = true;
  const Image wrapped = bake_maps(low, high, o, rw).at("height");
  EXPECT_EQ(rc.texels_covered, 4u * 16u);
  EXPECT_EQ(rw.texels_covered, 4u * 16u);
  EXPECT_EQ(rc.texels_dilated, 2u * 16u);  // columns 10, 11
  EXPECT_EQ(rw.texels_dilated, 4u * 16u);  // and 0, 1
  for (int y = 0; y < 16; ++y)
    for (int x : {0, 1, 10, 11}) {
      EXPECT_NEAR(wrapped.at(x, y, 0), 0.01, 1e-7) << x << "," << y;
      EXPECT_NEAR(clamped.at(x, y, 0), x < 10 ? 0.0 : 0.01, 1e-7) << x << "," << y;
    }
}

TEST(Bake, MissesKeepTheLowValuesAndAreCounted) {
  const Mesh low = low_sphere(16);
  Mesh small = high_sphere(64, false);
  for (auto v : small.om.vertices()) small.om.set_point(v, 0.5 * small.om.point(v));
  BakeOptions o;
  o.width = o.height = 32;
  o.maps = BakeHeight | BakeAO;
  o.max_front = o.max_rear = 0.1;  // the small sphere is 0.5 behind: out of reach
  BakeReport rep;
  const auto maps = bake_maps(low, small, o, rep);
  EXPECT_EQ(rep.hits, 0u);
  EXPECT_EQ(rep.misses, rep.texels_covered);
  for (float v : maps.at("height").texels) EXPECT_EQ(v, 0.0f);
  Mesh bare = shapes::uv_sphere(8, 4);
  bare.source = "bare_low.obj";
  try {
    bake_maps(bare, small, o, rep);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("bare_low.obj"), std::string::npos);
  }
}

// A sphere projection's UVs repeat along u: the faces across the seam (here every face of one column, the sphere
// turned by 0.4 of a segment against the projection's reference direction) reach past u = 0 or 1. With wrap.u every
// texel of the rings between the poles is baked, each at the low surface's own point (the high mesh is the low one:
// the hit is the point itself), found in the test by brute force at u and u +- 1; and moving every UV by half a
// period moves the map by half its width, texel for texel. Clamped, the same bake leaves texels along both edges empty.
TEST(Bake, PeriodicUvsBakeTheSeamOnBothEdgesAndMoveWithTheLayout) {
  const int seg = 24, W = 64, H = 32;
  Mesh low = shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0, 0, 0), true);
  const double turn = 0.4 * 2 * M_PI / seg;
  for (auto v : low.om.vertices()) {
    const Vec3d p = low.om.point(v);
    low.om.set_point(v, Vec3d(std::cos(turn) * p[0] - std::sin(turn) * p[1], std::sin(turn) * p[0] + std::cos(turn) * p[1], p[2]));
  }
  const Mesh high = low;
  ProjectOptions po;
  po.onto = "sphere";
  po.center = Vec3d(0, 0, 0);
  project_mesh(low, po);
  low.attrs.vertex_normals = true;  // radial (low_at reads them)
  request_attributes(low);
  for (auto v : low.om.vertices()) low.om.set_normal(v, low.om.point(v).normalized());
  size_t across = 0;
  for (auto h : low.om.halfedges())
    if (!low.om.is_boundary(h)) across += low.om.texcoord2D(h)[0] < 0 || low.om.texcoord2D(h)[0] > 1;
  ASSERT_GT(across, 0u);  // the layout does cross the seam

  BakeOptions o;
  o.width = W, o.height = H;
  o.maps = BakePosition;
  o.gutter = 0;
  o.max_front = o.max_rear = 0.05;
  BakeReport rc, rw;
  const Image clamped = bake_maps(low, high, o, rc).at("position");
  o.wrap.u = true;
  const Image wrapped = bake_maps(low, high, o, rw).at("position");
  EXPECT_EQ(rw.tiles, std::vector<int>{1001});
  EXPECT_EQ(rw.uv_outside, 0u);
  EXPECT_GT(rc.uv_outside, 0u);
  EXPECT_EQ(rw.misses, 0u);

  // Rows between the first and last ring (the pole fans cover only part of theirs).
  const int y0 = H / (seg / 2) + 1, y1 = H - H / (seg / 2) - 2;
  int empty_clamped = 0, checked = 0;
  double worst = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = 0; x < W; ++x) {
      const Vec3d baked(wrapped.at(x, y, 0), wrapped.at(x, y, 1), wrapped.at(x, y, 2));
      const Vec3d clamp_p(clamped.at(x, y, 0), clamped.at(x, y, 1), clamped.at(x, y, 2));
      empty_clamped += clamp_p.norm() == 0;
      Vec3d P, N;
      const double u = (x + 0.5) / W, v = (y + 0.5) / H;
      ASSERT_TRUE(low_at(low, Vec2d(u, v), P, N) || low_at(low, Vec2d(u + 1, v), P, N) || low_at(low, Vec2d(u - 1, v), P, N))
          << x << "," << y;
      worst = std::max(worst, (baked - P).norm());
      ++checked;
    }
  EXPECT_EQ(checked, (y1 - y0 + 1) * W);
  EXPECT_LT(worst, 1e-6);  // float texels of points at distance 1
  EXPECT_GT(empty_clamped, 0);
  std::printf("wrap u: %d texels at the low surface within %.3g; clamped: %d of them empty\n", checked, worst, empty_clamped);

  // Half a period over: the map rolled by W / 2.
  Mesh moved = low;
  for (auto h : moved.om.halfedges())
    if (!moved.om.is_boundary(h)) moved.om.set_texcoord2D(h, moved.om.texcoord2D(h) + Vec2d(0.5, 0.0));
  BakeReport rm;
  const Image rolled = bake_maps(moved, high, o, rm).at("position");
  double worst_roll = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c) worst_roll = std::max(worst_roll, double(std::abs(rolled.at((x + W / 2) % W, y, c) - wrapped.at(x, y, c))));
  EXPECT_LT(worst_roll, 1e-6);
  EXPECT_EQ(rm.texels_covered, rw.texels_covered);
}

}  // namespace
}  // namespace texmap
