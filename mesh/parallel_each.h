// body(i) for every i in [0, n), in parallel on TBB's threads (blocks of `grain`): the loops over vertices, faces and
// corners whose bodies each write only their own element. And the two reductions those passes need whose result
// cannot depend on the order (min / max, any): the bounds of points, a largest value, whether any element passes a test.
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

}  // namespace texmap
