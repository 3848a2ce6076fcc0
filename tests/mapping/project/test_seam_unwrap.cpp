// The seam unwrap's integer rounding against the C library's (bit for bit, signed zeros and ties included), and the
// unwrap itself on faces whose answer is known: a face across the seam, one around a pole, one off in another period.
#include "mapping/project/seam_unwrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace texmap {
namespace {

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(SeamUnwrap, NearestIntegerIsNearbyintBitForBit) {
  std::vector<double> xs = {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994, -0.49999999999999994,
                            1e-310, -1e-310, 4503599627370495.5, 2251799813685247.5, 2251799813685248.0, -2251799813685249.0,
                            9007199254740993.0, 1e300, -1e300, std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> small(-4, 4);
  for (int i = 0; i < 200000; ++i) {
    xs.push_back(small(rng));
    xs.push_back(std::ldexp(small(rng), static_cast<int>(rng() % 120) - 60));
    xs.push_back(std::ldexp(std::floor(small(rng) * 1e6) + 0.5, -static_cast<int>(rng() % 3)));  // ties and quarters
    uint64_t bits = rng();
    double any;
    std::memcpy(&any, &bits, sizeof any);
    xs.push_back(any);
  }
  for (double x : xs) {
    ASSERT_TRUE(same_bits(nearest_integer(x), std::nearbyint(x))) << x;
    ASSERT_TRUE(same_bits(floor_integer(x), std::floor(x))) << x;
  }
}

TEST(SeamUnwrap, FaceAcrossTheSeamComesTogether) {
  // u = 0.95, 0.02, 0.98 on a period of 1: one face across the seam; the corners move to within half a turn of the
  // first, and the face's mean into [0, 1).
  double x[3] = {0.95, 0.02, 0.98};
  const char defined[3] = {1, 1, 1};
  const UnwrapResult r = unwrap_periodic(x, defined, nullptr, 3, 1.0);
  EXPECT_TRUE(r.moved);
  EXPECT_DOUBLE_EQ(x[0], 0.95);
  EXPECT_DOUBLE_EQ(x[1], 1.02);
  EXPECT_DOUBLE_EQ(x[2], 0.98);
  EXPECT_DOUBLE_EQ(r.mean, (0.95 + 1.02 + 0.98) / 3);
}

TEST(SeamUnwrap, PoleGetsTheMeanAndAFaceInAnotherPeriodMovesBack) {
  double x[3] = {0.25, 0.0, 0.35};
  const char defined[3] = {1, 0, 1};  // the second corner is a pole: no u of its own
  const UnwrapResult r = unwrap_periodic(x, defined, nullptr, 3, 1.0);
  EXPECT_FALSE(r.moved);
  EXPECT_EQ(r.undefined, 1);
  EXPECT_DOUBLE_EQ(x[1], 0.3);
  double y[3] = {2.1, 2.2, 2.3};  // two whole turns off: moved back by exactly 2
  const char all[3] = {1, 1, 1};
  const UnwrapResult s = unwrap_periodic(y, all, nullptr, 3, 1.0);
  EXPECT_TRUE(s.moved);
  EXPECT_DOUBLE_EQ(y[0], 2.1 - 2);
  EXPECT_DOUBLE_EQ(y[2], 2.3 - 2);
}

TEST(SeamUnwrap, WholeTurnSkipsTheDivisionWithTheSameBits) {
  // A period of 1 takes the branch without division; a period of 2 (or 4) the general one. Scaling values and period
  // by a power of two is exact, so each face must come out as exactly the scaled result of the other: the two branches
  // held to each other on random faces, across the seam and in other periods, with undefined and skipped corners.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> turn(-3, 3);
  int moved = 0;
  for (int i = 0; i < 100000; ++i) {
    const size_t n = 3 + rng() % 4;
    double a[6], b[6], c[6];
    char defined[6], skip[6];
    for (size_t k = 0; k < n; ++k) {
      a[k] = turn(rng);
      b[k] = 2 * a[k];
      c[k] = 4 * a[k];
      defined[k] = rng() % 8 != 0;
      skip[k] = rng() % 16 == 0;
    }
    const UnwrapResult ra = unwrap_periodic(a, defined, skip, n, 1.0);
    const UnwrapResult rb = unwrap_periodic(b, defined, skip, n, 2.0);
    const UnwrapResult rc = unwrap_periodic(c, defined, skip, n, 4.0);
    ASSERT_EQ(ra.moved, rb.moved);
    ASSERT_EQ(ra.moved, rc.moved);
    ASSERT_EQ(ra.undefined, rb.undefined);
    ASSERT_TRUE(same_bits(2 * ra.mean, rb.mean)) << ra.mean << " " << rb.mean;
    ASSERT_TRUE(same_bits(4 * ra.mean, rc.mean)) << ra.mean << " " << rc.mean;
    for (size_t k = 0; k < n; ++k) {
      ASSERT_TRUE(same_bits(2 * a[k], b[k])) << i << " corner " << k << ": " << a[k] << " " << b[k];
      ASSERT_TRUE(same_bits(4 * a[k], c[k])) << i << " corner " << k << ": " << a[k] << " " << c[k];
    }
    moved += ra.moved;
  }
  EXPECT_GT(moved, 50000);  // most random faces span the seam or lie in another period: both paths exercised
}

}  // namespace
}  // namespace texmap
