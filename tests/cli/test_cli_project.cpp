// texmap project end to end on the sample sphere, with the report's numbers checked against closed forms.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliProject, SphereReportAndOutput) {
  test::TempDir d;
  const std::string out = d.file("s.obj");
  auto r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + out + " --onto sphere --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& p = j["projection"];
  // data/sphere.obj: 32 segments x 16 rings of radius 1 about the origin (tests/tools/make_samples.cpp).
  EXPECT_NEAR(p["surface"]["radius"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(p["centroid_kind"], "volume");
  EXPECT_EQ(p["pole_corners"], 64);  // 32 triangles at each pole
  EXPECT_EQ(p["seam_faces"], 16);    // one face per ring touches theta = 0 from below
  EXPECT_EQ(p["misses"], 0);
  EXPECT_EQ(p["outside"], 0);
  EXPECT_EQ(j["uv_quality"]["flipped_faces"], 0);
  // The read's two parts, timed apart, are the read: parse then build, one after the other.
  const double parse = j["read_seconds"]["parse"], build = j["read_seconds"]["build"], read = j["seconds"]["read"];
  EXPECT_GT(parse, 0);
  EXPECT_GT(build, 0);
  EXPECT_NEAR(parse + build, read, 1e-9 * (1 + read));
  EXPECT_NE(r.err.find("fitted sphere"), std::string::npos);
  // The written UVs: each corner's (u, v) is the closed form of its vertex direction.
  Warnings w;
  const Mesh m = read_mesh(out, w);
  ASSERT_TRUE(m.attrs.corner_uvs);
  double worst = 0;
  for (auto f : m.om.faces())
    for (auto h : m.om.fh_range(f)) {
      const Vec3d q = m.om.point(m.om.to_vertex_handle(h));
      if (std::hypot(q[0], q[1]) < 1e-12) continue;
      double th = std::atan2(q[1], q[0]);
      if (th < 0) th += 2 * M_PI;
      double du = std::abs(m.om.texcoord2D(h)[0] - th / (2 * M_PI));
      du = std::min(du, std::abs(du - 1));
      worst = std::max({worst, du, std::abs(m.om.texcoord2D(h)[1] - (1 - std::acos(q[2] / q.norm()) / M_PI))});
    }
  EXPECT_LT(worst, 1e-12);
}

TEST(CliProject, UsageErrors) {
  test::TempDir d;
  const std::string in = kData + "/sphere.obj", out = d.file("o.obj");
  EXPECT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + out).exit_code, 2);  // --onto is required
  auto r = test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto sphere --axis 0,0,1 --ref 0,0,2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("parallel"), std::string::npos);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto sphere --axis 1,2").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto plane --theta 0:90").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + out + " --onto cone").exit_code, 2);
  EXPECT_FALSE(test::file_exists(out));
  r = test::run(TEXMAP_BINARY, "project " + in + " -o " + d.file("o.stl") + " --onto sphere");
  EXPECT_EQ(r.exit_code, 1);  // STL would drop the UVs just made
  EXPECT_FALSE(test::file_exists(d.file("o.stl")));
}

TEST(CliProject, MaxUVErrorReportsRefinement) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "project " + kData + "/cube.obj -o " + d.file("c.obj") +
                                        " --onto sphere --max-uv-error 0.005 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& f = j["projection"]["refine"];
  EXPECT_EQ(f["faces_before"], 6);
  EXPECT_GT(f["faces_added"].get<int>(), 0);
  EXPECT_LE(f["largest_remaining_error"].get<double>(), 0.005);
  EXPECT_EQ(f["reached"], true);
  EXPECT_EQ(j["write"]["faces_written"], f["faces_after"]);
}

}  // namespace
}  // namespace texmap
