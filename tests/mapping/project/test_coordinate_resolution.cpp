// coordinate_resolution: the grid the input's numbers lie on, read from their shortest decimals (and float32 data
// from float's ulp). Checked on points whose grids are known by construction, and for the same bits on any number of
// threads (it runs as a parallel reduction).
#include "mapping/project/fit_surface.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>
#include <vector>

namespace texmap {
namespace {

PolyMesh points(const std::vector<Vec3d>& P) {
  PolyMesh om;
  for (const Vec3d& p : P) om.add_vertex(p);
  return om;
}

TEST(CoordinateResolution, SixDecimalsGiveOneMillionth) {
  // 1.234567 has 6 decimals; 0.5 and 3 lie on coarser grids; zeros are ignored.
  EXPECT_DOUBLE_EQ(coordinate_resolution(points({{1.234567, 0.5, 3}, {0, 0, 0}, {2.25, -7, 0.5}})), 1e-6);
}

TEST(CoordinateResolution, ExponentFormsCountTheirExponent) {
  // 1.5e-07 is written "1.5e-07": one decimal of 1e-7, a grid of 1e-8.
  EXPECT_DOUBLE_EQ(coordinate_resolution(points({{1.5e-7, 0.25, 1}})), 1e-8);
  // 1.5e+20 ("1.5e+20"): a grid of 1e19, far above its double ulp (16384).
  EXPECT_DOUBLE_EQ(coordinate_resolution(points({{1.5e20, 2.5e20, 0}})), 1e19);
}

TEST(CoordinateResolution, FullDoublesResolveToTheirUlp) {
  // Random doubles in [1, 2) need 16-17 digits: their grid is below the ulp, so the ulp (2^-52 for [1, 2)) wins.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(1, 2);
  std::vector<Vec3d> P;
  for (int i = 0; i < 1000; ++i) P.emplace_back(u(rng), u(rng), u(rng));
  EXPECT_DOUBLE_EQ(coordinate_resolution(points(P)), std::ldexp(1.0, -52));
}

TEST(CoordinateResolution, Float32DataResolveToFloatUlp) {
  // Every coordinate a float: the largest float ulp below |x| (for 3.0f: 2^-22, the step of floats in [2, 4)).
  std::vector<Vec3d> P = {{double(0.1f), double(1.7f), double(3.0f)}, {double(-2.5f), double(0.3f), double(1.1f)}};
  EXPECT_DOUBLE_EQ(coordinate_resolution(points(P)), std::ldexp(1.0, -22));
}

TEST(CoordinateResolution, SameBitsOnOneThreadAndOnAll) {
  // Enough vertices to sample with a stride (n / 65536) and to split into many parallel blocks.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> k(-999999, 999999);
  std::vector<Vec3d> P;
  // (k / 10^d: the double nearest a d-decimal number, whose shortest decimal is that number)
  for (int i = 0; i < 300000; ++i) P.emplace_back(k(rng) / 1e4, k(rng) / 1e3, i % 1000 == 0 ? (k(rng) + 2e6) / 1e5 : 1.0);
  const PolyMesh om = points(P);
  const double all = coordinate_resolution(om);
  double one;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = coordinate_resolution(om);
  }
  EXPECT_EQ(all, one);
  // The finest grid among the sampled coordinates (every 4th vertex): the third coordinate's five decimals, carried by
  // every 1000th vertex.
  EXPECT_DOUBLE_EQ(all, 1e-5);
}

}  // namespace
}  // namespace texmap
