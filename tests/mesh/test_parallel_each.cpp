// The parallel helpers (parallel_each.h) against the serial loops they replace, on one thread and on all; and
// BulkVector's contract (resize keeps what was there; values given explicitly are set).
#include "mesh/bulk_vector.h"
#include "mesh/parallel_each.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <random>
#include <vector>

namespace texmap {
namespace {

std::vector<Vec3d> random_points(size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1e3);
  std::vector<Vec3d> P(n);
  for (auto& p : P) p = Vec3d(g(rng), g(rng), g(rng));
  return P;
}

TEST(ParallelEach, BoundsEqualTheSerialLoop) {
  const std::vector<Vec3d> P = random_points(200001, 1);
  Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const Vec3d& p : P) lo.minimize(p), hi.maximize(p);
  for (int threads : {1, 2, 8}) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    const auto [plo, phi] = parallel_bounds(P.size(), [&](size_t i) { return P[i]; }, 1000);
    EXPECT_EQ(plo, lo) << threads;
    EXPECT_EQ(phi, hi) << threads;
  }
  const auto [elo, ehi] = parallel_bounds(0, [&](size_t i) { return P[i]; });
  EXPECT_TRUE(std::isinf(elo[0]) && elo[0] > 0 && std::isinf(ehi[0]) && ehi[0] < 0);
}

TEST(ParallelEach, MaxEqualsTheSerialLoop) {
  const std::vector<Vec3d> P = random_points(100003, 2);
  double m = 0;
  for (const Vec3d& p : P) m = std::max(m, p.norm());
  EXPECT_EQ(parallel_max(P.size(), [&](size_t i) { return P[i].norm(); }, 0.0, 777), m);
  EXPECT_EQ(parallel_max(P.size(), [&](size_t i) { return -P[i].norm(); }, -1.0), -1.0);  // the floor when all are below
}

TEST(ParallelEach, AnyFindsASingleElementAnywhere) {
  const size_t n = 100000;
  for (size_t at : {size_t(0), size_t(4095), size_t(50000), n - 1}) EXPECT_TRUE(parallel_any(n, [&](size_t i) { return i == at; }, 512)) << at;
  EXPECT_FALSE(parallel_any(n, [&](size_t i) { return i == n; }));
  EXPECT_FALSE(parallel_any(0, [](size_t) { return true; }));
}

TEST(ParallelEach, SumIsTheBlockwiseSerialSumOnAnyThreadCount) {
  const std::vector<Vec3d> P = random_points(250007, 3);
  const size_t grain = 1000;
  // The same blocks summed on one thread, by hand: the helper must give exactly these bits whatever the threads.
  double blockwise = 0;
  for (size_t b = 0; b * grain < P.size(); ++b) {
    double s = 0;
    for (size_t i = b * grain; i < std::min(P.size(), (b + 1) * grain); ++i) s += P[i].norm();
    blockwise += s;
  }
  long double exact = 0;
  for (const Vec3d& p : P) exact += p.norm();
  for (int threads : {1, 2, 8}) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    const double s = parallel_sum(P.size(), [&](size_t i) { return P[i].norm(); }, grain);
    EXPECT_EQ(s, blockwise) << threads;
    EXPECT_NEAR(s, static_cast<double>(exact), 1e-12 * static_cast<double>(exact)) << threads;
  }
  EXPECT_EQ(parallel_sum(0, [](size_t) { return 1.0; }), 0.0);
  EXPECT_EQ(parallel_sum(5, [](size_t i) { return static_cast<double>(i); }, 2), 10.0);
}

TEST(ParallelEach, EachVisitsEveryIndexOnce) {
  std::vector<int> hits(123457, 0);
  parallel_each(hits.size(), [&](size_t i) { ++hits[i]; }, 100);
  for (size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i], 1) << i;
}

TEST(BulkVector, ResizeKeepsElementsAndExplicitValuesAreSet) {
  BulkVector<int> v = {1, 2, 3};
  v.resize(1000);  // grows without a pass over the new elements (their values are unspecified)
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[2], 3);
  v.assign(10, -1);  // an explicit value is still written
  for (int x : v) EXPECT_EQ(x, -1);
  BulkVector<int64_t> w(5, 7);
  EXPECT_EQ(w, (BulkVector<int64_t>{7, 7, 7, 7, 7}));
  w.push_back(8);
  EXPECT_EQ(w.back(), 8);
}

}  // namespace
}  // namespace texmap
