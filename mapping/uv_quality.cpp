#include "uv_quality.h"

#include "mesh/bulk_vector.h"
#include "mesh/parallel_each.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace texmap {

namespace {

// Sander et al. 2001: the partial derivatives of the 3-D position with respect to s and t over a triangle, from its
// positions and UVs (auv2 = twice the signed UV area, not zero).
void sander_derivatives(const Vec3d& p1, const Vec3d& p2, const Vec3d& p3, const Vec2d& t1, const Vec2d& t2, const Vec2d& t3,
                        double auv2, Vec3d& Ss, Vec3d& St) {
  Ss = (p1 * (t2[1] - t3[1]) + p2 * (t3[1] - t1[1]) + p3 * (t1[1] - t2[1])) / auv2;
  St = (p1 * (t3[0] - t2[0]) + p2 * (t1[0] - t3[0]) + p3 * (t2[0] - t1[0])) / auv2;
}

// The difference of two angles in [0, pi], each given as atan2's (sine, cosine) pair scaled by a positive length:
// atan2(s1 c2 - c1 s2, c1 c2 + s1 s2), one arctangent instead of two. Each pair is of the size of a product of two
// sides, |a||b| (UV) and |A||B| (3-D), so the products here are of the size |a||b||A||B|: never beyond the fourth
// powers that computing the pairs already forms (cross(A, B).norm() squares |A||B|), so no rescaling is needed. A
// pair of zeros (a zero-length side) keeps the two-arctangent value, atan2(0, 0) = 0 for that angle.
double angle_difference(double s1, double c1, double s2, double c2) {
  if (!(std::max(s1, std::abs(c1)) > 0) || !(std::max(s2, std::abs(c2)) > 0)) return std::atan2(s1, c1) - std::atan2(s2, c2);
  return std::atan2(s1 * c2 - c1 * s2, c1 * c2 + s1 * s2);
}

}  // namespace

// The area-weighted p-quantile of the triangles' own stretch: the stretch of the first triangle, in order of stretch,
// at which the running sum of 3-D areas reaches p * total (the largest stretch when rounding leaves the sum short).
// By selection, not a sort: a three-way quickselect on the stretch that sums the areas of the part below and of the
// pivot's equals, O(n) expected (sorting 2M triangles was a tenth of a report's analysis; std::nth_element selects
// by rank, not by a running sum of weights, so it does not serve). Deterministic: the pivot is
// the median of the range's first, middle and last values, so any thread count gives the same bits.
double area_weighted_quantile(StretchSample* v, size_t n, double p, double total) {
  const double target = p * total;
  size_t lo = 0, hi = n;
  double before = 0;  // the areas of everything left of lo (all below the quantile)
  auto by_stretch = [](const StretchSample& x, const StretchSample& y) { return x.l2 < y.l2; };
  while (hi - lo > 32) {
    const double a = v[lo].l2, b = v[lo + (hi - lo) / 2].l2, c = v[hi - 1].l2;
    const double pivot = std::max(std::min(a, b), std::min(std::max(a, b), c));
    StretchSample* const first = v + lo;
    StretchSample* const last = v + hi;
    const auto less_end = std::partition(first, last, [&](const StretchSample& t) { return t.l2 < pivot; });
    const auto equal_end = std::partition(less_end, last, [&](const StretchSample& t) { return t.l2 == pivot; });
    double less = 0, equal = 0;
    for (auto it = first; it != less_end; ++it) less += it->a3;
    for (auto it = less_end; it != equal_end; ++it) equal += it->a3;
    if (less_end != first && before + less >= target) {  // (the running sum crosses inside the part below)
      hi = static_cast<size_t>(less_end - v);
    } else if (before + less + equal >= target) {
      return pivot;
    } else {
      before += less + equal;
      lo = static_cast<size_t>(equal_end - v);
    }
  }
  std::sort(v + lo, v + hi, by_stretch);
  for (size_t i = lo; i < hi; ++i)
    if ((before += v[i].a3) >= target) return v[i].l2;
  if (n == 0) return 0;
  return std::max_element(v, v + n, by_stretch)->l2;
}

