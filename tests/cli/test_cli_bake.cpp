// texmap bake end to end: the maps written, the report's counts and rebuild command, and the refusals.
#include "mapping/texture/image.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliBake, WritesEveryMapAskedForWithAReport) {
  test::TempDir d;
  const std::string low = d.file("low.obj");
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + low + " --onto sphere").exit_code, 0);
  // High = the sample torus would miss; the sphere itself is its own high mesh: heights 0, AO 1 (convex).
  auto r = test::run(TEXMAP_BINARY, "bake " + low + " --high " + kData + "/sphere.obj -o " + d.file("b") +
                                        " --maps height,normal,ao,position --size 64x32 --ao-rays 16 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bake"]["misses"], 0);
  EXPECT_EQ(j["bake"]["width"], 64);
  EXPECT_EQ(j["bake"]["height"], 32);
  EXPECT_GT(j["bake"]["hits"].get<int>(), 1500);
  EXPECT_NE(j["bake"]["rebuild"].get<std::string>().find("texmap displace " + low + " --map " + d.file("b_height.exr")), std::string::npos);
  for (const char* f : {"b_height.exr", "b_normal.png", "b_ao.png", "b_position.exr"}) EXPECT_TRUE(test::file_exists(d.file(f))) << f;
  const Image h = read_image(d.file("b_height.exr"));
  ASSERT_EQ(h.width, 64);
  ASSERT_EQ(h.height, 32);
  for (float v : h.texels) EXPECT_LT(std::abs(v), 1e-6f);
  const Image ao = read_image(d.file("b_ao.png"));
  for (float v : ao.texels) EXPECT_EQ(v, 1.0f);
  EXPECT_NE(r.err.find("--max-front"), std::string::npos) << r.err;  // the defaults are printed
}

