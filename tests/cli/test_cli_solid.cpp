// texmap solid end to end: colours, displacement, the report, usage errors.
#include "mapping/procedural/solid_texture.h"
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliSolid, ColourAndDisplace) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("c.ply") + " --noise fbm --seed 4 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["mean_octaves_kept"].get<double>(), 0.0);
  EXPECT_LT(j["mean_octaves_kept"].get<double>(), 6.0);  // the sample's edges (~0.2) cannot carry 6 octaves from 4
  Warnings w;
  const Mesh c = read_mesh(d.file("c.ply"), w);
  ASSERT_TRUE(c.attrs.vertex_colors);
  // Same seed, same file.
  r = test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("c2.ply") + " --noise fbm --seed 4");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(test::read_text(d.file("c.ply")), test::read_text(d.file("c2.ply")));
  r = test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("d.obj") +
                                   " --as displace --scale 0.05 --tolerance 0.01 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["displace"]["tolerance_reached"], true);
  EXPECT_GT(j["displace"]["faces_out"].get<int>(), 512);
}

// --as displace against the displaced surface: a flat grid moved along +z by --scale x the noise, without band
// limiting, is z = 0.05 n(x, y, 0) with n the seeded fBm, evaluated here on its own (the noise's own properties are
// tested in tests/mapping/procedural); every output vertex lies on it, every face centroid within --tolerance.
TEST(CliSolid, DisplacedPlaneLiesOnTheNoiseSurface) {
  test::TempDir d;
  write_mesh(shapes::grid(4, 4), d.file("g.obj"));
  auto r = test::run(TEXMAP_BINARY, "solid " + d.file("g.obj") + " -o " + d.file("d.obj") +
                                        " --as displace --noise fbm --seed 7 --frequency 2 --octaves 3 --no-band-limit"
                                        " --scale 0.05 --tolerance 0.001 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["displace"]["tolerance_reached"], true);
  SolidOptions so;
  so.kind = NoiseKind::FBm;
  so.seed = 7;
  so.params.frequency = 2;
  so.params.octaves = 3;
  so.band_limit = false;
  const SolidTexture tex(so);
  Warnings w;
  const Mesh m = read_mesh(d.file("d.obj"), w);
  ASSERT_GT(m.om.n_faces(), 32u);
  double worst_vertex = 0, worst_centroid = 0, largest = 0;
  for (auto v : m.om.vertices()) {
    const Vec3d p = m.om.point(v);
    const double want = 0.05 * tex.value(Vec3d(p[0], p[1], 0), 0);
    worst_vertex = std::max(worst_vertex, std::abs(p[2] - want));
    largest = std::max(largest, std::abs(want));
  }
  for (auto f : m.om.faces()) {
    Vec3d c(0, 0, 0);
    int n = 0;
    for (auto v : m.om.fv_range(f)) c += m.om.point(v), ++n;
    c /= n;
    worst_centroid = std::max(worst_centroid, std::abs(c[2] - 0.05 * tex.value(Vec3d(c[0], c[1], 0), 0)));
  }
  EXPECT_GT(largest, 0.005);  // the noise does move the plane
  EXPECT_LT(worst_vertex, 1e-6);  // (the OBJ's printed precision)
  EXPECT_LT(worst_centroid, 1e-3 * 1.01);
}

TEST(CliSolid, UsageErrors) {
  test::TempDir d;
  EXPECT_EQ(test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("o.ply") + " --noise worley").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("o.ply") + " --frame 1,2,3").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("o.ply") + " --lacunarity 1").exit_code, 2);
  EXPECT_FALSE(test::file_exists(d.file("o.ply")));
}

}  // namespace
}  // namespace texmap
