// texmap hypertexture end to end: the report, a mesh base, errors.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliHypertexture, SphereBoxAndMeshBases) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "hypertexture -o " + d.file("h.obj") + " --size 0.1 --distance 0.01 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["self_intersecting"], false);
  EXPECT_EQ(j["components"], 1);
  Warnings w;
  EXPECT_EQ(read_mesh(d.file("h.obj"), w).om.n_faces(), j["faces"].get<size_t>());
  r = test::run(TEXMAP_BINARY, "hypertexture -o " + d.file("b.ply") + " --base box --radius 0.5 --amplitude 0 --size 0.1 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["closed"], true);
  r = test::run(TEXMAP_BINARY, "hypertexture -o " + d.file("t.obj") + " --base " + kData + "/torus.off --soft 0.1 --size 0.06 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["closed"], true);
}

TEST(CliHypertexture, Errors) {
  test::TempDir d;
  // An open base mesh has no inside.
  auto r = test::run(TEXMAP_BINARY, "hypertexture -o " + d.file("o.obj") + " --base " + kData + "/cylinder.ply");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("closed"), std::string::npos);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "hypertexture -o " + d.file("o.obj") + " --bias 1.5").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "hypertexture -o " + d.file("o.obj") + " --size 0").exit_code, 2);
  EXPECT_FALSE(test::file_exists(d.file("o.obj")));
}

}  // namespace
}  // namespace texmap
