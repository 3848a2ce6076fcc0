// texmap envmap end to end: bake uv and colour, the report, errors.
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliEnvmap, BakesUVAndColour) {
  test::TempDir d;
  Image env;
  env.width = 128, env.height = 64, env.channels = 3;
  env.texels.resize(128 * 64 * 3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x)
      for (int c = 0; c < 3; ++c) env.at(x, y, c) = c == 0 ? y / 63.0f : c == 1 ? x / 127.0f : 0.5f;
  write_image(env, d.file("env.exr"));
  auto r = test::run(TEXMAP_BINARY, "envmap " + kData + "/sphere.obj -o " + d.file("uv.obj") + " --map " + d.file("env.exr") +
                                        " --eye 0,0,10 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["layout"], "latlong");
  EXPECT_EQ(j["samples"], 482);
  EXPECT_GT(j["facing_away"].get<int>(), 0);  // the far side of the sphere
  Warnings w;
  EXPECT_TRUE(read_mesh(d.file("uv.obj"), w).attrs.corner_uvs);
  r = test::run(TEXMAP_BINARY, "envmap " + kData + "/sphere.obj -o " + d.file("c.ply") + " --map " + d.file("env.exr") +
                                   " --eye 0,0,10 --bake color --convention oiio --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["mean_cone_deg"].get<double>(), 1.0);
  const Mesh c = read_mesh(d.file("c.ply"), w);
  ASSERT_TRUE(c.attrs.vertex_colors);
  // The vertex facing the eye reflects +z: the top rows of the map (red = v) under the oiio convention, averaged over
  // the footprint its neighbours span (R turns by 2 x 11.25 degrees: dv = 0.125; the EWA Gaussian on a coarse level
  // reaches a little further). Vertex 200, on the seventh ring (near the equator), reflects lower directions: less red.
  EXPECT_GE(c.om.color(OpenMesh::VertexHandle(0))[0], 0.8 * 255);
  EXPECT_GT(c.om.color(OpenMesh::VertexHandle(0))[0], c.om.color(OpenMesh::VertexHandle(200))[0]);
}

TEST(CliEnvmap, Errors) {
  test::TempDir d;
  Image env;
  env.width = 50, env.height = 32, env.channels = 3;
  env.texels.assign(50 * 32 * 3, 0.5f);
  write_image(env, d.file("odd.exr"));
  auto r = test::run(TEXMAP_BINARY, "envmap " + kData + "/sphere.obj -o " + d.file("o.obj") + " --map " + d.file("odd.exr") + " --eye 0,0,5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("odd.exr"), std::string::npos);
  EXPECT_FALSE(test::file_exists(d.file("o.obj")));
  EXPECT_EQ(test::run(TEXMAP_BINARY, "envmap " + kData + "/sphere.obj -o " + d.file("o.obj") + " --map " + d.file("odd.exr")).exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "envmap " + kData + "/sphere.obj -o " + d.file("o.obj") + " --map " + d.file("odd.exr") +
                                         " --eye 0,0,5 --convention maya").exit_code, 2);
}

}  // namespace
}  // namespace texmap
