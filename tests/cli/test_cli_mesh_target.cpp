// texmap project --onto mesh and --onto torus end to end: UVs transferred from a target file, the report's counts,
// and the refusals (a target without UVs, a missing --target, options of other surfaces, --target as the output).
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliMeshTarget, TransfersTheTargetsUVsAndReportsHitsAndSeams) {
  test::TempDir d;
  const std::string target = d.file("target.obj"), out = d.file("out.obj");
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + target + " --onto sphere").exit_code, 0);
  // The same sphere as source: every vertex lands on a target vertex, so the transferred corner UVs must equal the
  // target's own, face by face (seams and poles included: each face is evaluated on its own side).
  auto r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + out + " --onto mesh --target " + target + " --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& p = j["projection"];
  EXPECT_EQ(p["surface"]["kind"], "mesh");
  EXPECT_EQ(p["misses"], 0);
  EXPECT_EQ(p["hits"], p["samples"]);
  EXPECT_LT(p["distance_to_surface"]["max"].get<double>(), 1e-12);
  EXPECT_EQ(j["uv_quality"]["flipped_faces"], 0);
  Warnings w;
  const Mesh a = read_mesh(target, w), b = read_mesh(out, w);
  ASSERT_EQ(a.om.n_faces(), b.om.n_faces());
  double worst = 0;
  for (auto f : a.om.faces()) {
    auto ha = a.om.fh_range(f).begin();
    for (auto hb : b.om.fh_range(OpenMesh::FaceHandle(f.idx()))) worst = std::max(worst, (a.om.texcoord2D(*ha++) - b.om.texcoord2D(hb)).norm());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NE(r.err.find("fitted mesh: --target"), std::string::npos) << r.err;
}

// The box mapping (--via surface) is affine on every side, so a box-mapped target interpolates it exactly: a refined
// copy of the target (its faces split on their own planes, as --max-uv-error does) must get from the transfer exactly
// the UVs the box gives it directly. (Run by hand on CGAL's bunny, 75k faces refined to 77k: largest difference
// 2.2e-16.)
TEST(CliMeshTarget, BoxMappedTargetTransfersExactlyOntoARefinedCopy) {
  test::TempDir d;
  const std::string target = d.file("box.obj"), fine = d.file("fine.obj"), direct = d.file("direct.obj"), moved = d.file("moved.obj");
  // Triangles (through STL): a refined non-planar quad's pieces have normals of their own, which may face another
  // box side than the quad's mean normal did.
  ASSERT_EQ(test::run(TEXMAP_BINARY, "convert " + kData + "/torus.off " + d.file("torus.stl")).exit_code, 0);
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + d.file("torus.stl") + " -o " + target + " --onto box").exit_code, 0);
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + target + " -o " + fine + " --onto sphere --max-uv-error 0.002").exit_code, 0);
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + fine + " -o " + direct + " --onto box").exit_code, 0);
  auto r = test::run(TEXMAP_BINARY, "project " + fine + " -o " + moved + " --onto mesh --target " + target + " --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["projection"]["misses"], 0);
  EXPECT_EQ(j["uv_quality"]["flipped_faces"], 0);
  Warnings w;
  const Mesh a = read_mesh(direct, w), b = read_mesh(moved, w);
  ASSERT_EQ(a.om.n_faces(), b.om.n_faces());
  ASSERT_GT(a.om.n_faces(), 576u);  // the refinement split some of the torus's 576 triangles
  double worst = 0;
  for (auto f : a.om.faces()) {
    auto ha = a.om.fh_range(f).begin();
    for (auto hb : b.om.fh_range(OpenMesh::FaceHandle(f.idx()))) worst = std::max(worst, (a.om.texcoord2D(*ha++) - b.om.texcoord2D(hb)).norm());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(CliMeshTarget, Refusals) {
  test::TempDir d;
  const std::string in = kData + "/sphere.obj", out = d.file("o.obj");
  // A target without UVs: exit 1, naming it.
  auto r = test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto mesh --target " + kData + "/torus.off");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("torus.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no UVs"), std::string::npos) << r.err;
  // No --target, --target for another surface, --tube for a sphere: usage errors.
  EXPECT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto mesh").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto sphere --target " + in).exit_code, 2);
  r = test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto sphere --tube 0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("torus"), std::string::npos) << r.err;
  // The output may not be the target.
  const std::string t = d.file("t.obj");
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + t + " --onto sphere").exit_code, 0);
  const std::string before = test::read_text(t);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + t + " --onto mesh --target " + t).exit_code, 2);
  EXPECT_EQ(test::read_text(t), before);
  EXPECT_FALSE(test::file_exists(out));
}

TEST(CliMeshTarget, TorusFitsTheSampleTorusAndWrapsBothWays) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "project " + kData + "/torus.off -o " + d.file("t.obj") + " --onto torus --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& s = j["projection"]["surface"];
  // data/torus.off: R = 1, r = 0.35 about the origin (tests/tools/make_samples.cpp).
  EXPECT_NEAR(s["radius"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(s["tube"].get<double>(), 0.35, 1e-9);
  EXPECT_EQ(s["periodic"]["u"], true);
  EXPECT_EQ(s["periodic"]["v"], true);
  EXPECT_EQ(j["uv_quality"]["flipped_faces"], 0);
  EXPECT_NE(r.err.find("--radius 1 --tube 0.35"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace texmap
