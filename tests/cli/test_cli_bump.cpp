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
  const Image n = read_image(d.file("n.png"));
  EXPECT_EQ(n.width, 128);
  EXPECT_EQ(n.height, 128);
  EXPECT_EQ(n.channels, 3);
  Warnings w;
  const Mesh m = read_mesh(d.file("b.obj"), w);
  ASSERT_TRUE(m.attrs.corner_uvs);
  ASSERT_TRUE(m.attrs.vertex_normals || m.attrs.corner_normals);
  // The normals against the closed form of the height field over the unit sphere: at the equator the height
  // h = 0.02 (0.5 + 0.5 sin(8 pi u)) changes along the arc s = 2 pi u at dh/ds = 0.04 cos(8 pi u), so the bumped
  // normal turns from the radial direction toward -dh/ds along the arc's direction of increasing u, by atan(dh/ds),
  // and stays horizontal. (The map is filtered over the mesh's spacing, 1/32 in u, and differentiated at that scale:
  // the slope measured comes out somewhat below the exact one, never above it.)
  const auto& om = m.om;
  int checked = 0;
  for (auto v : om.vertices()) {
    const Vec3d p = om.point(v);
    if (std::abs(p[2]) > 1e-3) continue;
    for (auto in : om.vih_range(v)) {
      if (om.is_boundary(in)) continue;
      const Vec2d uv = om.texcoord2D(in);
      const Vec3d nn = (m.attrs.corner_normals ? om.normal(in) : om.normal(v)).normalized();
      const double phi = std::atan2(p[1], p[0]);
      const double around = std::remainder(uv[0] - phi / (2 * M_PI), 1.0), back = std::remainder(uv[0] + phi / (2 * M_PI), 1.0);
      ASSERT_TRUE(std::abs(around) < 1e-6 || std::abs(back) < 1e-6) << "u " << uv[0] << " at phi " << phi;
      const Vec3d radial(p[0], p[1], 0), along = (std::abs(around) < 1e-6 ? 1.0 : -1.0) * Vec3d(-p[1], p[0], 0);
      const double slope = 0.04 * std::cos(8 * M_PI * uv[0]);
      EXPECT_NEAR(nn[2], 0, 0.01) << "at " << p;
      const double measured = -(nn | along.normalized()) / (nn | radial.normalized());  // tan of the turn
      if (std::abs(slope) > 0.02) {
        EXPECT_GT(measured / slope, 0.6) << "at u " << uv[0];
        EXPECT_LT(measured / slope, 1.05) << "at u " << uv[0];
        ++checked;
      } else {
        EXPECT_LT(std::abs(measured), 0.045) << "at u " << uv[0];
      }
    }
  }
  EXPECT_GT(checked, 20);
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
