// Environment mapping: every lat-long convention against its formula, the OpenGL cube-map table, reflection
// directions against closed forms, a cube map whose texels encode their own direction, and the counted extremes.
#include "mapping/envmap/envmap_bake.h"
#include "mesh/diagnostics.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace texmap {
namespace {

TEST(Envmap, LatLongRoundTripsAndAxes) {
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0, 1);
  for (LatLongConvention c : {LatLongConvention::Blender, LatLongConvention::OIIO, LatLongConvention::OpenEXR})
    for (int i = 0; i < 2000; ++i) {
      const Vec3d d = Vec3d(N(rng), N(rng), N(rng)).normalized();
      const Vec3d back = latlong_dir(latlong_uv(d, c), c);
      ASSERT_LT((back - d).norm(), 1e-12) << to_string(c);
    }
  auto uv = [](Vec3d d, LatLongConvention c) { return latlong_uv(d, c); };
  using C = LatLongConvention;
  // blender: u = 0.5 - atan2(y, x) / 2pi, v = 1 - acos(z) / pi
  EXPECT_NEAR(uv({1, 0, 0}, C::Blender)[0], 0.5, 1e-15);
  EXPECT_NEAR(uv({0, 1, 0}, C::Blender)[0], 0.25, 1e-15);
  EXPECT_NEAR(uv({0, -1, 0}, C::Blender)[0], 0.75, 1e-15);
  EXPECT_NEAR(uv({0, 0, 1}, C::Blender)[1], 1.0, 1e-15);
  EXPECT_NEAR(uv({0, 0, -1}, C::Blender)[1], 0.0, 1e-15);
  EXPECT_NEAR(uv({1, 0, 0}, C::Blender)[1], 0.5, 1e-15);
  // oiio: s = atan2(y, x) / 2pi + 0.5, t = 0.5 - atan2(z, hypot) / pi (t = 0 top): u = s, v = 1 - t
  EXPECT_NEAR(uv({0, 1, 0}, C::OIIO)[0], 0.75, 1e-15);
  EXPECT_NEAR(uv({1, 0, 0}, C::OIIO)[0], 0.5, 1e-15);
  EXPECT_NEAR(uv({0, 0, 1}, C::OIIO)[1], 1.0, 1e-15);
  EXPECT_NEAR(uv({0, 0, -1}, C::OIIO)[1], 0.0, 1e-15);
  // openexr: Y up, longitude 0 along +Z, pi/2 along +X, left column +pi, top row latitude +pi/2
  EXPECT_NEAR(uv({0, 0, 1}, C::OpenEXR)[0], 0.5, 1e-15);
  EXPECT_NEAR(uv({1, 0, 0}, C::OpenEXR)[0], 0.25, 1e-15);
  EXPECT_NEAR(uv({-1, 0, 0}, C::OpenEXR)[0], 0.75, 1e-15);
  EXPECT_NEAR(uv({0, 1, 0}, C::OpenEXR)[1], 1.0, 1e-15);
  EXPECT_NEAR(uv({0, -1, 0}, C::OpenEXR)[1], 0.0, 1e-15);
  EXPECT_NEAR(std::abs(uv({-1e-300, 0, -1}, C::OpenEXR)[0] - 0.5), 0.5, 1e-15);  // longitude +-pi: the edge columns
  bool pole = false;
  latlong_uv({0, 0, 1}, C::Blender, &pole);
  EXPECT_TRUE(pole);
}

TEST(Envmap, OpenGLCubeFaceTable) {
  struct Case {
    Vec3d d;
    int face;
    double s, t;
  };
  // From the OpenGL table: +X s=-z t=-y, -X s=z t=-y, +Y s=x t=z, -Y s=x t=-z, +Z s=x t=-y, -Z s=-x t=-y; (v/ma+1)/2.
  const Case cases[] = {{{1, 0, 0}, 0, 0.5, 0.5},        {{1, 0.5, -0.5}, 0, 0.75, 0.25}, {{-2, 1, 1}, 1, 0.75, 0.25},
                        {{0.2, 1, 0.4}, 2, 0.6, 0.7},   {{0.2, -1, 0.4}, 3, 0.6, 0.3},   {{0.5, 0.5, 1}, 4, 0.75, 0.25},
                        {{0.5, 0.5, -1}, 5, 0.25, 0.25}, {{1, 0.999, 0}, 0, 0.5, 0.0005}};
  for (const Case& c : cases) {
    const CubeFaceCoord f = cube_face_coord(c.d);
    EXPECT_EQ(f.face, c.face) << c.d;
    EXPECT_NEAR(f.s, c.s, 1e-12) << c.d;
    EXPECT_NEAR(f.t, c.t, 1e-12) << c.d;
    EXPECT_LT((cube_face_dir(f) - c.d.normalized()).norm(), 1e-12);
  }
}