TEST(CliBake, UdimTilesGetOneImageEach) {
  test::TempDir d;
  // Two unit quads side by side; the second's UVs in the next tile (1002). High: the same strip lifted by 0.01.
  test::write_text(d.file("low.obj"),
                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                   "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 1 0\nvt 2 0\nvt 2 1\nvt 1 1\n"
                   "f 1/1 2/2 3/3 4/4\nf 2/5 5/6 6/7 3/8\n");
  test::write_text(d.file("high.obj"), "v -1 -1 0.01\nv 3 -1 0.01\nv 3 2 0.01\nv -1 2 0.01\nf 1 2 3 4\n");
  auto r = test::run(TEXMAP_BINARY, "bake " + d.file("low.obj") + " --high " + d.file("high.obj") + " -o " + d.file("t") +
                                        " --maps height --size 16 --max-front 0.05 --max-rear 0.05 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["tiles"], nlohmann::json({1001, 1002}));
  EXPECT_EQ(j["bake"]["misses"], 0);
  for (const char* f : {"t_height.1001.exr", "t_height.1002.exr"}) {
    ASSERT_TRUE(test::file_exists(d.file(f))) << f;
    const Image h = read_image(d.file(f));
    for (float v : h.texels) EXPECT_NEAR(v, 0.01f, 1e-6f) << f;
  }
  EXPECT_FALSE(test::file_exists(d.file("t_height.exr")));
}

// A torus projection's UVs repeat along u and v; with the frame turned off the mesh's rings (--ref, --center moved
// along the axis) faces cross both seams. --wrap periodic bakes every texel of the 64 x 64 map (the torus covers its
// whole periodic square) in one tile; clamped, the texels past the faces' tile edges stay empty and the faces are
// counted. The rebuild command carries the wrap and runs.
TEST(CliBake, WrapPeriodicBakesAcrossBothSeamsOfATorus) {
  test::TempDir d;
  const std::string low = d.file("low.obj");
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + kData + "/torus.off -o " + low +
                                         " --onto torus --center 0,0,0.05 --axis 0,0,1 --ref 0.96,0.28,0 --radius 1 --tube 0.35")
                .exit_code,
            0);
  const std::string common = " --high " + kData + "/torus.off --maps height,position --size 64 --gutter 0 --max-front 0.1 --max-rear 0.1 --report -";
  auto rc = test::run(TEXMAP_BINARY, "bake " + low + " -o " + d.file("c") + common + " --wrap clamp");
  ASSERT_EQ(rc.exit_code, 0) << rc.err;
  auto rw = test::run(TEXMAP_BINARY, "bake " + low + " -o " + d.file("w") + common + " --wrap periodic");
  ASSERT_EQ(rw.exit_code, 0) << rw.err;
  const auto jc = nlohmann::json::parse(rc.out), jw = nlohmann::json::parse(rw.out);
  EXPECT_GT(jc["bake"]["uv_outside_faces"].get<int>(), 0);
  EXPECT_LT(jc["bake"]["texels_covered"].get<int>(), 64 * 64);
  EXPECT_NE(rc.err.find("--wrap periodic"), std::string::npos) << rc.err;  // the warning says what to do
  EXPECT_EQ(jw["bake"]["uv_outside_faces"], 0);
  EXPECT_EQ(jw["bake"]["texels_covered"], 64 * 64);
  EXPECT_EQ(jw["bake"]["misses"], 0);
  EXPECT_EQ(jw["tiles"], nlohmann::json({1001}));
  EXPECT_EQ(jw["bake"]["wrap"], nlohmann::json({"periodic", "periodic"}));
  // Every texel a point of the torus mesh: within its faceting (24 x 12 quads: sagittas 0.35 (1 - cos 15 deg) and
  // 1.35 (1 - cos 7.5 deg)) of the torus (sqrt(x^2 + y^2) - 1)^2 + z^2 = 0.35^2.
  const Image p = read_image(d.file("w_position.exr"));
  double worst = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double rx = p.at(x, y, 0), ry = p.at(x, y, 1), rz = p.at(x, y, 2);
      worst = std::max(worst, std::abs(std::hypot(std::hypot(rx, ry) - 1, rz) - 0.35));
    }
  EXPECT_LT(worst, 0.35 * (1 - std::cos(M_PI / 12)) + 1.35 * (1 - std::cos(M_PI / 24)) + 1e-6);
  const std::string rebuild = jw["bake"]["rebuild"].get<std::string>();
  EXPECT_NE(rebuild.find("--wrap periodic"), std::string::npos) << rebuild;
  ASSERT_EQ(rebuild.rfind("texmap ", 0), 0u);
  const auto rb = test::run(TEXMAP_BINARY, rebuild.substr(7) + " -o " + d.file("rebuilt.obj"));
  EXPECT_EQ(rb.exit_code, 0) << rb.err;
  // A layout cannot be mirrored or black.
  auto bad = test::run(TEXMAP_BINARY, "bake " + low + " -o " + d.file("m") + common + " --wrap periodic,mirror");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("periodic or clamp"), std::string::npos) << bad.err;
}

TEST(CliBake, Refusals) {
  test::TempDir d;
  const std::string low = d.file("low.obj");
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + low + " --onto sphere").exit_code, 0);
  // A low mesh without UVs: exit 1 naming it.
  auto r = test::run(TEXMAP_BINARY, "bake " + kData + "/torus.off --high " + low + " -o " + d.file("x"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("torus.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no UVs"), std::string::npos) << r.err;
  // Unknown map, bad size, unknown space, colour from a high mesh without colours.
  EXPECT_EQ(test::run(TEXMAP_BINARY, "bake " + low + " --high " + low + " -o " + d.file("x") + " --maps curvature").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "bake " + low + " --high " + low + " -o " + d.file("x") + " --size 0").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "bake " + low + " --high " + low + " -o " + d.file("x") + " --space world").exit_code, 2);
  r = test::run(TEXMAP_BINARY, "bake " + low + " --high " + low + " -o " + d.file("x") + " --maps color");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no vertex colours"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(d.file("x_color.png")));
  // A map's file equal to an input: refused before any work, the input intact.
  const std::string victim = d.file("v_height.exr");
  test::write_text(victim, "keep me");
  EXPECT_EQ(test::run(TEXMAP_BINARY, "bake " + low + " --high " + victim + " -o " + d.file("v")).exit_code, 2);
  EXPECT_EQ(test::read_text(victim), "keep me");
}

}  // namespace
}  // namespace texmap
