// What every intermediate surface shares: the values its S-mapping returns, the per-face context it receives, the
// roots of a line against it, its noise level, and the fields it reports. A surface is one value type (one header in
// this folder) with:
//   static constexpr const char* name;            the --onto name
//   static constexpr unsigned accepts;             the ProjectOptions it reads (Pin bits), for usage errors
//   static constexpr bool poles_on_axis;           u is undefined on the frame's axis (faces around it are split)
//   static constexpr bool face_dependent;          points are mapped with their face's context (the box's side)
//   static constexpr bool has_charts;              corners may land across a UV seam (a mesh target): face_side(), seam_tolerance()
//   double u_period() const, v_period() const;     the period of u and v in UV units (0: not periodic)
//   static S fit(const FitInput&, const ProjectOptions&);
//   FaceContext face_context(const Vec3d& dir) const;  per face, from its normal (or centroid ray) in local coords
//   Roots intersect(o, d, FaceContext, par_tol, ahead_only) const;   line o + t d, local coordinates
//   bool foot(l, FaceContext, SurfacePoint&) const;                 along the surface's own normal
//   SurfaceUV map(const SurfacePoint&, FaceContext) const;          (u, v) and their gradients
//   std::vector<SurfaceField> fields() const;                       for the report
#pragma once

#include "mesh/numeric.h"

#include <string>
#include <vector>

namespace texmap {

// A point on the surface in the surface's local coordinates, with the element it lies on when the surface has
// elements (a mesh target's triangle; -1 otherwise).
struct SurfacePoint {
  Vec3d q{0, 0, 0};
  int element = -1;
  SurfacePoint() = default;
  SurfacePoint(const Vec3d& point, int elem = -1) : q(point), element(elem) {}  // NOLINT: a point is a surface point
};

struct SurfaceUV {
  double u = 0, v = 0;
  bool u_defined = true;  // false at a pole or on the axis: u is then taken from the face's other corners
  bool v_defined = true;  // false where v has no value (a sphere's centre, a torus's core circle)
  Vec3d du{0, 0, 0}, dv{0, 0, 0};  // gradients of u and v with respect to the local point (zero where undefined)
  double beyond = 0;               // mesh targets: how far the point lies beyond that triangle (across a seam)
};

// What a surface needs to know about the face a point belongs to: the box's side (0..5); for a mesh target whose
// seam the face crosses, the triangle whose UV-continuous neighbourhood (within `reach` of `center`) the face is
// evaluated in (anchor -1: every point in its own triangle).
struct FaceContext {
  int side = 0;
  int anchor = -1;
  Vec3d center{0, 0, 0};
  double reach = 0;
};

// Intersections of a line with the surface, ascending in t, with the element each lies on (-1 for analytic surfaces).
struct Roots {
  int n = 0;
  double t[4] = {0, 0, 0, 0};
  int element[4] = {-1, -1, -1, -1};
  void add(double tt, int e = -1) {
    if (n < 4) t[n] = tt, element[n] = e, ++n;
  }
};

// Rounding noise of a fitted surface's inputs, set by fit_surface from the mesh: below these, a distance from the
// axis or a direction's component is indistinguishable from zero.
struct NoiseLevel {
  double position = 0;   // absolute, object units: rounding of local coordinates p - c
  double direction = 0;  // relative, for unit normals computed from rounded positions (position / mean edge length)
};

// The options a surface reads, for "--x applies to --onto ..." errors.
enum Pin : unsigned { PinRadius = 1, PinHeight = 2, PinBounds = 4, PinTheta = 8, PinPhi = 16, PinTube = 32, PinTarget = 64 };

// One reported value of a fitted surface: a report key, its numbers (or a text), and the ProjectOptions field that
// pins it ("ProjectOptions::radius"; nullptr for values no option sets), which the command line prints as its flag
// with the values joined by `sep`, so a fitted value can be pinned by copying the line.
struct SurfaceField {
  std::string key;
  std::vector<double> values;
  const char* option = nullptr;
  char sep = ',';
  std::string text;
  SurfaceField(std::string k, std::vector<double> v, const char* f = nullptr, char s = ',', std::string t = {})
      : key(std::move(k)), values(std::move(v)), option(f), sep(s), text(std::move(t)) {}
};

// Roots of A t^2 + 2 B t + C = 0 without cancellation (Numerical Recipes' q form), in ascending order.
inline Roots solve_quadratic(double A, double B, double C) {
  Roots r;
  if (A == 0) return r;
  const double disc = difference_of_products(B, B, A, C);  // exact-ish at a double root (a grazing line)
  if (disc < 0) return r;
  const double sq = std::sqrt(disc);
  const double q = -(B + (B >= 0 ? sq : -sq));
  if (q == 0) {
    r.add(0);
    return r;
  }
  const double t0 = q / A, t1 = C / q;
  r.add(std::min(t0, t1));
  r.add(std::max(t0, t1));
  return r;
}

// The angle of (x, y) in [0, 2pi), with its gradient (-y, x) / rho^2.
inline double angle_2pi(double x, double y) {
  double th = std::atan2(y, x);
  if (th < 0) th += 2 * M_PI;
  if (th >= 2 * M_PI) th -= 2 * M_PI;  // atan2 of -0 and rounding
  return th;
}

}  // namespace texmap
