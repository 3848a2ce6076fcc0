// Small numeric building blocks where the obvious formula loses accuracy (after pbrt-v4's util/math.h).
#pragma once

#include "mesh/mesh.h"

#include <algorithm>
#include <cmath>

namespace texmap {

// a * b - c * d with one rounding of each product recovered by FMA (Kahan's algorithm): correct to about 1.5 ulp
// even when the two products nearly cancel (a discriminant B^2 - AC at a double root).
inline double difference_of_products(double a, double b, double c, double d) {
  const double cd = c * d;
  const double err = std::fma(-c, d, cd);  // cd - c*d exactly
  const double dop = std::fma(a, b, -cd);
  return dop + err;
}

// The angle between unit vectors a and b, in radians, accurate for tiny and for nearly opposite angles: twice the
// arcsine of half the chord (acos of a clamped dot product cannot resolve angles below about 1e-8).
inline double angle_between_unit(const Vec3d& a, const Vec3d& b) {
  if (dot(a, b) < 0) return M_PI - 2 * std::asin(std::min(1.0, (a + b).norm() / 2));
  return 2 * std::asin(std::min(1.0, (b - a).norm() / 2));
}

// The same for any non-zero vectors (normalized first); 0 when either is zero.
inline double angle_between(const Vec3d& a, const Vec3d& b) {
  const double la = a.norm(), lb = b.norm();
  if (!(la > 0) || !(lb > 0)) return 0;
  return angle_between_unit(a / la, b / lb);
}

// sqrt(x^2 + y^2), without libm's hypot call where it needs none (about 20 ns a call here; a sphere's S-mapping makes
// two for every point): the plain formula while the larger magnitude lies in 2^-500..2^500, where no square
// overflows and a square that underflows is below the other's last bit; hypot itself outside that range, and for
// infinities and NaN. The formula's three roundings stay within 1.5 ulp (1.15 measured by the test against long
// double, where glibc's hypot gives 0.75): a relative 3e-16 on a radius or an angle's sine.
inline double hypot_fast(double x, double y) {
  const double m = std::max(std::abs(x), std::abs(y));
  if (m < 0x1p500 && m > 0x1p-500) return std::sqrt(x * x + y * y);
  return std::hypot(x, y);
}

}  // namespace texmap
