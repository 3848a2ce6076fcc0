// The UV-quality analyzer on closed forms: an isometric grid has stretch 1 everywhere; a sliver with a huge stretch
// moves the mean and the maximum but not the area-weighted median or 95th percentile.
#include "mapping/uv_quality.h"
#include "mesh/mesh_soup.h"

#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <random>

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

// An n x n grid of unit squares (two triangles each) with UV = A (x, y) / n for a 2 x 2 matrix A, off-centre in 3-D.
Mesh affine_grid(int n, double a00, double a01, double a10, double a11, bool flip_half = false) {
  MeshSoup s;
  s.file = "affine grid";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.positions.emplace_back(1e3 + i, -7.5 + j, 3.25);
  auto uv = [&](int i, int j) { return Vec2d((a00 * i + a01 * j) / n, (a10 * i + a11 * j) / n); };
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  auto tri = [&](std::initializer_list<std::pair<int, int>> c, bool mirrored) {
    for (auto [i, j] : c) {
      s.corner_vertex.push_back(id(i, j));
      Vec2d t = uv(i, j);
      if (mirrored) t[0] = -t[0];
      s.uv_pool.push_back(t);
      s.corner_uv.push_back(static_cast<int64_t>(s.uv_pool.size()) - 1);
    }
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool m = flip_half && i < n / 2;
      tri({{i, j}, {i + 1, j}, {i + 1, j + 1}}, m);
      tri({{i, j}, {i + 1, j + 1}, {i, j + 1}}, m);
    }
  Warnings w;
  return build_mesh(std::move(s), w);
}

// The angles of triangle (a, b, c) at its corners, by the law of cosines on side lengths (not the analyzer's way).
std::array<double, 3> angles(double la, double lb, double lc) {  // la opposite a, ...
  auto at = [](double opp, double s1, double s2) { return std::acos((s1 * s1 + s2 * s2 - opp * opp) / (2 * s1 * s2)); };
  return {at(la, lb, lc), at(lb, lc, la), at(lc, la, lb)};
}

