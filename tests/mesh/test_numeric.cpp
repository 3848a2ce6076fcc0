// The numeric building blocks against exact values: products that cancel, and angles too small or too close to pi
// for acos.
#include "mapping/project/surfaces/surface.h"
#include "mesh/numeric.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace texmap
