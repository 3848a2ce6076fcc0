// The one refinement loop's stop rules, and the soup's mesh keeping a cage's subdivision tags through splits.
#include "mapping/refine/polygon_soup.h"
#include "mapping/refine/refine_loop.h"

#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <set>

namespace texmap {
namespace {

// A refinement that doubles its faces each round and is "done" once it has `enough` faces.
struct Doubling {
  size_t faces = 10, enough = 0;
  bool can_grow = true;
  RefineStop run(const RefineLimits& lim, int& rounds) {
    return refine_until<size_t>(
        lim, rounds, RefineStop::Tolerance, [&] { return faces < enough; },
        [&]() -> std::optional<size_t> {
          if (!can_grow) return std::nullopt;
          return faces * 2;
        },
        [](size_t n) { return static_cast<double>(n); }, [&](size_t&& n) { faces = n; });
  }
};

TEST(RefineLoop, StopsForEachReasonAndNeverPassesTheFaceLimit) {
  {
    Doubling d{10, 70};  // 10 -> 20 -> 40 -> 80
    int rounds = 0;
    EXPECT_EQ(d.run(RefineLimits{1000, 40}, rounds), RefineStop::Tolerance);
    EXPECT_EQ(rounds, 3);
    EXPECT_EQ(d.faces, 80u);
  }
  {
    Doubling d{10, 1000000};
    int rounds = 0;
    EXPECT_EQ(d.run(RefineLimits{100, 40}, rounds), RefineStop::FaceLimit);
    EXPECT_EQ(d.faces, 80u);  // 160 would pass 100: that round is not taken
    EXPECT_EQ(rounds, 3);
  }
  {
    Doubling d{10, 1000000};
    int rounds = 0;
    EXPECT_EQ(d.run(RefineLimits{1u << 30, 2}, rounds), RefineStop::RoundLimit);
    EXPECT_EQ(d.faces, 40u);
  }
  {
    Doubling d{10, 1000000, false};
    int rounds = 0;
    EXPECT_EQ(d.run(RefineLimits{1u << 30, 40}, rounds), RefineStop::RateLimit);
    EXPECT_EQ(rounds, 0);
  }
  EXPECT_STREQ(stop_reason(RefineStop::Tolerance), "tolerance reached");
  EXPECT_STREQ(stop_reason(RefineStop::FaceLimit), "face limit");
  EXPECT_STREQ(stop_reason(RefineStop::RoundLimit), "round limit");
  EXPECT_STREQ(stop_reason(RefineStop::Level), "uniform level reached");
  EXPECT_TRUE(target_met(RefineStop::Level));
  EXPECT_FALSE(target_met(RefineStop::RateLimit));
}

// Every edge of every face, marked.
std::unordered_map<uint64_t, int> all_edges(const Polygons& g) {
  std::unordered_map<uint64_t, int> m;
  for (size_t f = 0; f < g.faces(); ++f)
    for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k)
      m.emplace(EdgeKey::of(g.cv[k], g.cv[k + 1 < g.offs[f + 1] ? k + 1 : g.offs[f]]), -1);
  return m;
}

TEST(RefineSoup, CreasesBecomeChainsAndHolesStayHolesThroughTwoRounds) {
  Mesh cube = shapes::cube();
  // A crease on the edge of vertices 0 and 1 (a cube edge), a corner at 2, a hole at face 3.
  const OpenMesh::VertexHandle v0(0), v1(1);
  bool is_edge = false;
  for (auto w : cube.om.vv_range(v0)) is_edge = is_edge || w == v1;
  ASSERT_TRUE(is_edge);
  cube.sharpness.crease_edges = {{0, 1}};
  cube.sharpness.crease_sharpness = {2.5};
  cube.sharpness.corner_vertices = {2};
  cube.sharpness.corner_sharpness = {4};
  cube.sharpness.hole_faces = {3};
  Polygons g = from_mesh(cube);
  std::vector<Vec2d> uv = g.old_uv;
  for (int round = 0; round < 2; ++round) {
    auto marks = all_edges(g);
    g = split(g, marks);
  }
  Warnings w;
  const Mesh out = to_mesh(cube, g, g.old_uv, w);
  const SharpnessTags& t = out.sharpness;
  // The edge is cut in 4 pieces, in order from vertex 0 to vertex 1, each on the segment, with the same sharpness.
  ASSERT_EQ(t.crease_edges.size(), 4u);
  const Vec3d a = cube.om.point(v0), b = cube.om.point(v1);
  EXPECT_EQ(t.crease_edges.front().first, 0);
  EXPECT_EQ(t.crease_edges.back().second, 1);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(t.crease_sharpness[i], 2.5);
    if (i > 0) {
      EXPECT_EQ(t.crease_edges[i].first, t.crease_edges[i - 1].second);
    }
    const Vec3d p = out.om.point(OpenMesh::VertexHandle(t.crease_edges[i].second));
    EXPECT_NEAR((p - (a + (b - a) * ((i + 1) / 4.0))).norm(), 0, 1e-15);
  }
  EXPECT_EQ(t.corner_vertices, std::vector<int>{2});
  // The hole: exactly the faces cut from face 3, which cover its area.
  std::set<int> holes(t.hole_faces.begin(), t.hole_faces.end());
  size_t pieces = 0;
  double area = 0;
  for (size_t f = 0; f < g.faces(); ++f)
    if (g.origin_of(f) == 3) {
      ++pieces;
      EXPECT_TRUE(holes.count(static_cast<int>(f)));
      area += poly_normal(g, f).norm() / 2;
    }
  EXPECT_EQ(holes.size(), pieces);
  EXPECT_GT(pieces, 1u);
  EXPECT_NEAR(area, 1.0, 1e-12);  // a face of the unit cube
  EXPECT_TRUE(w.items.empty());
}

}  // namespace
}  // namespace texmap
