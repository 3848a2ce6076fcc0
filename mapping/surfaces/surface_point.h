// What an S-mapping returns for a point on its surface.
#pragma once

#include "mesh/numeric.h"

namespace texmap {

struct SurfaceUV {
  double u = 0, v = 0;
  double theta = 0;           // the angle u is made from (periodic surfaces), in [t0, t0 + 2pi)
  bool theta_defined = true;  // false at a pole or on the axis: u is then taken from the face's other corners
  bool v_defined = true;      // false only at a sphere's centre (no direction at all)
};

// Rounding noise of a fitted surface's inputs, set by fit_surface from the mesh: below these, a distance from the
// axis or a direction's component is indistinguishable from zero.
struct NoiseLevel {
  double position = 0;   // absolute, object units: rounding of local coordinates p - c
  double direction = 0;  // relative, for unit normals computed from rounded positions (position / mean edge length)
};

// Roots of A t^2 + 2 B t + C = 0 without cancellation (Numerical Recipes' q form); returns how many (0..2),
// in ascending order.
inline int solve_quadratic(double A, double B, double C, double t[2]) {
  if (A == 0) return 0;
  const double disc = difference_of_products(B, B, A, C);  // exact-ish at a double root (a grazing line)
  if (disc < 0) return 0;
  const double sq = __builtin_sqrt(disc);
  const double q = -(B + (B >= 0 ? sq : -sq));
  if (q == 0) {
    t[0] = t[1] = 0;
    return 1;
  }
  double t0 = q / A, t1 = C / q;
  if (t0 > t1) {
    const double tmp = t0;
    t0 = t1;
    t1 = tmp;
  }
  t[0] = t0, t[1] = t1;
  return 2;
}

}  // namespace texmap