UVQuality measure_uv_quality(const Mesh& mesh) {
  // Every report carries it, so a 2M-triangle job measures 2M triangles: in parallel, deterministically (sums in a
  // fixed tree of blocks, per-triangle results at fixed places, the quantiles by a serial selection), so the report is
  // the same bits for any number of threads.
  const PolyMesh& om = mesh.om;
  UVQuality q;
  if (!mesh.attrs.corner_uvs) return q;
  constexpr int kRes = 512;
  std::unique_ptr<std::atomic<unsigned char>[]> covered(new std::atomic<unsigned char>[kRes * kRes]);
  for (int i = 0; i < kRes * kRes; ++i) covered[i].store(0, std::memory_order_relaxed);
  // Fan triangle slots: face f's are [first[f], first[f + 1]) (32-bit: fewer fan triangles than halfedges, whose
  // indices are ints).
  const size_t nf = om.n_faces();
  // (each face's count in parallel, as from_mesh takes its offsets, then the running sum)
  std::vector<uint32_t> first(nf + 1, 0);
  parallel_each(nf, [&](size_t f) {
    const size_t n = om.valence(OpenMesh::FaceHandle(static_cast<int>(f)));
    first[f + 1] = static_cast<uint32_t>(n >= 2 ? n - 2 : 0);
  });
  for (size_t f = 0; f < nf; ++f) first[f + 1] += first[f];
  // Per fan triangle: its 3-D area and own L2 stretch (unnormalized; a3 < 0: no stretch, no UV or 3-D area), the
  // quantiles' samples in place, and apart its UV area. (BulkVector: every slot is written by the loop below.)
  BulkVector<StretchSample> stretch(first[nf]);
  BulkVector<double> tri_uv(first[nf]);
  struct Sums {
    double sum3 = 0, sumuv = 0, l2acc = 0, gmax = 0, angle_sum = 0;
    size_t angle_n = 0, zero_area = 0, flipped = 0;
  };
  // The UV angle between a and b minus the 3-D angle between A and B.
  auto angle_change = [](const Vec2d& a, const Vec2d& b, const Vec3d& A, const Vec3d& B) {
    return angle_difference(std::abs(a[0] * b[1] - a[1] * b[0]), a[0] * b[0] + a[1] * b[1], cross(A, B).norm(), dot(A, B));
  };
  const Sums sums = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<size_t>(0, nf, 16384), Sums{},
      [&](const tbb::blocked_range<size_t>& r, Sums acc) {
        std::vector<OpenMesh::HalfedgeHandle> hs;
        for (size_t fi = r.begin(); fi < r.end(); ++fi) {
          hs.clear();
          for (auto h : om.fh_range(OpenMesh::FaceHandle(static_cast<int>(fi)))) hs.push_back(h);
          double face_uv_area = 0;
          for (size_t k = 1; k + 1 < hs.size(); ++k) {
            const size_t slot = first[fi] + k - 1;
            stretch[slot] = StretchSample{-1, 0};
            tri_uv[slot] = 0;
            const Vec3d p1 = om.point(om.to_vertex_handle(hs[0])), p2 = om.point(om.to_vertex_handle(hs[k])),
                        p3 = om.point(om.to_vertex_handle(hs[k + 1]));
            const Vec2d t1 = om.texcoord2D(hs[0]), t2 = om.texcoord2D(hs[k]), t3 = om.texcoord2D(hs[k + 1]);
            const double a3 = 0.5 * cross(p2 - p1, p3 - p1).norm();
            const double auv2 = (t2[0] - t1[0]) * (t3[1] - t1[1]) - (t3[0] - t1[0]) * (t2[1] - t1[1]);
            face_uv_area += 0.5 * auv2;
            // Coverage: cell centres inside the UV triangle.
            {
              const double x0 = std::min({t1[0], t2[0], t3[0]}), x1 = std::max({t1[0], t2[0], t3[0]});
              const double y0 = std::min({t1[1], t2[1], t3[1]}), y1 = std::max({t1[1], t2[1], t3[1]});
              const int i0 = std::max(0, static_cast<int>(std::floor(x0 * kRes - 0.5))), i1 = std::min(kRes - 1, static_cast<int>(std::ceil(x1 * kRes)));
              const int j0 = std::max(0, static_cast<int>(std::floor(y0 * kRes - 0.5))), j1 = std::min(kRes - 1, static_cast<int>(std::ceil(y1 * kRes)));
              if (auv2 != 0)
                for (int j = j0; j <= j1; ++j)
                  for (int i = i0; i <= i1; ++i) {
                    const double x = (i + 0.5) / kRes, y = (j + 0.5) / kRes;
                    auto edge = [&](const Vec2d& a, const Vec2d& b) { return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]); };
                    const double e1 = edge(t1, t2), e2 = edge(t2, t3), e3 = edge(t3, t1);
                    if ((e1 >= 0 && e2 >= 0 && e3 >= 0) || (e1 <= 0 && e2 <= 0 && e3 <= 0))
                      covered[j * kRes + i].store(1, std::memory_order_relaxed);
                  }
            }
            if (auv2 == 0 || a3 == 0) continue;
            Vec3d Ss, St;
            sander_derivatives(p1, p2, p3, t1, t2, t3, auv2, Ss, St);
            const double a = dot(Ss, Ss), b = dot(Ss, St), c = dot(St, St);
            const double G = std::sqrt(0.5 * ((a + c) + std::sqrt((a - c) * (a - c) + 4 * b * b)));
            acc.l2acc += 0.5 * (a + c) * a3;
            acc.gmax = std::max(acc.gmax, G);
            acc.sum3 += a3;
            acc.sumuv += 0.5 * std::abs(auv2);
            stretch[slot] = StretchSample{a3, std::sqrt(0.5 * (a + c))};
            tri_uv[slot] = 0.5 * std::abs(auv2);
            // The third angle from the other two (a triangle's angles sum to pi, in 3-D and in UV alike, flipped or not),
            // and each change of angle by one arctangent: two a triangle instead of six.
            const Vec2d u1 = t2 - t1, u2 = t3 - t1, u3 = t3 - t2;
            const double d1 = angle_change(u1, u2, p2 - p1, p3 - p1), d2 = angle_change(-u1, u3, p1 - p2, p3 - p2);
            acc.angle_sum += std::abs(d1) + std::abs(d2) + std::abs(d1 + d2);
            acc.angle_n += 3;
          }
          if (face_uv_area == 0) ++acc.zero_area;
          else if (face_uv_area < 0) ++acc.flipped;
        }
        return acc;
      },
      [](Sums x, const Sums& y) {
        x.sum3 += y.sum3, x.sumuv += y.sumuv, x.l2acc += y.l2acc, x.gmax = std::max(x.gmax, y.gmax);
        x.angle_sum += y.angle_sum, x.angle_n += y.angle_n, x.zero_area += y.zero_area, x.flipped += y.flipped;
        return x;
      });
  q.zero_area_faces = sums.zero_area;
  q.flipped_faces = sums.flipped;
  const double sum3 = sums.sum3, sumuv = sums.sumuv;
  if (sum3 > 0 && sumuv > 0) {
    const double norm = std::sqrt(sumuv / sum3);  // Sander's normalization: stretch 1 for a uniform scaling
    q.l2_stretch = std::sqrt(sums.l2acc / sum3) * norm;
    q.linf_stretch = sums.gmax * norm;
    q.area_distortion = tbb::parallel_deterministic_reduce(
                            tbb::blocked_range<size_t>(0, stretch.size(), 65536), 0.0,
                            [&](const tbb::blocked_range<size_t>& r, double ad) {
                              for (size_t i = r.begin(); i < r.end(); ++i) {
                                const double a3 = stretch[i].a3;
                                if (a3 >= 0) ad += a3 * std::abs(std::log((tri_uv[i] / sumuv) / (a3 / sum3)));
                              }
                              return ad;
                            },
                            std::plus<double>()) /
                        sum3;
    // Area-weighted quantiles of the per-triangle stretch (NaN stretches, which have no order, left out): the
    // samples with a stretch moved to the front in their order, in place (no copy of 2M of them).
    tri_uv = {};
    stretch.erase(std::remove_if(stretch.begin(), stretch.end(), [](const StretchSample& t) { return !(t.a3 >= 0) || std::isnan(t.l2); }),
                  stretch.end());
    q.l2_stretch_median = area_weighted_quantile(stretch.data(), stretch.size(), 0.5, sum3) * norm;
    q.l2_stretch_p95 = area_weighted_quantile(stretch.data(), stretch.size(), 0.95, sum3) * norm;
  }
  if (sums.angle_n) q.mean_angle_distortion_deg = sums.angle_sum / sums.angle_n * 180.0 / M_PI;
  q.seam_length = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<size_t>(0, om.n_edges(), 65536), 0.0,
      [&](const tbb::blocked_range<size_t>& r, double len) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
          const OpenMesh::EdgeHandle e(static_cast<int>(i));
          if (om.is_boundary(e)) continue;
          const auto h0 = om.halfedge_handle(e, 0), h1 = om.halfedge_handle(e, 1);
          if (om.texcoord2D(h0) != om.texcoord2D(om.prev_halfedge_handle(h1)) ||
              om.texcoord2D(om.prev_halfedge_handle(h0)) != om.texcoord2D(h1))
            len += om.calc_edge_length(e);
        }
        return len;
      },
      std::plus<double>());
  size_t cov = 0;
  for (int i = 0; i < kRes * kRes; ++i) cov += covered[i].load(std::memory_order_relaxed);
  q.coverage = static_cast<double>(cov) / (kRes * kRes);
  return q;
}

