#include "ngon_layout.h"

#include "mapping/patch/bfr_types.h"

#include <algorithm>
#include <cmath>

namespace texmap {

namespace Bfr = OpenSubdiv::Bfr;


NGonLayout::NGonLayout(PatchScheme scheme, int face_size) : scheme_(scheme), n_(face_size) {
  subfaces_ = parameterization(scheme, face_size).HasSubFaces();
  if (!subfaces_) return;
  // Corner 0 at the lower left, corners counter-clockwise (the face's winding), inscribed in the unit square.
  theta0_ = -M_PI / 2 - M_PI / n_;
  for (int k = 0; k < n_; ++k) {
    const double a = theta0_ + 2 * M_PI * k / n_;
    V_.emplace_back(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a));
  }
  for (int k = 0; k < n_; ++k) M_.push_back(0.5 * (V_[k] + V_[(k + 1) % n_]));
}

Vec2d NGonLayout::kite(int k, double a, double b, Vec2d* da, Vec2d* db) const {
  const Vec2d& p0 = V_[k];
  const Vec2d& p1 = M_[k];
  const Vec2d& p3 = M_[(k + n_ - 1) % n_];
  const Vec2d e = p1 - p0, f = p3 - p0, g = p0 - p1 + C_ - p3;
  if (da) *da = e + b * g;
  if (db) *db = f + a * g;
  return p0 + a * e + b * f + (a * b) * g;
}

Vec2d NGonLayout::to_layout(const double st[2], Vec2d* d_ds, Vec2d* d_dt) const {
  if (!subfaces_) {
    if (d_ds) *d_ds = Vec2d(1, 0);
    if (d_dt) *d_dt = Vec2d(0, 1);
    return Vec2d(st[0], st[1]);
  }
  const Bfr::Parameterization p = parameterization(scheme_, n_);
  double ab[2];
  const int k = p.ConvertCoordToNormalizedSubFace(st, ab);
  // Normalized sub-face coordinates are an affine image of (s, t): their scale from two points of the sub-face.
  const double o[2] = {0, 0}, one[2] = {1, 1};
  double q0[2], q1[2];
  p.ConvertNormalizedSubFaceToCoord(k, o, q0);
  p.ConvertNormalizedSubFaceToCoord(k, one, q1);
  const double sa = 1 / (q1[0] - q0[0]), sb = 1 / (q1[1] - q0[1]);
  Vec2d da, db;
  const Vec2d x = kite(k, ab[0], ab[1], &da, &db);
  if (d_ds) *d_ds = sa * da;
  if (d_dt) *d_dt = sb * db;
  return x;
}

void NGonLayout::to_domain(const Vec2d& x, double st[2]) const {
  if (!subfaces_) {
    st[0] = x[0], st[1] = x[1];
    return;
  }
  // Kite k spans the angles from edge k-1's midpoint to edge k's, around corner k.
  const double phi = std::atan2(x[1] - C_[1], x[0] - C_[0]);
  const double step = 2 * M_PI / n_;
  int k = static_cast<int>(std::lround((phi - theta0_) / step)) % n_;
  if (k < 0) k += n_;
  // Newton on the bilinear kite map (convex: converges from its centre in a few steps).
  double a = 0.5, b = 0.5;
  for (int it = 0; it < 20; ++it) {
    Vec2d da, db;
    const Vec2d r = kite(k, a, b, &da, &db) - x;
    const double det = da[0] * db[1] - db[0] * da[1];
    if (det == 0) break;
    const double step_a = (r[0] * db[1] - db[0] * r[1]) / det, step_b = (da[0] * r[1] - r[0] * da[1]) / det;
    a -= step_a, b -= step_b;
    if (std::abs(step_a) + std::abs(step_b) < 1e-15) break;
  }
  a = std::min(1.0, std::max(0.0, a));
  b = std::min(1.0, std::max(0.0, b));
  const double ab[2] = {a, b};
  parameterization(scheme_, n_).ConvertNormalizedSubFaceToCoord(k, ab, st);
}

void NGonLayout::subface_point(int k, const double ab[2], double st[2]) const {
  parameterization(scheme_, n_).ConvertNormalizedSubFaceToCoord(k, ab, st);
}

}  // namespace texmap
