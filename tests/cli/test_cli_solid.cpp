// texmap solid end to end: colours, displacement, the report, usage errors.
#include "mesh/mesh_io.h"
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

TEST(CliSolid, UsageErrors) {
  test::TempDir d;
  EXPECT_EQ(test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("o.ply") + " --noise worley").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("o.ply") + " --frame 1,2,3").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "solid " + kData + "/sphere.obj -o " + d.file("o.ply") + " --lacunarity 1").exit_code, 2);
  EXPECT_FALSE(test::file_exists(d.file("o.ply")));
}

}  // namespace
}  // namespace texmap
