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

}  // namespace
}  // namespace texmap
