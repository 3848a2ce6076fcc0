#include "centroid.h"

#include "parallel_each.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>
#include <limits>

namespace texmap {
namespace {

// walk(f, emit) calls emit(p) for the point of each corner of face f, in order.
template <class Walk>
Centroid centroid_of(const Vec3d* P, size_t nv, size_t nf, size_t n_halfedges, const Walk& walk) {
  Centroid c;
  if (nv == 0) return c;
  const auto [lo, hi] = parallel_bounds(nv, [&](size_t i) { return P[i]; });
  const Vec3d o = 0.5 * (lo + hi);
  // Fan triangles of each face, relative to o; summed in parallel in a fixed tree of blocks (parallel_deterministic_
  // reduce with a fixed grain): the same sums, bit for bit, whatever the number of threads.
  struct Sums {
    double vol6 = 0, area2 = 0;
    Vec3d vsum{0, 0, 0}, asum{0, 0, 0};
    size_t corners = 0;  // halfedges on the faces' loops
  };
  const Sums sums = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<size_t>(0, nf, 65536), Sums{},
      [&](const tbb::blocked_range<size_t>& r, Sums acc) {
        for (size_t fi = r.begin(); fi < r.end(); ++fi) {
          Vec3d a, b;
          size_t i = 0;
          walk(fi, [&](const Vec3d& q) {
            const Vec3d cpt = q - o;
            if (i == 0) {
              a = cpt;
            } else if (i >= 2) {
              const double v6 = dot(a, cross(b, cpt));  // six times the signed volume of tetrahedron (o, a, b, c)
              acc.vol6 += v6;
              acc.vsum += v6 * (a + b + cpt);             // centroid of the tetrahedron is (a + b + c) / 4 (o = 0)
              const double ar2 = cross(b - a, cpt - a).norm();
              acc.area2 += ar2;
              acc.asum += ar2 * (a + b + cpt);            // centroid of the triangle is (a + b + c) / 3
            }
            if (i >= 1) b = cpt;
            ++i;
          });
          acc.corners += i;
        }
        return acc;
      },
      [](Sums x, const Sums& y) {
        x.vol6 += y.vol6, x.area2 += y.area2, x.vsum += y.vsum, x.asum += y.asum, x.corners += y.corners;
        return x;
      });
  // Closed: no boundary halfedge, i.e. every halfedge has a face. A halfedge with a face lies on that face's loop and
  // on no other, so the loops' lengths sum to n_halfedges exactly when the mesh is closed (a count, instead of a pass
  // over the halfedges).
  const bool closed = nf > 0 && sums.corners == n_halfedges;
  const double vol6 = sums.vol6, area2 = sums.area2;
  const Vec3d vsum = sums.vsum, asum = sums.asum;
  const double size = (hi - lo).norm();
  if (closed && std::abs(vol6) > 1e-12 * size * size * size) {
    c.point = o + vsum / (4 * vol6);
    c.volume = true;
  } else if (area2 > 0) {
    c.point = o + asum / (3 * area2);
  } else {
    Vec3d s(0, 0, 0);
    for (size_t v = 0; v < nv; ++v) s += P[v] - o;
    c.point = o + s / static_cast<double>(nv);
  }
  return c;
}

}  // namespace

Centroid mesh_centroid(const PolyMesh& om) {
  return centroid_of(om.points(), om.n_vertices(), om.n_faces(), om.n_halfedges(), [&](size_t f, const auto& emit) {
    for (auto h : om.fh_range(OpenMesh::FaceHandle(static_cast<int>(f)))) emit(om.point(om.to_vertex_handle(h)));
  });
}

Centroid faces_centroid(const Vec3d* points, size_t nv, const uint32_t* offs, size_t nf, const int* cv, size_t n_halfedges) {
  return centroid_of(points, nv, nf, n_halfedges, [&](size_t f, const auto& emit) {
    for (uint32_t k = offs[f]; k < offs[f + 1]; ++k) emit(points[cv[k]]);
  });
}

}  // namespace texmap
