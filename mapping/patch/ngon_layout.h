// Where an n-gon's domain goes in its unit tile. Bfr parameterizes an n-gon (Catmull-Clark or bilinear) as n quad
// sub-faces, each in its own disjoint square of the (s, t) plane, so (s, t) is discontinuous across the sub-faces'
// shared edges. The layout makes it continuous: the tile holds the regular n-gon inscribed in [0,1]^2, cut into n
// kites (corner k, midpoint of edge k, centre, midpoint of edge k-1), and sub-face k's normalized coordinates (a, b)
// map bilinearly onto kite k (a toward edge k's midpoint, b toward edge k-1's, Bfr's and Ptex's convention), so the
// shared edges of neighbouring sub-faces land on the same segments. Quads and triangles map identically.
#pragma once

#include "mapping/patch/patch_set.h"

#include <vector>

namespace texmap {

class NGonLayout {
 public:
  NGonLayout(PatchScheme scheme, int face_size);
  bool identity() const { return !subfaces_; }
  // Domain (s, t) -> layout point in [0,1]^2, with the derivatives d/ds and d/dt.
  Vec2d to_layout(const double st[2], Vec2d* d_ds = nullptr, Vec2d* d_dt = nullptr) const;
  // Layout point -> domain (s, t) (the inverse, by the kite that contains the point).
  void to_domain(const Vec2d& x, double st[2]) const;
  // Domain coordinates of normalized coordinates ab of sub-face k (n-gons only).
  void subface_point(int k, const double ab[2], double st[2]) const;

 private:
  PatchScheme scheme_;
  int n_;
  bool subfaces_ = false;
  std::vector<Vec2d> V_, M_;  // corners and edge midpoints of the regular n-gon
  Vec2d C_{0.5, 0.5};
  double theta0_ = 0;
  Vec2d kite(int k, double a, double b, Vec2d* da, Vec2d* db) const;
};

}  // namespace texmap