TEST(UVQuality, HalfTheSquareCoversHalf) {
  // UV = (x / 2n, y / n): the left half of [0,1]^2 (a 512 raster's cell centres split exactly at u = 0.5).
  const UVQuality q = measure_uv_quality(affine_grid(8, 0.5, 0, 0, 1));
  EXPECT_DOUBLE_EQ(q.coverage, 0.5);
  // The map from UV back to 3-D scales by 2n and n; with Sander's normalization sqrt(A_uv / A_3d) = sqrt(0.5) / n:
  // L-infinity stretch 2n sqrt(0.5) / n = sqrt(2), L2 sqrt((4 + 1) / 2) sqrt(0.5) = sqrt(1.25).
  EXPECT_NEAR(q.linf_stretch, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q.l2_stretch, std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(q.area_distortion, 0, 1e-12);  // a uniform map: every triangle has its share of the UV area
}

TEST(UVQuality, AShearHasItsSingularValuesAndAngles) {
  // UV = [[1, s], [0, 1]] (x, y) / n: determinant 1 (areas kept, area distortion 0); the singular values of the shear
  // are sqrt((2 + s^2 +- s sqrt(s^2 + 4)) / 2), those of its inverse the same pair, so the stretch of the map back to
  // 3-D is L-infinity = the larger, L2 = sqrt((2 + s^2) / 2).
  for (double sh : {0.25, 1.0, 3.0}) {
    const int n = 6;
    const UVQuality q = measure_uv_quality(affine_grid(n, 1, sh, 0, 1));
    const double big = std::sqrt((2 + sh * sh + sh * std::sqrt(sh * sh + 4)) / 2);
    EXPECT_NEAR(q.linf_stretch, big, 1e-12) << sh;
    EXPECT_NEAR(q.l2_stretch, std::sqrt((2 + sh * sh) / 2), 1e-12) << sh;
    EXPECT_NEAR(q.l2_stretch_median, std::sqrt((2 + sh * sh) / 2), 1e-12) << sh;
    EXPECT_NEAR(q.area_distortion, 0, 1e-12) << sh;
    EXPECT_EQ(q.flipped_faces, 0u);
    // Angle distortion: the two triangles of a cell, in 3-D right isosceles (90, 45, 45), in UV sheared; the mean of
    // |3-D angle - UV angle| over the 6 corners, in degrees.
    auto len = [](double x, double y) { return std::hypot(x, y); };
    // Cell corners (0,0) (1,0) (1,1) (0,1) map to (0,0) (1,0) (1+s,1) (s,1).
    const auto t1 = angles(len(sh, 1), len(1 + sh, 1), 1);       // triangle (0,0) (1,0) (1+s,1): sides opposite each
    const auto t2 = angles(len(1, 0), len(sh, 1), len(1 + sh, 1));  // triangle (0,0) (1+s,1) (s,1)
    const double deg = 180 / M_PI;
    const double expected = (std::abs(M_PI / 4 - t1[0]) + std::abs(M_PI / 2 - t1[1]) + std::abs(M_PI / 4 - t1[2]) +
                             std::abs(M_PI / 4 - t2[0]) + std::abs(M_PI / 4 - t2[1]) + std::abs(M_PI / 2 - t2[2])) / 6 * deg;
    EXPECT_NEAR(q.mean_angle_distortion_deg, expected, 1e-9) << sh;
  }
}

TEST(UVQuality, EveryCornerAngleOfAGeneralTriangleCounts) {
  // One scalene triangle whose UV triangle changes all three angles (each by a different amount and sign): the mean
  // |3-D angle - UV angle| over its corners, from the law of cosines on the side lengths.
  MeshSoup s;
  s.file = "triangle";
  s.positions = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(0.3, 0.8, 0)};
  s.uv_pool = {Vec2d(0.1, 0.1), Vec2d(0.7, 0.1), Vec2d(0.5, 0.8)};
  s.corner_vertex = {0, 1, 2};
  s.corner_uv = {0, 1, 2};
  s.face_offsets = {0, 3};
  Warnings w;
  const UVQuality q = measure_uv_quality(build_mesh(std::move(s), w));
  auto d = [](double ax, double ay, double bx, double by) { return std::hypot(bx - ax, by - ay); };
  // Sides opposite corners 0, 1, 2.
  const auto a3 = angles(d(1, 0, 0.3, 0.8), d(0, 0, 0.3, 0.8), 1.0);
  const auto auv = angles(d(0.7, 0.1, 0.5, 0.8), d(0.1, 0.1, 0.5, 0.8), d(0.1, 0.1, 0.7, 0.1));
  const double expected = (std::abs(a3[0] - auv[0]) + std::abs(a3[1] - auv[1]) + std::abs(a3[2] - auv[2])) / 3 * 180 / M_PI;
  ASSERT_GT(std::min({std::abs(a3[0] - auv[0]), std::abs(a3[1] - auv[1]), std::abs(a3[2] - auv[2])}), 0.05);
  EXPECT_NEAR(q.mean_angle_distortion_deg, expected, 1e-9);
}

TEST(UVQuality, MirroredFacesCountAsFlippedAndTheirBorderAsASeam) {
  // The left half's UVs mirrored in u: its 2 x (n/2) x n triangles are flipped, and the column of edges between the
  // halves (n unit edges) carries different UVs on its two sides.
  const int n = 8;
  const UVQuality q = measure_uv_quality(affine_grid(n, 1, 0, 0, 1, true));
  EXPECT_EQ(q.flipped_faces, static_cast<size_t>(n * n));
  EXPECT_NEAR(q.seam_length, 0.0 + n, 1e-12);
}


