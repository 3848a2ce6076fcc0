// texmap displace end to end: the report's numbers, the printed default tolerance, usage errors.
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliDisplace, SphereAdaptiveAndUniform) {
  test::TempDir d;
  Image h;
  h.width = 128, h.height = 64, h.channels = 1;
  h.texels.resize(128 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x) h.at(x, y, 0) = static_cast<float>(0.5 + 0.5 * std::cos(2 * M_PI * 2 * (y + 0.5) / 64));
  write_image(h, d.file("h.exr"));
  auto r = test::run(TEXMAP_BINARY, "displace " + kData + "/sphere.obj -o " + d.file("a.obj") + " --map " + d.file("h.exr") +
                                        " --scale 0.1 --onto sphere --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  const auto& x = j["displace"];
  // Default tolerance: 1e-3 of the bounding-box diagonal of the unit sphere (2 sqrt 3).
  EXPECT_NEAR(x["tolerance"].get<double>(), 2e-3 * std::sqrt(3.0), 1e-9);
  EXPECT_NE(r.err.find("tolerance"), std::string::npos);
  EXPECT_EQ(x["tolerance_reached"], true);
  EXPECT_LE(x["estimated_largest_error"].get<double>(), x["tolerance"].get<double>());
  EXPECT_EQ(x["faces_in"], 512);
  EXPECT_EQ(x["flipped_faces"], 0);
  Warnings w;
  const Mesh m = read_mesh(d.file("a.obj"), w);
  EXPECT_EQ(m.om.n_faces(), x["faces_out"].get<size_t>());
  for (auto h2 : m.om.halfedges()) ASSERT_FALSE(m.om.is_boundary(h2));  // still closed
  r = test::run(TEXMAP_BINARY, "displace " + kData + "/sphere.obj -o " + d.file("u.obj") + " --map " + d.file("h.exr") +
                                   " --scale 0.1 --onto sphere --uniform 2 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  // 64 pole triangles and 448 quads (2 triangles each) = 960 triangles, x 4^2.
  EXPECT_EQ(j["displace"]["faces_out"], 960 * 16);
}

// The output against the exact displaced surface, not only its topology: a flat grid (UV = x, y) under
// h = 0.5 + 0.5 cos(4 pi x) at --scale 0.1 is z = 0.1 h(x) exactly, so every output vertex must lie on that surface
// (its x, y are its UV: new points lie on the input's faces) and every face's centroid, a point the refinement
// tests, within --tolerance of it.
TEST(CliDisplace, PlaneOutputLiesOnTheDisplacedSurface) {
  test::TempDir d;
  Image h;
  h.width = 128, h.height = 8, h.channels = 1;
  h.texels.resize(128 * 8);
  auto height = [](double x) { return 0.5 + 0.5 * std::cos(4 * M_PI * x); };
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 128; ++x) h.at(x, y, 0) = static_cast<float>(height((x + 0.5) / 128));
  write_image(h, d.file("h.exr"));
  write_mesh(shapes::grid(4, 4), d.file("g.obj"));
  const double tol = 1e-3;
  auto r = test::run(TEXMAP_BINARY, "displace " + d.file("g.obj") + " -o " + d.file("a.obj") + " --map " + d.file("h.exr") +
                                        " --scale 0.1 --tolerance 0.001 --wrap periodic --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["displace"]["tolerance_reached"], true);
  Warnings w;
  const Mesh m = read_mesh(d.file("a.obj"), w);
  ASSERT_GT(m.om.n_faces(), 32u);  // refined: 16 quads cannot follow two cycles of a cosine within 1e-3
  // Each sample is filtered over the local spacing s of the tessellation (so it is averaged in rather than aliased):
  // any symmetric filter of that radius lowers a cosine of angular frequency w = 4 pi by at most (w s)^2 / 2 of its
  // amplitude (0.05 here). So at a vertex whose longest edge is s, |z - 0.1 h(x)| <= 0.05 (w s)^2 / 2, plus 1e-4 for
  // the map's texels read bilinearly and the OBJ's printed digits. A shift by half a texel would already be 2.5e-3.
  const double w4 = 4 * M_PI;
  auto worst_excess = [&](const Mesh& mesh, double& worst) {
    double excess = -1;
    for (auto v : mesh.om.vertices()) {
      const Vec3d p = mesh.om.point(v);
      double s = 0;
      for (auto u : mesh.om.vv_range(v)) {
        const Vec3d e = mesh.om.point(u) - p;
        s = std::max(s, std::hypot(e[0], e[1]));
      }
      const double err = std::abs(p[2] - 0.1 * height(p[0]));
      worst = std::max(worst, err);
      excess = std::max(excess, err - (0.05 * (w4 * s) * (w4 * s) / 2 + 1e-4));
    }
    return excess;
  };
  double worst_vertex = 0, worst_centroid = 0;
  EXPECT_LT(worst_excess(m, worst_vertex), 0) << "largest error " << worst_vertex;
  for (auto f : m.om.faces()) {
    Vec3d c(0, 0, 0);
    int n = 0;
    for (auto v : m.om.fv_range(f)) c += m.om.point(v), ++n;
    c /= n;
    worst_centroid = std::max(worst_centroid, std::abs(c[2] - 0.1 * height(c[0])));
  }
  // The centroids are test points of the refinement: within the tolerance of the (filtered) surface.
  EXPECT_LT(worst_centroid, tol + 1e-3);
  // And the uniform baseline, split to 2^3 per edge, sits on the surface at its vertices too.
  r = test::run(TEXMAP_BINARY, "displace " + d.file("g.obj") + " -o " + d.file("u.obj") + " --map " + d.file("h.exr") +
                                   " --scale 0.1 --uniform 3 --wrap periodic");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh u = read_mesh(d.file("u.obj"), w);
  EXPECT_EQ(u.om.n_vertices(), 33u * 33u);
  double worst_uniform = 0;
  EXPECT_LT(worst_excess(u, worst_uniform), 0) << "largest error " << worst_uniform;
  EXPECT_GT(worst_uniform, 1e-5);  // (the filtering is there: the bound is not vacuous)
}

TEST(CliDisplace, UsageErrors) {
  test::TempDir d;
  Image h;
  h.width = h.height = 2, h.channels = 1;
  h.texels.assign(4, 0.5f);
  write_image(h, d.file("h.exr"));
  auto r = test::run(TEXMAP_BINARY, "displace " + kData + "/sphere.obj -o " + d.file("o.obj") + " --map " + d.file("h.exr"));
  EXPECT_EQ(r.exit_code, 2);  // no UVs and no --onto
  EXPECT_EQ(test::run(TEXMAP_BINARY, "displace " + kData + "/cube.obj -o " + d.file("o.obj") + " --map " + d.file("h.exr") + " --tolerance -1").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "displace " + kData + "/cube.obj -o " + d.file("o.obj") + " --map " + d.file("none.exr")).exit_code, 1);
  EXPECT_FALSE(test::file_exists(d.file("o.obj")));
}

}  // namespace
}  // namespace texmap
