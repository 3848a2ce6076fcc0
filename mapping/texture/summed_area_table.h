// Summed-area table (seed: T'(u, v) = integral of T over [0,u] x [0,v]; a rectangle's integral is
// T'(ur,vt) - T'(ul,vt) - T'(ur,vb) + T'(ul,vb)), in double so that box sums keep their precision on a 16k x 16k
// map (2.7e8 texels of magnitude 1 sum to 2.7e8; double keeps such differences to ~1e-8). 8 bytes per texel
// and channel.
//
// box_integral() integrates the *bilinear* reconstruction of the map (texel centres at i + 0.5) exactly over any
// rectangle, across the wrap seam and past the edges as the wrap mode says: in each axis the integral of a piecewise
// linear function is a weighted sum of texels, weight 1 over a run of whole texels and a few partial weights at each
// end, and runs of weight 1 are rectangle sums read from the table.
#pragma once

#include "image.h"
#include "wrap.h"

#include <vector>

namespace texmap {

class SummedAreaTable {
 public:
  SummedAreaTable() = default;
  explicit SummedAreaTable(const Image& img);

  // Sum of texels [x0, x1) x [y0, y1) (integer indices, any range: wrapped per mode) for every channel.
  void rect_sum(long x0, long x1, long y0, long y1, WrapMode wrap, double* out) const;
  // Integral of the bilinear reconstruction over [a, b] x [c, d] in texel coordinates (texel i spans [i, i+1]).
  void box_integral(double a, double b, double c, double d, WrapMode wrap, double* out) const;

  int width() const { return w_; }
  int height() const { return h_; }
  int channels() const { return ch_; }

 private:
  double S(long i, long j, int c) const { return table_[(static_cast<size_t>(j) * (w_ + 1) + i) * ch_ + c]; }
  int w_ = 0, h_ = 0, ch_ = 0;
  std::vector<double> table_;  // (w+1) x (h+1) prefix sums, S(i, j) = sum over x < i, y < j
};

}  // namespace texmap