// The quantile by selection against its definition computed the plain way: sort by stretch, run the areas up, take the
// first stretch where the running sum reaches p * total. Many ties (stretches on a coarse grid), areas that vary
// over six orders of magnitude, sizes around the selection's cut-over to a sort (32), and p at the ends.
TEST(UVQuality, AreaWeightedQuantileBySelectionIsTheSortedDefinition) {
  std::mt19937_64 rng(7);
  for (size_t n : {size_t(1), size_t(2), size_t(31), size_t(33), size_t(1000), size_t(100000)}) {
    std::vector<StretchSample> v(n);
    for (auto& s : v)
      s = StretchSample{std::pow(10.0, std::uniform_real_distribution<double>(-3, 3)(rng)),
                        1 + std::uniform_int_distribution<int>(0, 40)(rng) / 8.0};
    double total = 0;
    for (const auto& s : v) total += s.a3;
    std::vector<StretchSample> sorted = v;
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.l2 < b.l2; });
    for (double p : {0.0, 0.05, 0.5, 0.95, 0.999, 1.0}) {
      double acc = 0, expected = sorted.back().l2;
      for (const auto& s : sorted)
        if ((acc += s.a3) >= p * total) {
          expected = s.l2;
          break;
        }
      std::vector<StretchSample> w = v;
      EXPECT_EQ(area_weighted_quantile(w.data(), w.size(), p, total), expected) << n << " p " << p;
    }
  }
  std::vector<StretchSample> none;
  EXPECT_EQ(area_weighted_quantile(none.data(), none.size(), 0.5, 0), 0);
}


// Triangles without a stretch (UVs collapsed to a point) are left out of the quantiles, however much 3-D area they
// have. Five unit right triangles with UVs scaled by s = 1..5 (own L2 stretch 1/s, UV area s^2/2) and fifty
// collapsed ones: the areas 1/2 each run up over 1/5, 1/4, 1/3 to the median 1/3 and to 1 at the 95th percentile,
// times Sander's normalization sqrt(sum UV area / sum 3-D area) = sqrt(27.5 / 2.5) = sqrt(11).
TEST(UVQuality, TrianglesWithoutAStretchAreLeftOutOfTheQuantiles) {
  MeshSoup s;
  s.file = "pieces";
  auto tri = [&](double x, double uv_scale, bool collapsed) {
    const int a = static_cast<int>(s.positions.size());
    s.positions.insert(s.positions.end(), {Vec3d(x, 0, 0), Vec3d(x + 1, 0, 0), Vec3d(x, 1, 0)});
    for (const Vec2d& t : {Vec2d(0, 0), Vec2d(uv_scale, 0), Vec2d(0, uv_scale)}) s.uv_pool.push_back(collapsed ? Vec2d(0.5, 0.5) : t);
    for (int k = 0; k < 3; ++k) s.corner_vertex.push_back(a + k), s.corner_uv.push_back(a + k);
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  };
  for (int i = 0; i < 50; ++i) tri(2.0 * i, 1, true);
  for (int k = 1; k <= 5; ++k) tri(200.0 + 2 * k, k, false);
  Warnings w;
  const UVQuality q = measure_uv_quality(build_mesh(std::move(s), w));
  EXPECT_EQ(q.zero_area_faces, 50u);
  EXPECT_NEAR(q.l2_stretch_median, std::sqrt(11.0) / 3, 1e-12);
  EXPECT_NEAR(q.l2_stretch_p95, std::sqrt(11.0), 1e-12);
}

// The angle change of each corner does not depend on the sizes: the scalene case above with its triangle and its UVs
// each 1e-60 or 1e+60 times the size (a 3-D side's and a UV side's products are multiplied together) gives the same
// angle distortion.
TEST(UVQuality, AngleDistortionDoesNotDependOnScale) {
  auto measure = [](double scale3, double scale_uv) {
    MeshSoup s;
    s.file = "triangle";
    s.positions = {Vec3d(0, 0, 0), scale3 * Vec3d(1, 0, 0), scale3 * Vec3d(0.3, 0.8, 0)};
    s.uv_pool = {scale_uv * Vec2d(0.1, 0.1), scale_uv * Vec2d(0.7, 0.1), scale_uv * Vec2d(0.5, 0.8)};
    s.corner_vertex = {0, 1, 2};
    s.corner_uv = {0, 1, 2};
    s.face_offsets = {0, 3};
    Warnings w;
    return measure_uv_quality(build_mesh(std::move(s), w)).mean_angle_distortion_deg;
  };
  const double unit = measure(1, 1);
  ASSERT_GT(unit, 1);  // (degrees: the case changes every angle)
  for (double s3 : {1e-60, 1.0, 1e60})
    for (double suv : {1e-60, 1.0, 1e60}) EXPECT_NEAR(measure(s3, suv), unit, 1e-9 * unit) << s3 << " " << suv;
}

}  // namespace
}  // namespace texmap