// A cross-h cube map whose texels encode their own direction as colour 0.5 + 0.5 d, the directions computed here
// from the OpenGL table (independently of the code under test).
Image direction_cross(int n) {
  Image img;
  img.width = 4 * n, img.height = 3 * n, img.channels = 3;
  img.texels.assign(static_cast<size_t>(img.width) * img.height * 3, 0.f);
  const int cell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double sc = 2 * (i + 0.5) / n - 1, tc = 2 * (j + 0.5) / n - 1;
        Vec3d d;
        switch (f) {
          case 0: d = {1, -tc, -sc}; break;
          case 1: d = {-1, -tc, sc}; break;
          case 2: d = {sc, 1, tc}; break;
          case 3: d = {sc, -1, -tc}; break;
          case 4: d = {sc, -tc, 1}; break;
          default: d = {-sc, -tc, -1}; break;
        }
        d.normalize();
        const int x = cell[f][0] * n + i, y = img.height - 1 - (cell[f][1] * n + j);
        for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<float>(0.5 + 0.5 * d[c]);
      }
  return img;
}

TEST(Envmap, CubeMapTexelsDecodeToTheReflection) {
  const Environment env(direction_cross(64), EnvLayout::Auto, LatLongConvention::Blender, "dirs");
  ASSERT_EQ(env.layout(), EnvLayout::CrossH);
  Mesh m = shapes::uv_sphere(48, 24);
  EnvBakeOptions o;
  o.eye = Vec3d(0.3, -0.2, 50);
  o.bake = EnvBake::Color;
  o.filter = Filter::Bilinear;
  const EnvBakeReport r = bake_environment(m, env, o);
  ASSERT_TRUE(m.attrs.vertex_colors);
  // The exact reflection at every vertex of the sphere (closed form: N = p / |p|), and its footprint computed here:
  // the largest angle to a neighbour's exact reflection (the filter averages the map over about that cone).
  std::vector<Vec3d> R(m.om.n_vertices());
  for (auto v : m.om.vertices()) {
    const Vec3d p = m.om.point(v), n = p.normalized();
    const Vec3d V = (o.eye - p).normalized();
    R[v.idx()] = 2 * dot(n, V) * n - V;
  }
  double worst_excess = -1e9, mean_cone = 0;
  for (auto v : m.om.vertices()) {
    double cone = 0;
    for (auto w : m.om.vv_range(v)) cone = std::max(cone, std::atan2(cross(R[v.idx()], R[w.idx()]).norm(), dot(R[v.idx()], R[w.idx()])));
    mean_cone += cone / m.om.n_vertices();
    const Vec4uc c = m.om.color(v);
    const Vec3d dec = Vec3d(c[0] / 255.0 * 2 - 1, c[1] / 255.0 * 2 - 1, c[2] / 255.0 * 2 - 1).normalized();
    const double err = std::atan2(cross(dec, R[v.idx()]).norm(), dot(dec, R[v.idx()]));
    // Within 0.6 of the vertex's own footprint plus 1 degree for 8-bit colour quantization.
    worst_excess = std::max(worst_excess, (err - 0.6 * cone) * 180 / M_PI);
  }
  EXPECT_LT(worst_excess, 1.0);
  // The report's footprint is the same quantity from the mesh's own (faceted) normals: within 1%.
  EXPECT_NEAR(r.mean_cone_deg, mean_cone * 180 / M_PI, 0.01 * mean_cone * 180 / M_PI);
}

