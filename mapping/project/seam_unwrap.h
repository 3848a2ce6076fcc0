// The one seam unwrap of a periodic coordinate over a face's corners (u or v of a cylinder, sphere, torus; u of a
// lat-long map): every defined corner is moved by whole periods to within half a period of the first defined one,
// then the face by whole periods so that its mean lies in [0, period). Undefined corners (a pole, the axis, a core
// circle) get the face's mean. Used by project (each periodic axis) and envmap (the lat-long u).
#pragma once

#include <cmath>
#include <cstddef>

namespace texmap {

// std::nearbyint and std::floor in the default rounding mode, bit for bit (ties to even, the sign of zero kept), without
// the libm call a baseline x86-64 build makes for each (no SSE4.1 roundsd): adding 1.5 * 2^52 rounds |x| < 2^51 to an
// integer in one addition. Larger values (already integers) and NaN go to the library.
inline double nearest_integer(double x) {
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52
  const double a = std::abs(x);
  if (!(a < 2251799813685248.0)) return std::nearbyint(x);  // 2^51
  return std::copysign((a + kShift) - kShift, x);
}
inline double floor_integer(double x) {
  const double r = nearest_integer(x);
  return r > x ? r - 1 : r;
}

struct UnwrapResult {
  bool moved = false;   // some corner or the face moved by a period: the face crosses the seam
  int undefined = 0;    // corners given the mean
  double mean = 0;      // the face's mean after unwrapping (period / 2 when no corner is defined)
};

// x[0..n): values in [0, period); defined[k] == 0 marks corners without a value of their own (skip[k] != 0 marks
// corners left as they are: misses). Writes the unwrapped values back into x.
inline UnwrapResult unwrap_periodic(double* x, const char* defined, const char* skip, size_t n, double period) {
  UnwrapResult r;
  int ref = -1;
  for (size_t k = 0; k < n; ++k)
    if (!(skip && skip[k]) && defined[k]) {
      ref = static_cast<int>(k);
      break;
    }
  if (ref < 0) {
    r.mean = 0.5 * period;
  } else {
    // In periods. A period of 1 (a whole turn: most surfaces) divides and multiplies exactly, so it is skipped: the
    // same bits without a division per corner (the per-face loop's largest cost on a 2M-triangle sphere).
    const bool unit = period == 1;
    auto periods = [&](double a) { return unit ? a : a / period; };
    auto length = [&](double t) { return unit ? t : t * period; };
    double sum = 0;
    int cnt = 0;
    for (size_t k = 0; k < n; ++k) {
      if ((skip && skip[k]) || !defined[k]) continue;
      // The period that puts this corner within half a period of the reference corner.
      const double turns = nearest_integer(periods(x[ref] - x[k]));
      if (turns != 0) r.moved = true;
      x[k] += length(turns);
      sum += x[k], ++cnt;
    }
    r.mean = sum / cnt;
    const double shift = length(floor_integer(periods(r.mean)));
    if (shift != 0) r.moved = true;
    r.mean -= shift;
    for (size_t k = 0; k < n; ++k)
      if (!(skip && skip[k]) && defined[k]) x[k] -= shift;
  }
  for (size_t k = 0; k < n; ++k)
    if (!(skip && skip[k]) && !defined[k]) x[k] = r.mean, ++r.undefined;
  return r;
}

}  // namespace texmap
