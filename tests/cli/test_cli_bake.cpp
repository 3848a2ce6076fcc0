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
