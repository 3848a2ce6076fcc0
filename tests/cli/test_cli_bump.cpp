// texmap bump end to end: projecting when the input has no UVs, the report, the normal map, usage errors.
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliBump, SphereWithProjectionReportAndNormalMap) {
  test::TempDir d;
  Image h;
  h.width = 256, h.height = 128, h.channels = 1;
  h.texels.resize(256 * 128);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 256; ++x) h.at(x, y, 0) = static_cast<float>(0.5 + 0.5 * std::sin(2 * M_PI * 4 * (x + 0.5) / 256));
  write_image(h, d.file("h.exr"));
  auto r = test::run(TEXMAP_BINARY, "bump " + kData + "/sphere.obj -o " + d.file("b.obj") + " --map " + d.file("h.exr") +
                                        " --scale 0.02 --onto sphere --normal-map " + d.file("n.png") + " --size 128 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bump"]["faces_without_uv_area"], 0);
  EXPECT_EQ(j["projection"]["surface"]["kind"], "sphere");
  EXPECT_GT(j["bump"]["max_tilt_deg"].get<double>(), 1.0);
  EXPECT_EQ(j["normal_map"]["size"], 128);
  const Image n = read_image(d.file("n.png"));
  EXPECT_EQ(n.width, 128);
  EXPECT_EQ(n.channels, 3);
  Warnings w;
  const Mesh m = read_mesh(d.file("b.obj"), w);
  EXPECT_TRUE(m.attrs.corner_uvs);
  EXPECT_TRUE(m.attrs.vertex_normals || m.attrs.corner_normals);
}

TEST(CliBump, UsageErrors) {
  test::TempDir d;
  Image h;
  h.width = h.height = 4, h.channels = 1;
  h.texels.assign(16, 0.5f);
  write_image(h, d.file("h.exr"));
  // The sample sphere has no UVs: --onto is needed.
  auto r = test::run(TEXMAP_BINARY, "bump " + kData + "/sphere.obj -o " + d.file("b.obj") + " --map " + d.file("h.exr"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--onto"), std::string::npos);
  EXPECT_FALSE(test::file_exists(d.file("b.obj")));
  r = test::run(TEXMAP_BINARY, "bump " + kData + "/cube.obj -o " + d.file("b.obj") + " --map " + d.file("h.exr") + " --channel 2");
  EXPECT_EQ(r.exit_code, 2);
  r = test::run(TEXMAP_BINARY, "bump " + kData + "/cube.obj -o " + d.file("b.obj") + " --map " + d.file("missing.exr"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(test::file_exists(d.file("b.obj")));
}

}  // namespace
}  // namespace texmap