TEST(Envmap, ReflectionOfASphereSeenFromFarAlongZ) {
  // Eye far along +z: at polar angle th from +z, N = (sin th, 0, cos th) and R = (sin 2th, 0, cos 2th); facing the
  // eye R = +z; at the silhouette (th = 90 degrees) R = -V: it grazes on past the sphere.
  const Vec3d eye(0, 0, 1e7);
  for (double th_deg : {0.0, 10.0, 30.0, 45.0, 60.0, 89.0, 90.0}) {
    const double th = th_deg * M_PI / 180;
    const Vec3d n(std::sin(th), 0, std::cos(th));
    const Vec3d V = (eye - n).normalized();
    const Vec3d R = reflect(n, V);
    EXPECT_LT((R - Vec3d(std::sin(2 * th), 0, std::cos(2 * th))).norm(), 1e-6) << th_deg;
  }
  // Through the bake: the UV of the vertex facing the eye is the map's +z (blender: v = 1).
  Mesh m = shapes::uv_sphere(16, 8);
  Image img;
  img.width = 8, img.height = 4, img.channels = 1;
  img.texels.assign(32, 0.f);
  const Environment env(img, EnvLayout::LatLong, LatLongConvention::Blender, "x");
  EnvBakeOptions o;
  o.eye = eye;
  const EnvBakeReport r = bake_environment(m, env, o);
  for (auto h : m.om.vih_range(OpenMesh::VertexHandle(0))) {  // the north pole vertex (0, 0, 1)
    if (m.om.is_boundary(h)) continue;
    EXPECT_NEAR(m.om.texcoord2D(h)[1], 1.0, 1e-6);
  }
  EXPECT_GT(r.pole_corners, 0u);
  // Continuous u across the seam: no face spans more than half a turn. Only faces well inside the side facing the
  // eye: towards the silhouette R sweeps to the environment's -z pole, where u has no meaning (as at any pole).
  for (auto f : m.om.faces()) {
    bool front = true;
    for (auto v : m.om.fv_range(f)) front &= m.om.point(v)[2] > 0.5;
    if (!front) continue;
    double lo = 1e9, hi = -1e9;
    for (auto h : m.om.fh_range(f)) lo = std::min(lo, m.om.texcoord2D(h)[0]), hi = std::max(hi, m.om.texcoord2D(h)[0]);
    EXPECT_LT(hi - lo, 0.5) << f.idx();
  }
}

TEST(Envmap, ConstantEnvironmentAndCountedExtremes) {
  Image img;
  img.width = 64, img.height = 32, img.channels = 3;
  img.texels.assign(64 * 32 * 3, 0.25f);
  const Environment env(img, EnvLayout::Auto, LatLongConvention::OIIO, "c");
  EXPECT_TRUE(env.is_latlong());
  Mesh m = shapes::uv_sphere(12, 6);
  EnvBakeOptions o;
  o.eye = Vec3d(0, 0, 0);  // inside the sphere: every outward normal faces away from the eye
  o.bake = EnvBake::Color;
  const EnvBakeReport r = bake_environment(m, env, o);
  EXPECT_EQ(r.facing_away, m.om.n_vertices());
  for (auto v : m.om.vertices()) EXPECT_EQ(m.om.color(v), Vec4uc(64, 64, 64, 255));  // 0.25 * 255 rounded
  // Zero normals are counted and give R = -V.
  Mesh z = shapes::grid(2, 2);
  z.attrs.vertex_normals = true;
  request_attributes(z);
  for (auto v : z.om.vertices()) z.om.set_normal(v, Vec3d(0, 0, 0));
  o.eye = Vec3d(0.5, 0.5, 3);
  o.bake = EnvBake::UV;
  const EnvBakeReport rz = bake_environment(z, env, o);
  EXPECT_EQ(rz.zero_normals, z.om.n_vertices());
  // R = -V: the direction from the eye through the point, V = (eye - p) / |eye - p|, looked up in the OIIO lat-long
  // convention (s = atan2(y, x) / 2pi + 0.5, t = acos(z) / pi from the top row; texmap's v = 1 - t): computed here
  // from OpenImageIO's documented formula, not by the library's mapping.
  for (auto h : z.om.halfedges()) {
    if (z.om.is_boundary(h)) continue;
    const Vec3d p = z.om.point(z.om.to_vertex_handle(h));
    const Vec3d R = (p - o.eye).normalized();
    double u = std::atan2(R[1], R[0]) / (2 * M_PI) + 0.5;
    u -= std::floor(u);
    const double v = 1 - std::atan2(std::hypot(R[0], R[1]), R[2]) / M_PI;
    const Vec2d got = z.om.texcoord2D(h);
    double du = got[0] - u;
    du -= std::nearbyint(du);  // the seam: u and u + 1 are the same direction
    // Straight below the eye R is the pole (0, 0, -1): u has no value there and the face's own mean is used.
    if (std::hypot(R[0], R[1]) > 1e-12) {
      EXPECT_NEAR(du, 0, 1e-12) << p;
    }
    EXPECT_NEAR(got[1], v, 1e-12) << p;
  }
  // A map of the wrong shape for the layout asked for is an error naming the file.
  EXPECT_THROW(Environment(img, EnvLayout::CrossH, LatLongConvention::OIIO, "c"), MeshError);
  Image odd = img;
  odd.width = 50, odd.height = 32;
  odd.texels.assign(50 * 32 * 3, 0.f);
  EXPECT_THROW(Environment(odd, EnvLayout::Auto, LatLongConvention::OIIO, "odd.exr"), MeshError);
}

}  // namespace
}  // namespace texmap
