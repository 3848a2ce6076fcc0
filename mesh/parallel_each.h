// body(i) for every i in [0, n), in parallel on TBB's threads (blocks of `grain`): the loops over vertices, faces and
// corners whose bodies each write only their own element. And the reductions those passes need, each with a result
// that does not depend on the thread count: min / max and any (exact in any order), and a sum over fixed blocks.
#pragma once

#include "mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace texmap {

template <class F>
void parallel_each(size_t n, F&& body, size_t grain = 16384) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) body(i);
  });
}

// The componentwise bounds [lo, hi] of point(i) over i in [0, n) (+inf / -inf when n is 0). Exact: min and max do
// not round, so the result is the serial loop's for any thread count.
template <class F>
std::pair<Vec3d, Vec3d> parallel_bounds(size_t n, F&& point, size_t grain = 16384) {
  const double inf = std::numeric_limits<double>::infinity();
  using Box = std::pair<Vec3d, Vec3d>;
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, n, grain), Box{Vec3d(inf), Vec3d(-inf)},
      [&](const tbb::blocked_range<size_t>& r, Box b) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
          const Vec3d p = point(i);
          b.first.minimize(p), b.second.maximize(p);
        }
        return b;
      },
      [](Box a, const Box& b) {
        a.first.minimize(b.first), a.second.maximize(b.second);
        return a;
      });
}

// The largest value(i) over i in [0, n), at least `floor` (exact, as the bounds are).
template <class F>
double parallel_max(size_t n, F&& value, double floor = 0, size_t grain = 16384) {
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, n, grain), floor,
      [&](const tbb::blocked_range<size_t>& r, double m) {
        for (size_t i = r.begin(); i < r.end(); ++i) m = std::max(m, static_cast<double>(value(i)));
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
}

// Whether test(i) holds for some i in [0, n); blocks stop early once one has.
template <class F>
bool parallel_any(size_t n, F&& test, size_t grain = 16384) {
  std::atomic<bool> found{false};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain), [&](const tbb::blocked_range<size_t>& r) {
    if (found.load(std::memory_order_relaxed)) return;
    for (size_t i = r.begin(); i < r.end(); ++i)
      if (test(i)) {
        found.store(true, std::memory_order_relaxed);
        return;
      }
  });
  return found.load();
}

// The sum of value(i) over i in [0, n): each block of `grain` summed in order, then the blocks' sums in order. The
// blocks do not depend on the threads, so neither do the bits (unlike tbb::parallel_reduce's splits); they differ
// from one serial loop's only by the summation's rounding (a relative 1e-16 n at worst, much less in practice).
template <class F>
double parallel_sum(size_t n, F&& value, size_t grain = 16384) {
  const size_t blocks = (n + grain - 1) / grain;
  std::vector<double> part(blocks, 0.0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    double s = 0;
    for (size_t i = b * grain; i < std::min(n, (b + 1) * grain); ++i) s += static_cast<double>(value(i));
    part[b] = s;
  });
  double s = 0;
  for (double p : part) s += p;
  return s;
}

}  // namespace texmap
