// The numeric building blocks against exact values: products that cancel, and angles too small or too close to pi
// for acos.
#include "mapping/project/surfaces/surface.h"
#include "mesh/numeric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace texmap {
namespace {

TEST(Numeric, DifferenceOfProductsKeepsWhatCancels) {
  // (1 + 2^-27)^2 - (1 + 2^-26) = 2^-54 exactly; the plain formula rounds the square to 1 + 2^-26 and gives 0.
  const double a = 1 + std::ldexp(1.0, -27), d = 1 + std::ldexp(1.0, -26);
  const volatile double plain = a * a - 1.0 * d;
  EXPECT_EQ(plain, 0.0);
  EXPECT_EQ(difference_of_products(a, a, 1.0, d), std::ldexp(1.0, -54));
  // A grazing line: t^2 - 2 (1 + 2^-27) t + (1 + 2^-26) = 0 has the roots 1 and 1 + 2^-26, not one double root.
  const Roots t = solve_quadratic(1, -a, d);
  ASSERT_EQ(t.n, 2);
  EXPECT_EQ(t.t[0], 1.0);
  EXPECT_EQ(t.t[1], d);
}

TEST(Numeric, AnglesTinyAndNearlyOpposite) {
  for (double x : {1e-12, 1e-9, 1e-6, 0.3, 1.5}) {
    const Vec3d a(1, 0, 0), b(std::cos(x), std::sin(x), 0);
    EXPECT_NEAR(angle_between(a, b), x, 1e-15 * std::max(1.0, x / 1e-3)) << x;
    EXPECT_NEAR(angle_between(a, -b), M_PI - x, 4e-16 * M_PI) << x;
    EXPECT_NEAR(angle_between(3 * a, 0.5 * b), x, 1e-15 * std::max(1.0, x / 1e-3)) << x;  // any lengths
  }
  // acos of the dot product cannot tell 1e-9 from 0.
  EXPECT_EQ(std::acos(std::clamp(dot(Vec3d(1, 0, 0), Vec3d(std::cos(1e-9), std::sin(1e-9), 0)), -1.0, 1.0)), 0.0);
  EXPECT_EQ(angle_between(Vec3d(0, 0, 0), Vec3d(1, 0, 0)), 0.0);
}

// hypot_fast against sqrt(x^2 + y^2) taken in long double (x87 extended: 64-bit mantissa, squares of 1e300 in range):
// within 1.5 ulp of the double result (the plain formula's three roundings; glibc's hypot stays within 0.75) at every
// magnitude, with the plain formula's range (2^-500..2^500) and the library's beyond it (squares that overflow or fall
// into subnormals), infinities and NaN.
TEST(Numeric, HypotFastWithinOneAndAHalfUlpAtEveryMagnitude) {
  static_assert(sizeof(long double) > sizeof(double), "needs an extended long double as the reference");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(0.5, 1.0);
  std::uniform_int_distribution<int> ex(-1070, 1020), spread(-60, 60);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const int e = ex(rng);
    const double x = std::ldexp(mant(rng), e) * (i & 1 ? -1 : 1), y = std::ldexp(mant(rng), e + spread(rng)) * (i & 2 ? -1 : 1);
    const long double lx = x, ly = y;
    const long double ref = std::sqrt(lx * lx + ly * ly);
    const double got = hypot_fast(x, y);
    if (!std::isfinite(static_cast<double>(ref))) continue;  // the true value past DBL_MAX
    const double ulp = std::nextafter(static_cast<double>(ref), INFINITY) - static_cast<double>(ref);
    worst = std::max(worst, static_cast<double>(std::abs(static_cast<long double>(got) - ref) / ulp));
  }
  EXPECT_LE(worst, 1.5);
  EXPECT_GT(worst, 0.5);  // (the reference is finer than a double: not merely the same formula)
  EXPECT_EQ(hypot_fast(3, 4), 5.0);
  EXPECT_EQ(hypot_fast(3e300, 4e300), 5e300);      // the plain squares overflow
  EXPECT_EQ(hypot_fast(3e-310, 4e-310), 5e-310);   // the plain squares vanish
  EXPECT_EQ(hypot_fast(-INFINITY, NAN), INFINITY);  // as hypot
  EXPECT_TRUE(std::isnan(hypot_fast(NAN, 1)));
  EXPECT_EQ(hypot_fast(0, -0.0), 0.0);
}

}  // namespace
}  // namespace texmap
