// The UV-quality analyzer on closed forms: an isometric grid has stretch 1 everywhere; a sliver with a huge stretch
// moves the mean and the maximum but not the area-weighted median or 95th percentile.
#include "mapping/uv_quality.h"
#include "mesh/mesh_soup.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

// An n x n grid of unit squares split into triangles, UV = position / n (an isometry up to scale); optionally one
// extra tiny triangle off to the side whose UVs are scaled by `factor` along x.
Mesh grid(int n, double sliver_factor) {
  MeshSoup s;
  s.file = "grid";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      s.positions.emplace_back(i, j, 0);
      s.uv_pool.emplace_back(double(i) / n, double(j) / n);
    }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  auto tri = [&](int a, int b, int c) {
    for (int v : {a, b, c}) s.corner_vertex.push_back(v), s.corner_uv.push_back(v);
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) tri(id(i, j), id(i + 1, j), id(i + 1, j + 1)), tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
  if (sliver_factor > 0) {
    const int a = static_cast<int>(s.positions.size());
    s.positions.emplace_back(n + 1, 0, 0), s.positions.emplace_back(n + 1.001, 0, 0), s.positions.emplace_back(n + 1, 0.001, 0);
    s.uv_pool.emplace_back(0.0, 0.0), s.uv_pool.emplace_back(0.001 * sliver_factor / n, 0.0), s.uv_pool.emplace_back(0.0, 0.001 / n);
    tri(a, a + 1, a + 2);
  }
  Warnings w;
  return build_mesh(std::move(s), w);
}

TEST(UVQuality, IsometricGridHasStretchOneEverywhere) {
  const UVQuality q = measure_uv_quality(grid(8, 0));
  EXPECT_NEAR(q.l2_stretch, 1, 1e-12);
  EXPECT_NEAR(q.linf_stretch, 1, 1e-12);
  EXPECT_NEAR(q.l2_stretch_median, 1, 1e-12);
  EXPECT_NEAR(q.l2_stretch_p95, 1, 1e-12);
  EXPECT_NEAR(q.mean_angle_distortion_deg, 0, 1e-9);
  EXPECT_NEAR(q.area_distortion, 0, 1e-12);
  EXPECT_EQ(q.flipped_faces, 0u);
}

TEST(UVQuality, ASliverMovesTheMeanNotTheMedian) {
  const UVQuality q = measure_uv_quality(grid(8, 1e-6));  // UVs shrunk a millionfold along x: stretch 1e6
  EXPECT_GT(q.linf_stretch, 1e5);  // the sliver's own stretch
  EXPECT_NEAR(q.l2_stretch_median, 1, 1e-3);
  EXPECT_NEAR(q.l2_stretch_p95, 1, 1e-3);
  EXPECT_GT(q.l2_stretch, 10 * q.l2_stretch_median);
}

}  // namespace
}  // namespace texmap
