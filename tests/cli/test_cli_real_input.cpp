// The command-line side of issue 15: values that used to be ignored are usage errors, limits say which one stopped
// the work, and --axis auto says which axis it chose.
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliRealInput, RadiusAndHeightMustBePositive) {
  test::TempDir d;
  for (const char* bad : {"nan", "-1", "0", "inf", "1x"}) {
    auto r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("o.obj") + " --onto sphere --radius " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << r.err;
    EXPECT_NE(r.err.find("--radius"), std::string::npos) << r.err;
  }
  auto r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("o.obj") + " --onto cylinder --height 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--height"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(d.file("o.obj")));
  // A given radius is used as given.
  r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("o.obj") + " --onto sphere --radius 2.5 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["projection"]["surface"]["radius"].get<double>(), 2.5);
}

TEST(CliRealInput, MaxUVErrorSaysWhichLimitStoppedIt) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("o.obj") +
                                        " --onto sphere --via centroid --max-uv-error 1e-9 --max-rounds 2 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("round limit (--max-rounds 2)"), std::string::npos) << r.err;
  auto j = nlohmann::json::parse(r.out)["projection"]["refine"];
  EXPECT_EQ(j["stop_reason"], "round limit");
  EXPECT_EQ(j["rounds"], 2);
  r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("o.obj") +
                                   " --onto sphere --via centroid --max-uv-error 1e-9 --max-faces 3000 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("face limit (--max-faces 3000)"), std::string::npos) << r.err;
  j = nlohmann::json::parse(r.out)["projection"]["refine"];
  EXPECT_EQ(j["stop_reason"], "face limit");
  EXPECT_LE(j["faces_after"].get<size_t>(), 3000u);  // a limit, never overshot
}

TEST(CliRealInput, PlaneViaCentroidCountsItsMisses) {
  // The default plane passes through the centroid: every ray from the centroid runs in the plane or away from it and
  // misses; the fallback maps the points, and the report counts every miss.
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "project " + kData + "/cube.obj -o " + d.file("o.obj") + " --onto plane --via centroid --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["projection"];
  EXPECT_GT(j["misses"].get<size_t>(), 0u);
  EXPECT_EQ(j["misses"], j["misses_mapped_by_surface"]);
  EXPECT_NE(r.err.find("missed the surface"), std::string::npos) << r.err;
}

TEST(CliRealInput, DisplaceUniformTakesNoTolerance) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "displace " + kData + "/sphere.obj -o " + d.file("o.obj") + " --map " + kData +
                                        "/height.png --uniform 1 --tolerance 0.01");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--uniform"), std::string::npos) << r.err;
  r = test::run(TEXMAP_BINARY, "displace " + kData + "/sphere.obj -o " + d.file("o.obj") + " --map " + kData +
                                   "/height.png --onto sphere --uniform 1 --scale 0.05 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["displace"];
  EXPECT_TRUE(j["tolerance_reached"].is_null());  // uniform mode has no tolerance to reach
  EXPECT_EQ(j["stop_reason"], "uniform level reached");
}

TEST(CliRealInput, AxisAutoPrintsTheAxisItChose) {
  test::TempDir d;
  // A Y-up post: radius 0.2, height 3 along y, 24 x 8 quads; its principal axis is +y.
  std::string obj;
  const int n = 24, m = 8;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i)
      obj += "v " + std::to_string(0.2 * std::cos(2 * M_PI * i / n)) + " " + std::to_string(3.0 * j / m) + " " +
             std::to_string(0.2 * std::sin(2 * M_PI * i / n)) + "\n";
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * n + i + 1, b = j * n + (i + 1) % n + 1;
      obj += "f " + std::to_string(a) + " " + std::to_string(a + n) + " " + std::to_string(b + n) + " " + std::to_string(b) + "\n";
    }
  test::write_text(d.file("post.obj"), obj);
  auto r = test::run(TEXMAP_BINARY, "project " + d.file("post.obj") + " -o " + d.file("o.obj") + " --onto cylinder --axis auto --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("--axis "), std::string::npos) << r.err;
  const auto a = nlohmann::json::parse(r.out)["projection"]["surface"]["axis"];
  EXPECT_NEAR(a[1].get<double>(), 1.0, 1e-9) << a;
  EXPECT_EQ(nlohmann::json::parse(r.out)["projection"]["outside"], 0);
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

TEST(CliRealInput, InfoDescribesTheFileAsRead) {
  test::TempDir d;
  // Four triangles on one edge 1-2 (one of them a duplicate of the first), a vertex only the third face uses, and
  // one vertex no face uses. Counted by hand: 6 vertices, 4 faces, 1 isolated, edges 1-2 (four faces), 2-3 and 3-1
  // (twice in the same direction) non-manifold, vertices 1, 2, 3 on them, 1 duplicate face.
  test::write_text(d.file("nm.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nv 5 5 5\n"
                                     "f 1 2 3\nf 1 2 4\nf 2 1 5\nf 1 2 3\n");
  auto r = test::run(TEXMAP_BINARY, "info " + d.file("nm.obj") + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto f = j["file_as_read"]["as_read"];
  EXPECT_EQ(f["vertices"], 6);
  EXPECT_EQ(f["faces"], 4);
  EXPECT_EQ(f["isolated_vertices"], 1);
  EXPECT_EQ(f["nonmanifold_edges"], 3);
  EXPECT_EQ(f["nonmanifold_vertices"], 3);
  EXPECT_EQ(f["duplicate_faces"], 1);
  EXPECT_EQ(f["manifold"], false);
  // The repair invents no isolated vertex: only the file's own isolated one remains.
  EXPECT_EQ(j["isolated_vertices"], 1);
  EXPECT_EQ(j["file_as_read"]["repair"]["vertices_added"].get<int>(), j["vertices"].get<int>() - 6);
  // A bowtie (two triangles sharing one vertex): one non-manifold vertex, no non-manifold edge.
  test::write_text(d.file("bow.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
  r = test::run(TEXMAP_BINARY, "info " + d.file("bow.obj") + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto b = nlohmann::json::parse(r.out)["file_as_read"]["as_read"];
  EXPECT_EQ(b["nonmanifold_vertices"], 1);
  EXPECT_EQ(b["nonmanifold_edges"], 0);
  EXPECT_EQ(b["isolated_vertices"], 0);
}

}  // namespace
}  // namespace texmap
