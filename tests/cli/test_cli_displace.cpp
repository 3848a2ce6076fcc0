// texmap displace end to end: the report's numbers, the printed default tolerance, usage errors.
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"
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
