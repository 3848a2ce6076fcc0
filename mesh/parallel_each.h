// body(i) for every i in [0, n), in parallel on TBB's threads (blocks of `grain`): the loops over vertices, faces and
// corners whose bodies each write only their own element.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace texmap {

template <class F>
void parallel_each(size_t n, F&& body, size_t grain = 16384) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) body(i);
  });
}

}  // namespace texmap