std::vector<double> face_l2_stretch(const Mesh& mesh) {
  const PolyMesh& om = mesh.om;
  std::vector<double> out(om.n_faces(), std::nan(""));
  if (!mesh.attrs.corner_uvs) return out;
  std::vector<double> acc(om.n_faces(), 0), a3s(om.n_faces(), 0);
  double sum3 = 0, sumuv = 0;
  std::vector<OpenMesh::HalfedgeHandle> hs;
  for (auto f : om.faces()) {
    hs.clear();
    for (auto h : om.fh_range(f)) hs.push_back(h);
    for (size_t k = 1; k + 1 < hs.size(); ++k) {
      const Vec3d p1 = om.point(om.to_vertex_handle(hs[0])), p2 = om.point(om.to_vertex_handle(hs[k])),
                  p3 = om.point(om.to_vertex_handle(hs[k + 1]));
      const Vec2d t1 = om.texcoord2D(hs[0]), t2 = om.texcoord2D(hs[k]), t3 = om.texcoord2D(hs[k + 1]);
      const double a3 = 0.5 * cross(p2 - p1, p3 - p1).norm();
      const double auv2 = (t2[0] - t1[0]) * (t3[1] - t1[1]) - (t3[0] - t1[0]) * (t2[1] - t1[1]);
      if (auv2 == 0 || a3 == 0) continue;
      Vec3d Ss, St;
      sander_derivatives(p1, p2, p3, t1, t2, t3, auv2, Ss, St);
      acc[f.idx()] += 0.5 * (dot(Ss, Ss) + dot(St, St)) * a3;
      a3s[f.idx()] += a3;
      sum3 += a3;
      sumuv += 0.5 * std::abs(auv2);
    }
  }
  const double norm = (sum3 > 0 && sumuv > 0) ? std::sqrt(sumuv / sum3) : 1;
  for (size_t f = 0; f < out.size(); ++f)
    if (a3s[f] > 0) out[f] = std::sqrt(acc[f] / a3s[f]) * norm;
  return out;
}

}  // namespace texmap
