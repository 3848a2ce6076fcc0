#include "summed_area_table.h"

#include <algorithm>
#include <cmath>

namespace texmap {
namespace {

// The prefix sum along one axis at any integer index, extended as the wrap mode extends the texels, written as a
// combination of at most three in-range prefix values P(k), k in [0, n].
struct Prefix {
  int terms = 0;
  long k[3];
  double w[3];
  void add(long kk, double ww) { k[terms] = kk, w[terms] = ww, ++terms; }
};

Prefix extended_prefix(long i, long n, Wrap m) {
  Prefix p;
  if (i >= 0 && i <= n) {
    p.add(i, 1);
    return p;
  }
  switch (m) {
    case Wrap::Periodic: {
      long q = i / n, r = i % n;
      if (r < 0) r += n, --q;
      p.add(n, static_cast<double>(q));
      p.add(r, 1);
      break;
    }
    case Wrap::Clamp:
      if (i > n) {
        p.add(n, 1.0 + (i - n));  // P(n) + (i - n) (P(n) - P(n - 1))
        p.add(n - 1, -static_cast<double>(i - n));
      } else {
        p.add(1, static_cast<double>(i));  // i * f(0) = i * P(1)
      }
      break;
    case Wrap::Mirror: {
      long q = i / (2 * n), r = i % (2 * n);
      if (r < 0) r += 2 * n, --q;
      if (r <= n) {
        p.add(n, 2.0 * q);
        p.add(r, 1);
      } else {
        p.add(n, 2.0 * q + 2);
        p.add(2 * n - r, -1);
      }
      break;
    }
    case Wrap::Black: p.add(std::clamp(i, 0L, n), 1); break;
  }
  return p;
}

// Weights of the integral of a piecewise-linear interpolant through values at texel centres i + 0.5, over [a, b]:
// weight 1 on texels [run0, run1) plus a few extra (index, weight) pairs.
struct AxisWeights {
  long run0 = 0, run1 = 0;
  int extras = 0;
  long idx[6];
  double w[6];
  void add(long i, double ww) {
    for (int k = 0; k < extras; ++k)
      if (idx[k] == i) {
        w[k] += ww;
        return;
      }
    idx[extras] = i, w[extras] = ww, ++extras;
  }
};

AxisWeights axis_weights(double a, double b) {
  AxisWeights aw;
  const double A = a - 0.5, B = b - 0.5;  // centres at integers
  const long i0 = static_cast<long>(std::floor(A)), i1 = static_cast<long>(std::floor(B));
  const double tA = A - i0, tB = B - i1;
  if (i0 == i1) {
    // Both ends inside one segment [i0, i0 + 1]: f(t) = f_i0 (1 - t) + f_i0+1 t.
    aw.add(i0, (tB - tA) - 0.5 * (tB * tB - tA * tA));
    aw.add(i0 + 1, 0.5 * (tB * tB - tA * tA));
    return aw;
  }
  // First partial segment [A, i0 + 1], whole segments i0+1 .. i1-1 (trapezoids), last partial [i1, B].
  aw.add(i0, 0.5 * (1 - tA) * (1 - tA));
  aw.add(i0 + 1, 0.5 * (1 - tA * tA));
  aw.run0 = i0 + 1;
  aw.run1 = i1 + 1;  // texels i0+1 .. i1 at weight 1 ...
  aw.add(i0 + 1, -0.5);  // ... less a half at both ends of the run of trapezoids
  aw.add(i1, -0.5);
  aw.add(i1, tB - 0.5 * tB * tB);
  aw.add(i1 + 1, 0.5 * tB * tB);
  return aw;
}

}  // namespace

SummedAreaTable::SummedAreaTable(const Image& img) : w_(img.width), h_(img.height), ch_(img.channels) {
  table_.assign(static_cast<size_t>(w_ + 1) * (h_ + 1) * ch_, 0.0);
  for (int j = 0; j < h_; ++j)
    for (int c = 0; c < ch_; ++c) {
      double row = 0;
      for (int i = 0; i < w_; ++i) {
        row += img.at(i, j, c);
        table_[(static_cast<size_t>(j + 1) * (w_ + 1) + i + 1) * ch_ + c] = S(i + 1, j, c) + row;
      }
    }
}

void SummedAreaTable::rect_sum(long x0, long x1, long y0, long y1, WrapMode wrap, double* out) const {
  const Prefix px[2] = {extended_prefix(x0, w_, wrap.u), extended_prefix(x1, w_, wrap.u)};
  const Prefix py[2] = {extended_prefix(y0, h_, wrap.v), extended_prefix(y1, h_, wrap.v)};
  for (int c = 0; c < ch_; ++c) out[c] = 0;
  for (int ex = 0; ex < 2; ++ex)
    for (int ey = 0; ey < 2; ++ey) {
      const double sign = (ex == ey) ? 1.0 : -1.0;  // E(x1,y1) - E(x0,y1) - E(x1,y0) + E(x0,y0)
      for (int a = 0; a < px[ex].terms; ++a)
        for (int b = 0; b < py[ey].terms; ++b) {
          const double wgt = sign * px[ex].w[a] * py[ey].w[b];
          for (int c = 0; c < ch_; ++c) out[c] += wgt * S(px[ex].k[a], py[ey].k[b], c);
        }
    }
}

namespace {

// A weighted sum of in-range prefix values P(k), k in [0, n], along one axis.
struct PrefixCombination {
  int terms = 0;
  long idx[32];
  double w[32];
  void add(long k, double ww) {
    if (ww == 0) return;
    for (int t = 0; t < terms; ++t)
      if (idx[t] == k) {
        w[t] += ww;
        return;
      }
    idx[terms] = k, w[terms] = ww, ++terms;
  }
  // Adds c times the extended prefix at any integer x.
  void add_extended(long x, double c, long n, Wrap m) {
    const Prefix p = extended_prefix(x, n, m);
    for (int t = 0; t < p.terms; ++t) add(p.k[t], c * p.w[t]);
  }
};

// The integral weights of one axis as a combination of prefix values: a run [p, q) of weight 1 is
// E(q) - E(p), an extra texel i of weight w is w (E(i + 1) - E(i)).
PrefixCombination to_prefix(const AxisWeights& aw, long n, Wrap m) {
  PrefixCombination pc;
  if (aw.run1 > aw.run0) {
    pc.add_extended(aw.run1, 1, n, m);
    pc.add_extended(aw.run0, -1, n, m);
  }
  for (int i = 0; i < aw.extras; ++i) {
    pc.add_extended(aw.idx[i] + 1, aw.w[i], n, m);
    pc.add_extended(aw.idx[i], -aw.w[i], n, m);
  }
  return pc;
}

}  // namespace

void SummedAreaTable::box_integral(double a, double b, double c, double d, WrapMode wrap, double* out) const {
  // The 2-D integral is separable: sum over x and y prefix positions of alpha_x beta_y S(x, y).
  const PrefixCombination X = to_prefix(axis_weights(std::min(a, b), std::max(a, b)), w_, wrap.u);
  const PrefixCombination Y = to_prefix(axis_weights(std::min(c, d), std::max(c, d)), h_, wrap.v);
  for (int k = 0; k < ch_; ++k) out[k] = 0;
  for (int j = 0; j < Y.terms; ++j) {
    const double* row = table_.data() + static_cast<size_t>(Y.idx[j]) * (w_ + 1) * ch_;
    for (int i = 0; i < X.terms; ++i) {
      const double wgt = X.w[i] * Y.w[j];
      const double* cell = row + static_cast<size_t>(X.idx[i]) * ch_;
      for (int k = 0; k < ch_; ++k) out[k] += wgt * cell[k];
    }
  }
}

}  // namespace texmap
