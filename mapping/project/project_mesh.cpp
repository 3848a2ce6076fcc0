#include "project_mesh.h"

#include "fit_surface.h"
#include "o_mapping.h"
#include "mapping/refine/polygon_soup.h"
#include "mapping/refine/refine_loop.h"
#include "mapping/refine/split_faces_at.h"
#include "seam_unwrap.h"
#include "mesh/centroid.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_soup.h"
#include "mesh/normals.h"
#include "mesh/parallel_each.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <atomic>
#include <cmath>
#include <unordered_map>

namespace texmap {
namespace {

struct Sample {
  SurfaceUV uv;
  SurfacePoint q;          // where the O-mapping landed (local coordinates)
  double dist = 0;         // from the point to q
  bool miss = false;       // no value: O-mapping missed and the fallback was "keep" (or out of reach)
  bool fell_back = false;  // O-mapping missed and the point was mapped along the surface's normal instead
  bool missed = false;     // the asked-for O-mapping missed (whatever happened next)
};

// What assign keeps of a sample, per vertex (or corner) of the soup: 24 bytes, not the 150 of a Sample with its
// gradients and landing point (the projection is memory-bound: a 2M-triangle mesh has 1M of these, and its peak is
// the projection's). The landing points are kept apart, and only for surfaces with charts (a mesh target needs them
// per face); the distances and misses are counted as the samples are made (SampleCounts), not kept.
// (No default member values: the samples array is a BulkVector, sized without a pass over it; `of` sets every field.)
struct Stored {
  double u, v;
  bool u_defined, v_defined, miss;
  static Stored of(const Sample& s) {
    Stored o;
    o.u = s.uv.u, o.v = s.uv.v;
    o.u_defined = s.uv.u_defined, o.v_defined = s.uv.v_defined;
    o.miss = s.miss;
    return o;
  }
};

// The counts over every sample made so far (the samples assign keeps): misses, fallbacks, kept misses, distances.
struct SampleCounts {
  size_t misses = 0, fallbacks = 0, kept = 0, distances = 0;
  double dist_max = 0, dist_sum = 0;
  void add(const Sample& s) {
    misses += s.missed, fallbacks += s.fell_back, kept += s.miss;
    if (!s.miss) dist_max = std::max(dist_max, s.dist), dist_sum += s.dist, ++distances;
  }
  void add(const SampleCounts& o) {
    misses += o.misses, fallbacks += o.fallbacks, kept += o.kept, distances += o.distances;
    dist_max = std::max(dist_max, o.dist_max), dist_sum += o.dist_sum;
  }
};

// A corner's (u, v) while its face is resolved.
struct CornerUV {
  double u = 0, v = 0;
  bool u_defined = true, v_defined = true;
};

template <class S>
struct Context {
  const S* surface = nullptr;
  const ProjectOptions* opt = nullptr;
  Vec3d centroid_local{0, 0, 0};
  double min_width = 0;  // --max-uv-error: faces narrower than this (the input's own resolution) are not tested
  std::vector<FaceContext> face_ctx;  // per face of the current soup (filled by assign)
  std::vector<char> beyond;           // mesh targets: per corner, 1 when it lies beyond its face's side of a seam
  std::vector<char> cut_vertex;       // mesh targets: per vertex, 1 for a vertex made on a seam cut
  BulkVector<Stored> vertex_samples;         // the samples of the last assign (per vertex: reused by the next)
  SampleCounts counts;                        // over vertex_samples
  std::vector<SurfacePoint> landed;           // surfaces with charts: where each sample landed
};

// The exact mapping of one point (world coordinates) with its normal, in face context fc.
// Returns false on a miss of the asked-for O-mapping (the caller applies --on-miss).
template <class S>
bool map_local(const S& s, const Vec3d& centroid_local, Via via, const Vec3d& p, const Vec3d& n, const FaceContext& fc,
               Sample& out) {
  return map_exact(s, centroid_local, via, p, n, fc, out.q, out.uv, out.dist);
}

// Where a point lands for a face's own bookkeeping (a mesh target's face centre, a seam search): the asked-for
// O-mapping, else along the surface's own normal; false when neither reaches.
template <class S>
bool land(const S& s, const Vec3d& centroid_local, Via via, const Vec3d& p, const Vec3d& n, Sample& out) {
  return map_local(s, centroid_local, via, p, n, FaceContext{}, out) || map_local(s, centroid_local, Via::Surface, p, n, FaceContext{}, out);
}

template <class S>
FaceContext face_context(const Context<S>& cx, const Polygons& g, size_t f) {
  if constexpr (!S::face_dependent) {
    return {};
  } else {
    const Frame& fr = cx.surface->frame;
    const Vec3d d = cx.opt->via == Via::Centroid ? fr.local(poly_center(g, f)) - cx.centroid_local : fr.local_dir(poly_normal(g, f));
    return cx.surface->face_context(d);
  }
}

// The counts of one assign's corners and faces (the samples' own are Context::counts, over all rounds' samples).
struct AssignStats {
  size_t outside = 0, poles = 0, seam_faces = 0, zero_normals = 0, outside_cell = 0, chart_faces = 0;
};

// One sample: map, and on a miss apply --on-miss.
template <class S>
Sample sample_point(const Context<S>& cx, const Vec3d& p, const Vec3d& n, const FaceContext& fc, size_t element, bool per_corner) {
  Sample s;
  if (map_local(*cx.surface, cx.centroid_local, cx.opt->via, p, n, fc, s)) return s;
  s.missed = true;
  switch (cx.opt->on_miss) {
    case OnMiss::Surface:
      // The surface's own normal always lands on an analytic surface; on a mesh target it can be out of reach.
      s.fell_back = map_local(*cx.surface, cx.centroid_local, Via::Surface, p, n, fc, s);
      s.miss = !s.fell_back;
      break;
    case OnMiss::Error:
      throw MeshError("", std::string(per_corner ? "corner " : "vertex ") + std::to_string(element) + ": the line along " +
                              (cx.opt->via == Via::Normal ? "its normal" : cx.opt->via == Via::Centroid ? "the centroid direction" : "the surface's normal") +
                              " misses the intermediate surface (set " + field("ProjectOptions::on_miss") + " to surface or keep)");
    case OnMiss::Keep: s.miss = true; break;
  }
  return s;
}

// Samples [b, e) of assign (per vertex, or per corner when per_corner) into cx.vertex_samples (and cx.landed); returns
// their counts.
// Flattened: with the surface's map inlined here, the gradients it also computes (read by no caller of assign) are
// seen to die with the Sample and are not computed (on a 2M-triangle sphere this pass is a third of the projection).
template <class S>
[[gnu::flatten]] SampleCounts map_samples(Context<S>& cx, const Polygons& g, const std::vector<uint32_t>& face_of_corner,
                                          bool per_corner, size_t b, size_t e) {
  SampleCounts c;
  for (size_t i = b; i < e; ++i) {
    Sample smp;
    if (per_corner) {
      const Vec3d n = !g.CN.empty() ? g.CN[i] : g.N.empty() ? Vec3d(0, 0, 0) : g.N[g.cv[i]];
      smp = sample_point(cx, g.P[g.cv[i]], n, S::face_dependent ? cx.face_ctx[face_of_corner[i]] : FaceContext{}, i, true);
    } else {
      smp = sample_point(cx, g.P[i], g.N.empty() ? Vec3d(0, 0, 0) : g.N[i], FaceContext{}, i, false);
    }
    cx.vertex_samples[i] = Stored::of(smp);
    if (S::has_charts) cx.landed[i] = smp.q;
    c.add(smp);
  }
  return c;
}

constexpr char kUndefinedU = 1, kUndefinedV = 2;  // bits of a corner's `pole` mark

// Direct: when no later step reads the corner UVs again, assign leaves `uv` empty and keeps, per block of faces, only
// the corners whose UV is not their sample's (u, v) bit for bit: a seam's shifted u, a pole's filled one. Once the
// soup is released, write_direct walks the mesh's faces and writes every corner's UV into its halfedge texcoords:
// that exception, else its sample's (u, v), else (a miss) the input's UV or (0, 0). So the corner UVs (96 MB of a
// 2M-triangle mesh) are made after the soup's corner arrays (32 MB) are gone and never sit beside them, and no
// corner's halfedge is kept (24 MB): the projection's share of the job's peak.
struct DirectUVs {
  static constexpr size_t kFaces = 1024;                     // faces per block
  std::vector<std::vector<std::pair<uint32_t, Vec2d>>> odd;  // per block: (corner, UV), corners ascending
  std::vector<uint32_t> first_corner;                        // per block: its first corner
};

inline bool same_bits(const Vec2d& a, double u, double v) {
  return std::memcmp(&a[0], &u, sizeof u) == 0 && std::memcmp(&a[1], &v, sizeof v) == 0;
}

// Maps every corner and fills cx.face_ctx. per_corner: samples per corner (corner normals, face-dependent surfaces).
// winds (optional): per face, 1 when its corners' angles wind around the axis (the face contains the axis, with no
// corner on it); only for surfaces with poles on the axis, periodic over a whole turn. Found before any corner is
// written: when a face winds, returns false with no corner written (the caller splits those faces and maps again,
// its per-vertex samples kept); true when every corner was written.
template <class S>
bool assign(Context<S>& cx, const Polygons& g, std::vector<Vec2d>& uv, std::vector<char>& pole, AssignStats& st,
            std::vector<char>* winds = nullptr, DirectUVs* direct = nullptr) {
  const S& surf = *cx.surface;
  const bool per_corner = S::face_dependent || !g.CN.empty();
  const size_t nf = g.faces();
  const size_t ncorner = g.cv.size();
  // Per-vertex samples of earlier rounds stay valid: every soup operation (split, cut_faces, and split_faces_at on
  // the mesh) keeps the vertices it had, at their indices and with their normals, and appends the new ones. Only
  // those are mapped.
  BulkVector<Stored>& samples = cx.vertex_samples;
  const size_t known = per_corner ? 0 : std::min(samples.size(), g.nv);
  if (per_corner) {
    samples.resize(ncorner);  // every one mapped below (known = 0)
  } else {
    // (room for the poles a split at the axis adds: those then grow the array in place, not by a copy of it)
    if (samples.capacity() < g.nv) samples.reserve(g.nv + kRoomVertices);
    samples.resize(g.nv);  // the new vertices mapped below
  }
  if (S::has_charts) cx.landed.resize(samples.size());
  // Per-face contexts only where a surface has any (48 bytes a face: 96 MB of zeros on 2M faces otherwise).
  if (S::face_dependent || S::has_charts) cx.face_ctx.assign(nf, FaceContext{});
  else cx.face_ctx.clear();
  cx.beyond.assign(S::has_charts ? ncorner : 0, 0);
  if constexpr (S::face_dependent)
    tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 4096), [&](const auto& r) {
      for (size_t f = r.begin(); f < r.end(); ++f) cx.face_ctx[f] = face_context(cx, g, f);
    });
  std::vector<uint32_t> face_of_corner;
  if (S::face_dependent) {
    face_of_corner.resize(ncorner);
    for (size_t f = 0; f < nf; ++f)
      for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k) face_of_corner[k] = static_cast<uint32_t>(f);
  }
  // Counted per block of 1024 samples and summed in block order: the mean distance is the same whatever the threads.
  if (known == 0) cx.counts = {};
  constexpr size_t kBlock = 1024;
  std::vector<SampleCounts> block_counts((samples.size() - known + kBlock - 1) / kBlock);
  parallel_each(
      block_counts.size(),
      [&](size_t i) {
        const size_t b = known + i * kBlock;
        block_counts[i] = map_samples(cx, g, face_of_corner, per_corner, b, std::min(samples.size(), b + kBlock));
      },
      1);
  for (const SampleCounts& c : block_counts) cx.counts.add(c);
  // Vertices placed on the axis (where a face around it was split) are poles whatever rounding says.
  if (!g.on_axis.empty())
    for (size_t i = 0; i < samples.size(); ++i)
      if (g.on_axis[per_corner ? g.cv[i] : i]) samples[i].u_defined = false;
  if (cx.opt->via == Via::Normal) {
    if (g.CN.empty()) {
      for (const auto& n : g.N) st.zero_normals += !(n.sqrnorm() > 0);
    } else {
      for (const auto& n : g.CN) st.zero_normals += !(n.sqrnorm() > 0);
    }
  }

  // ---- Per face: evaluate in one chart, unwrap the seams, fill poles, write corner UVs ----
  const double period[2] = {surf.u_period(), surf.v_period()};
  const bool find_winds = S::poles_on_axis && period[0] == 1 && winds;
  if (winds) winds->assign(find_winds ? nf : 0, 0);
  if (find_winds) {
    // The turning of each face's corners' angles: +-1 turn when the axis passes through the face. A pass of its own,
    // reading only the samples (7.5 ms on 2M triangles): every closed scan has such faces (its poles fall inside two
    // of them), and writing every corner, then again after the split, cost 40 ms more.
    std::atomic<bool> any{false};
    auto at = [&](uint32_t k) -> size_t { return per_corner ? k : static_cast<size_t>(g.cv[k]); };
    parallel_each(nf, [&](size_t f) {
      const uint32_t b = g.offs[f], e = g.offs[f + 1];
      double turn = 0;
      for (uint32_t k = b; k < e; ++k) {
        const Stored& s0 = samples[at(k)];
        const Stored& s1 = samples[at(k + 1 < e ? k + 1 : b)];
        if (s0.miss || s1.miss || !s0.u_defined || !s1.u_defined) return;
        const double d = s1.u - s0.u;
        turn += d - nearest_integer(d);  // = remainder(d, 1), exactly (ties to even), without libm's slow remainder
      }
      if (std::abs(turn) > 0.5) (*winds)[f] = 1, any.store(true, std::memory_order_relaxed);
    });
    if (any) return false;
  }
  if (direct) uv.clear();
  else uv.assign(ncorner, Vec2d(0, 0));
  // The corners' pole marks are read again only by --max-uv-error's measure: when the UVs go into the mesh directly
  // (no refinement follows), each face keeps its own on the stack (6 MB a 2M-triangle mesh at its peak otherwise).
  if (direct) pole.clear();
  else pole.assign(ncorner, 0);
  const size_t blocks = (nf + DirectUVs::kFaces - 1) / DirectUVs::kFaces;
  if (direct) {
    direct->odd.assign(blocks, {});
    direct->first_corner.resize(blocks);
    for (size_t i = 0; i < blocks; ++i) direct->first_corner[i] = g.offs[i * DirectUVs::kFaces];
  }
  // A whole revolution has no "outside"; a part of one (a sphere's theta range) and a non-periodic axis have.
  // A mesh target's UVs are wherever its artist put them (UDIM tiles): no "outside" either.
  const bool check[2] = {!S::has_charts && !(period[0] == 1), !S::has_charts && !(period[1] == 1)};
  tbb::combinable<AssignStats> part;
  // (by blocks of DirectUVs::kFaces faces: a block's exceptions are its own, in corner order)
  tbb::parallel_for(tbb::blocked_range<size_t>(0, blocks, 1), [&](const tbb::blocked_range<size_t>& range) {
    AssignStats& local = part.local();  // this thread's counts, summed into st below
    std::vector<std::pair<uint32_t, Vec2d>>* odd = nullptr;  // the current block's exceptions (direct)
    // Per-face scratch: on the stack for faces of up to 8 corners (no vector bookkeeping per face of a 2M-triangle
    // mesh), in these vectors for larger ones.
    constexpr uint32_t kSmall = 8;
    std::vector<CornerUV> cu_big;
    std::vector<double> x_big;
    std::vector<char> defined_big, skip_big;
    std::vector<SurfacePoint> qs_big;
    std::vector<Vec2d> written_big;
    CornerUV cu_small[kSmall];
    double x_small[kSmall];
    char defined_small[kSmall], skip_small[kSmall], pole_small[kSmall];
    std::vector<char> pole_big;
    Vec2d written_small[kSmall];
    auto scratch = [](auto* small, auto& big, uint32_t n) {
      if (n <= kSmall) return small;
      big.resize(n);
      return big.data();
    };
    // One face of n corners: n is the constant 3 for a triangle (most faces of most meshes; the loops over its corners
    // unrolled) or the count itself. The same code either way.
    auto face = [&](size_t f, uint32_t b, auto n) {
      const uint32_t e = b + n;
      auto at = [&](uint32_t k) -> size_t { return per_corner ? k : static_cast<size_t>(g.cv[k]); };
      CornerUV* cu = scratch(cu_small, cu_big, n);
      char* skip = scratch(skip_small, skip_big, n);
      double* x = scratch(x_small, x_big, n);
      char* defined = scratch(defined_small, defined_big, n);
      Vec2d* written = scratch(written_small, written_big, n);
      char* pm = pole.empty() ? scratch(pole_small, pole_big, n) : pole.data() + b;  // this face's pole marks
      if (pole.empty()) std::fill(pm, pm + n, char(0));
      for (uint32_t k = 0; k < n; ++k) {
        const Stored& st_k = samples[at(b + k)];
        cu[k] = CornerUV{st_k.u, st_k.v, st_k.u_defined, st_k.v_defined};
        skip[k] = st_k.miss;
      }
      if constexpr (S::has_charts) {
        // Corners on several triangles: the face is evaluated on the side of the target's seams its centre lands on
        // (MeshSurface::face_side); a face with a corner whose value that changes crosses a seam.
        qs_big.resize(n);
        SurfacePoint* qs = qs_big.data();
        for (uint32_t k = 0; k < n; ++k) qs[k] = cx.landed[at(b + k)];
        if (S::spans_elements(qs, skip, n)) {
          Vec3d nc(0, 0, 0);
          for (uint32_t k = b; k < e; ++k) nc += !g.CN.empty() ? g.CN[k] : g.N.empty() ? Vec3d(0, 0, 0) : g.N[g.cv[k]];
          Sample centre;
          const Vec3d pc = poly_center(g, f), ncu = unit_or_zero(nc);
          const bool landed = land(surf, cx.centroid_local, cx.opt->via, pc, ncu, centre);
          if (landed) cx.face_ctx[f] = surf.face_side(centre.q, qs, skip, n);
          if (landed && cx.face_ctx[f].anchor >= 0) {
            bool across = false;
            const double tol = surf.seam_tolerance();
            for (uint32_t k = 0; k < n; ++k) {
              if (skip[k]) continue;
              const SurfaceUV m = surf.map(qs[k], cx.face_ctx[f]);
              cu[k] = CornerUV{m.u, m.v, m.u_defined, m.v_defined};
              // A vertex made on a cut lies on the seam by construction; where the O-mapping itself jumps there (a
              // closest point crossing the medial axis inside a convex edge) it lands a little beyond: not counted.
              const bool on_cut = !cx.cut_vertex.empty() && cx.cut_vertex[static_cast<size_t>(g.cv[b + k])];
              const bool out = m.beyond > tol && !on_cut;
              cx.beyond[b + k] = out;
              across |= out;
            }
            local.chart_faces += across;
          }
        }
      }
      bool moved = false;
      for (int axis = 0; axis < 2; ++axis) {
        for (uint32_t k = 0; k < n; ++k) {
          x[k] = axis ? cu[k].v : cu[k].u;
          defined[k] = axis ? cu[k].v_defined : cu[k].u_defined;
        }
        if (period[axis] > 0) {
          moved |= unwrap_periodic(x, defined, skip, n, period[axis]).moved;
        } else {
          // No period: an undefined value (a sphere's centre has no direction) is the mean of the others.
          double sum = 0;
          int cnt = 0;
          for (uint32_t k = 0; k < n; ++k)
            if (!skip[k] && defined[k]) sum += x[k], ++cnt;
          for (uint32_t k = 0; k < n; ++k)
            if (!skip[k] && !defined[k]) x[k] = cnt ? sum / cnt : 0.5;
        }
        for (uint32_t k = 0; k < n; ++k) {
          if (axis) cu[k].v = x[k];
          else cu[k].u = x[k];
          if (!skip[k] && !defined[k]) pm[k] |= axis ? kUndefinedV : kUndefinedU;
        }
      }
      local.seam_faces += moved;
      for (uint32_t k = 0; k < n; ++k) {
        written[k] = skip[k] ? (g.old_uv.empty() ? Vec2d(0, 0) : g.old_uv[b + k]) : Vec2d(cu[k].u, cu[k].v);
        if (!odd) {
          uv[b + k] = written[k];
        } else if (!skip[k]) {  // (a miss is written as write_direct writes one)
          const Stored& sk = samples[at(b + k)];
          if (!same_bits(written[k], sk.u, sk.v)) odd->emplace_back(b + k, written[k]);
        }
        if (skip[k]) continue;
        local.poles += pm[k] != 0;
        if ((check[0] && (cu[k].u < 0 || cu[k].u > 1)) || (check[1] && (cu[k].v < 0 || cu[k].v > 1))) ++local.outside;
      }
      if constexpr (std::is_same_v<S, BoxSurface>) {
        // The six cells are promised disjoint: a face whose corners leave its side's cell (a line along the normal
        // that lands past the side's edge) is counted.
        const int sd = cx.face_ctx[f].side, col = sd % 3, row = sd < 3 ? 1 : 0;
        const double tol = 1e-12;
        bool out = false;
        for (uint32_t k = 0; k < n && !out; ++k)
          out = written[k][0] < col / 3.0 - tol || written[k][0] > (col + 1) / 3.0 + tol || written[k][1] < row / 2.0 - tol ||
                written[k][1] > (row + 1) / 2.0 + tol;
        local.outside_cell += out;
      }
    };
    for (size_t blk = range.begin(); blk < range.end(); ++blk) {
      odd = direct ? &direct->odd[blk] : nullptr;
      for (size_t f = blk * DirectUVs::kFaces; f < std::min(nf, (blk + 1) * DirectUVs::kFaces); ++f) {
        const uint32_t b = g.offs[f], n = g.offs[f + 1] - b;
        if (n == 3) face(f, b, std::integral_constant<uint32_t, 3>{});
        else face(f, b, n);
      }
    }
  });
  part.combine_each([&](const AssignStats& p) {
    st.outside += p.outside;
    st.poles += p.poles;
    st.seam_faces += p.seam_faces;
    st.outside_cell += p.outside_cell;
    st.chart_faces += p.chart_faces;
  });
  return true;
}

// ---- Refinement for --max-uv-error ----

// The exact UV of an interior point of face f, unwrapped to lie near `near` (the linear interpolation).
template <class S>
bool exact_near(const Context<S>& cx, size_t f, const Vec3d& p, const Vec3d& n, const Vec2d& near, Vec2d& out) {
  const Sample s = sample_point(cx, p, n, cx.face_ctx.empty() ? FaceContext{} : cx.face_ctx[f], f, false);
  if (s.miss) return false;
  out = Vec2d(s.uv.u, s.uv.v);
  const double period[2] = {cx.surface->u_period(), cx.surface->v_period()};
  const bool defined[2] = {s.uv.u_defined, s.uv.v_defined};
  for (int a = 0; a < 2; ++a) {
    if (!defined[a]) out[a] = near[a];
    if (period[a] > 0) out[a] += std::nearbyint((near[a] - out[a]) / period[a]) * period[a];
  }
  return true;
}

// Tests every face edge's midpoint and each fan triangle's centroid; returns the largest error and fills the marks.
//
// At a pole or on the axis u has no value of its own (the corner carries its face's mean u), so u errors on edges
// and triangles that touch such a corner are not counted: refining there cannot reduce them, and on the surface
// they are errors of zero length. The same for v at corners without a v (a torus's core circle).
template <class S>
double measure(const Context<S>& cx, const Polygons& g, const std::vector<Vec2d>& uv, const std::vector<char>& pole, double tol,
               std::unordered_map<uint64_t, int>& edge_marks) {
  const size_t nf = g.faces();
  std::vector<double> face_err(nf, 0);
  std::vector<std::vector<uint64_t>> local_marks(nf);
  const double uper = cx.surface->u_period();
  auto error = [&](const Vec2d& ex, const Vec2d& lin, char poles) {
    const double eu = (poles & kUndefinedU) ? 0.0 : std::abs(ex[0] - lin[0]);
    const double ev = (poles & kUndefinedV) ? 0.0 : std::abs(ex[1] - lin[1]);
    return std::max(eu, ev);
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 256), [&](const auto& r) {
    for (size_t f = r.begin(); f < r.end(); ++f) {
      const uint32_t b = g.offs[f], e = g.offs[f + 1];
      auto normal = [&](uint32_t k) { return !g.CN.empty() ? g.CN[k] : g.N.empty() ? Vec3d(0, 0, 0) : g.N[g.cv[k]]; };
      double worst = 0;
      bool all = false;
      // A face narrower than the input's own coordinate resolution (twice its area over its longest edge) has no
      // surface to texture that the input could tell from a line: not tested (its edges are, from the faces beside
      // it). Splits of such a sliver next to the axis make slivers as narrow, one more every round, and the
      // refinement never ends (nefertiti: an edge 0.0013 from the axis, slivers 1e-8 wide in a 6-decimal file, stuck at 0.0015).
      {
        Vec3d area(0, 0, 0);
        double longest = 0;
        for (uint32_t k = b; k < e; ++k) {
          const uint32_t k2 = k + 1 < e ? k + 1 : b;
          area += cross(g.P[g.cv[k]] - g.P[g.cv[b]], g.P[g.cv[k2]] - g.P[g.cv[b]]);
          longest = std::max(longest, (g.P[g.cv[k]] - g.P[g.cv[k2]]).norm());
        }
        if (area.norm() <= cx.min_width * longest) continue;
      }
      for (uint32_t k = b; k < e; ++k) {
        const uint32_t k2 = k + 1 < e ? k + 1 : b;
        const Vec3d m = 0.5 * (g.P[g.cv[k]] + g.P[g.cv[k2]]);
        const Vec2d lin = 0.5 * (uv[k] + uv[k2]);
        Vec2d ex;
        if (!exact_near(cx, f, m, unit_or_zero(normal(k) + normal(k2)), lin, ex)) continue;
        const double err = error(ex, lin, pole[k] | pole[k2]);
        worst = std::max(worst, err);
        if (err > tol) local_marks[f].push_back(EdgeKey::of(g.cv[k], g.cv[k2]));
      }
      // Centroids of the fan triangles (the face itself for a triangle).
      for (uint32_t k = b + 1; k + 1 < e; ++k) {
        const Vec3d m = (g.P[g.cv[b]] + g.P[g.cv[k]] + g.P[g.cv[k + 1]]) / 3.0;
        const Vec2d lin = (uv[b] + uv[k] + uv[k + 1]) / 3.0;
        Vec2d ex;
        if (!exact_near(cx, f, m, unit_or_zero(normal(b) + normal(k) + normal(k + 1)), lin, ex)) continue;
        const double err = error(ex, lin, pole[b] | pole[k] | pole[k + 1]);
        worst = std::max(worst, err);
        if (err > tol) all = true;
      }
      if (all) {
        // Split the whole face. A face at a pole whose other corners span a wide angle first has only its edges away
        // from the pole split: halving its spokes would make a child that does not touch the pole, spans as wide an
        // angle at half the distance, and errs as much in u (scale-invariant), a cascade no round ends (measured on
        // nefertiti's split pole: stuck at 0.0034). Once the angle is narrow, the spokes are split too (the v error
        // along them needs it).
        bool touches_pole = false;
        double ulo = 1e300, uhi = -1e300;
        for (uint32_t k = b; k < e; ++k) {
          if (pole[k] & kUndefinedU) touches_pole = true;
          else ulo = std::min(ulo, uv[k][0]), uhi = std::max(uhi, uv[k][0]);
        }
        const bool wide_fan = touches_pole && uper > 0 && uhi - ulo > 0.125 * uper;
        for (uint32_t k = b; k < e; ++k) {
          const uint32_t k2 = k + 1 < e ? k + 1 : b;
          const bool at_pole = (pole[k] & kUndefinedU) || (pole[k2] & kUndefinedU);
          if (!wide_fan || !at_pole) local_marks[f].push_back(EdgeKey::of(g.cv[k], g.cv[k2]));
        }
      }
      face_err[f] = worst;
    }
  });
  double worst = 0;
  for (size_t f = 0; f < nf; ++f) {
    worst = std::max(worst, face_err[f]);
    for (uint64_t key : local_marks[f]) edge_marks.emplace(key, -1);
  }
  return worst;
}

void prepare_normals(const Mesh& mesh, const ProjectOptions& opt, Polygons& g, std::string& used) {
  if (opt.via != Via::Normal) {
    used = "not used (via " + std::string(to_string(opt.via)) + ")";
    return;  // only the normal O-mapping reads normals
  }
  const bool input_ok = opt.normals == NormalSource::Input && (mesh.attrs.vertex_normals || mesh.attrs.corner_normals);
  if (input_ok && mesh.attrs.corner_normals) {
    g.CN = g.attr_cn;
    for (auto& n : g.CN) n = unit_or_zero(n);
    used = "input (per corner)";
    return;
  }
  if (input_ok) {
    g.N = g.attr_vn;
    for (auto& n : g.N) n = unit_or_zero(n);
    used = "input";
    return;
  }
  NormalWeighting w = NormalWeighting::Angle;
  used = "angle";
  if (opt.normals == NormalSource::Area) w = NormalWeighting::Area, used = "area";
  if (opt.normals == NormalSource::Face) w = NormalWeighting::Face, used = "face";
  g.N = vertex_normals(mesh.om, w);
}

// The cuts along the target's seams: on every edge of a face across a seam whose ends lie on different sides, the
// point where its O-mapping leaves the face's side (bisection to 1e-10 of the edge: the side is decided exactly by
// whether the landing point lies on one of the side's triangles). Key -> (t from the lower-index vertex, -1).
template <class S>
std::unordered_map<uint64_t, std::pair<double, int>> seam_cuts(const Context<S>& cx, const Polygons& g,
                                                               std::vector<std::vector<uint64_t>>& own) {
  const S& surf = *cx.surface;
  const double tol = surf.seam_tolerance();
  auto normal = [&](uint32_t k) { return !g.CN.empty() ? g.CN[k] : g.N.empty() ? Vec3d(0, 0, 0) : g.N[g.cv[k]]; };
  auto is_beyond = [&](size_t f, const Vec3d& p, const Vec3d& n) {
    Sample s;
    if (!land(surf, cx.centroid_local, cx.opt->via, p, n, s)) return false;
    return surf.map(s.q, cx.face_ctx[f]).beyond > tol;
  };
  std::vector<std::vector<std::pair<uint64_t, double>>> found(g.faces());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, g.faces(), 64), [&](const auto& r) {
    for (size_t f = r.begin(); f < r.end(); ++f) {
      if (cx.face_ctx[f].anchor < 0) continue;
      const uint32_t b = g.offs[f], e = g.offs[f + 1];
      bool any = false;
      for (uint32_t k = b; k < e; ++k) any |= cx.beyond[k] != 0;
      if (!any) continue;
      for (uint32_t k = b; k < e; ++k) {
        const uint32_t k2 = k + 1 < e ? k + 1 : b;
        if (cx.beyond[k] == cx.beyond[k2]) continue;
        const Vec3d pa = g.P[g.cv[k]], pb = g.P[g.cv[k2]], na = normal(k), nb = normal(k2);
        const bool a_beyond = cx.beyond[k] != 0;
        double lo = 0, hi = 1;  // the side changes between lo and hi (lo on a's side)
        for (int it = 0; it < 34; ++it) {
          const double m = 0.5 * (lo + hi);
          if (is_beyond(f, (1 - m) * pa + m * pb, unit_or_zero((1 - m) * na + m * nb)) == a_beyond) lo = m;
          else hi = m;
        }
        const double t = 0.5 * (lo + hi);
        // The seam through (within 1e-6 of) a corner: that corner is on it, nothing to cut (a cut there would leave
        // a piece of no area).
        if (t < 1e-6 || t > 1 - 1e-6) continue;
        found[f].emplace_back(EdgeKey::of(g.cv[k], g.cv[k2]), g.cv[k] < g.cv[k2] ? t : 1 - t);
      }
    }
  });
  std::unordered_map<uint64_t, std::pair<double, int>> cuts;
  own.assign(g.faces(), {});
  for (size_t f = 0; f < found.size(); ++f)
    for (const auto& [key, t] : found[f]) {
      cuts.emplace(key, std::make_pair(t, -1));
      own[f].push_back(key);
    }
  return cuts;
}

// A face around the axis with no corner on it (a triangle around the pole of a closed scan) would get a u span of more
// than half a turn. It contains the pole: each such face (winds) is split there, the new vertex a pole like any other.
// The split is made in the mesh itself and the split faces read into its soup `g` again: rebuilding the whole mesh
// from a copied soup for two triangles made the projection of a turned 2M-triangle sphere 0.11 -> 1.26 s and its
// peak 351 -> 975 MB. The vertices' sample normals stay those of the faces
// before the split (a recount would weigh the pieces); a new vertex gets the mean of its face's corners'.
void split_at_axis(const Frame& fr, const std::vector<char>& winds, Mesh& mesh, const ProjectOptions& opt, Polygons& g,
                   ProjectReport& rep) {
  std::vector<std::pair<uint32_t, Vec3d>> at;
  for (size_t f = 0; f < winds.size(); ++f) {
    if (!winds[f]) continue;
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    FanNormal fan;  // in the surface's frame
    for (uint32_t k = b; k < e; ++k) fan.add(fr.local(g.P[g.cv[k]]));
    const Vec3d& n = fan.normal();
    const Vec3d l0 = fr.local(g.P[g.cv[b]]);
    if (!(std::abs(n[2]) > 1e-9 * n.norm())) continue;  // parallel to the axis: the axis does not cross it
    const double t = dot(n, l0) / n[2];
    at.emplace_back(static_cast<uint32_t>(f), fr.world(Vec3d(0, 0, t)));
  }
  if (at.empty()) return;
  std::vector<Vec3d> N = std::move(g.N);
  if (!N.empty())
    for (const auto& [f, p] : at) {
      Vec3d n(0, 0, 0);
      for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k) n += N[static_cast<size_t>(g.cv[k])];
      N.push_back(unit_or_zero(n));
    }
  const bool per_corner_normals = !g.CN.empty();
  // (No texcoords this projection makes exist yet: they are made after the last assign, so the split copies none.)
  const size_t faces_before = mesh.om.n_faces();
  const std::vector<int> made = split_faces_at(mesh, g, at);
  // Only the split faces and their pieces read again (a full read was 10 ms of 2M triangles), in the lists' own memory
  // (they were made with room).
  std::vector<uint32_t> changed;
  for (const auto& a : at) changed.push_back(a.first);
  reread_faces(mesh, g, changed, faces_before);
  g.N = std::move(N);
  if (per_corner_normals) prepare_normals(mesh, opt, g, rep.normals_used);
  g.on_axis.assign(g.nv, 0);
  for (int v : made) g.on_axis[static_cast<size_t>(v)] = 1;
  rep.axis_faces_split = at.size();
}

// The corner UVs of a direct projection into the mesh's halfedge texcoords (DirectUVs): the soup `g` released first
// (its arrays are mappings, bulk_vector.h, returned to the kernel), so that the texcoords take the pages just freed.
// Each face's corners are its halfedge loop from halfedge_handle(f), in the soup's order (polygon_soup.h).
template <class S>
void write_direct(Mesh& mesh, Polygons g, Context<S>& cx, const DirectUVs& d) {
  const bool per_corner = S::face_dependent || !g.CN.empty();
  const bool had_uvs = mesh.attrs.corner_uvs;  // a miss keeps the input's UV; (0, 0) when it had none
  g = Polygons();
  cx.face_ctx = {};
  PolyMesh& om = mesh.om;
  request_corner_uvs(om);
  mesh.attrs.corner_uvs = true;
  request_attributes(mesh);
  if (om.n_halfedges() == 0) return;
  Vec2d* const tex = om.property(om.halfedge_texcoords2D_pph()).data_vector().data();
  const BulkVector<Stored>& samples = cx.vertex_samples;
  const size_t nf = om.n_faces();
  parallel_each(
      d.odd.size(),
      [&](size_t blk) {
        uint32_t k = d.first_corner[blk];
        auto odd = d.odd[blk].begin();
        const auto odd_end = d.odd[blk].end();
        for (size_t f = blk * DirectUVs::kFaces; f < std::min(nf, (blk + 1) * DirectUVs::kFaces); ++f) {
          const OpenMesh::HalfedgeHandle h0 = om.halfedge_handle(OpenMesh::FaceHandle(static_cast<int>(f)));
          OpenMesh::HalfedgeHandle h = h0;
          do {
            const Stored& sk = samples[per_corner ? k : static_cast<size_t>(om.to_vertex_handle(h).idx())];
            if (odd != odd_end && odd->first == k) tex[h.idx()] = (odd++)->second;
            else if (!sk.miss) tex[h.idx()] = Vec2d(sk.u, sk.v);
            else if (!had_uvs) tex[h.idx()] = Vec2d(0, 0);
            ++k;
            h = om.next_halfedge_handle(h);
          } while (h != h0);
        }
      },
      1);
  cx.vertex_samples = {};
}

template <class S>
void project_with(const S& surface, Mesh& mesh, const ProjectOptions& opt, ProjectReport& rep, double min_width, Polygons g) {
  Context<S> cx;
  cx.surface = &surface, cx.opt = &opt, cx.centroid_local = surface.frame.local(rep.centroid), cx.min_width = min_width;
  // Direct: when no later step reads the corner UVs again (no refinement, no target charts), the last assign keeps
  // only the corners whose UV is not their sample's, and write_direct writes them all into the mesh after the soup
  // is released (DirectUVs).
  DirectUVs direct_uvs;
  DirectUVs* const direct = !S::has_charts && !(opt.max_uv_error > 0) ? &direct_uvs : nullptr;
  prepare_normals(mesh, opt, g, rep.normals_used);
  rep.faces_before = g.faces();
  std::vector<Vec2d> uv;
  std::vector<char> pole;
  AssignStats st;
  bool soup_is_mesh = true;  // false once a cut or a refinement made faces the mesh does not have (then rebuilt)
  try {
    std::vector<char> winds;
    if (!assign(cx, g, uv, pole, st, &winds, direct)) {  // faces around the axis: nothing written yet
      split_at_axis(surface.frame, winds, mesh, opt, g, rep);
      st = AssignStats{};
      assign(cx, g, uv, pole, st, nullptr, direct);
    }
    if constexpr (S::has_charts) {
      // Faces across a seam of the target: cut along it (the seam found on each crossing edge by bisection), so
      // each piece lies on one side; a few rounds for faces the seam crosses more than once.
      for (int round = 0; round < 3 && opt.split_target_seams && st.chart_faces > 0; ++round) {
        std::vector<std::vector<uint64_t>> own;
        std::unordered_map<uint64_t, std::pair<double, int>> cuts = seam_cuts(cx, g, own);
        if (cuts.empty()) break;
        size_t split_now = 0;
        g = cut_faces(g, cuts, own, split_now);
        soup_is_mesh = false;
        cx.cut_vertex.resize(g.nv, 0);
        for (const auto& [key, cut] : cuts) cx.cut_vertex[static_cast<size_t>(cut.second)] = 1;
        rep.target_seam_faces_split += split_now;
        st = AssignStats{};
        assign(cx, g, uv, pole, st);  // (the soup changed even when no face was split: vertices on its edges)
        if (split_now == 0) break;
      }
    }
    if (opt.max_uv_error > 0) {
      std::unordered_map<uint64_t, int> marks;
      const RefineStop stop = refine_until<Polygons>(
          RefineLimits{opt.max_faces, opt.max_rounds}, rep.refine_rounds, RefineStop::Tolerance,
          [&] {
            marks.clear();
            rep.max_uv_error = measure(cx, g, uv, pole, opt.max_uv_error, marks);
            return !marks.empty();
          },
          [&] { return std::optional<Polygons>(split(g, marks)); },
          [](const Polygons& next) { return static_cast<double>(next.faces()); },
          [&](Polygons&& next) {
            g = std::move(next);
            soup_is_mesh = false;
            if (opt.progress) opt.progress(rep.refine_rounds + 1, g.faces());
            st = AssignStats{};
            assign(cx, g, uv, pole, st);
          });
      rep.stop_reason = stop_reason(stop);
      rep.refine_capped = !target_met(stop);
    }
  } catch (const MeshError& e) {
    throw MeshError(mesh.source, e.diagnostic().message);
  }
  rep.faces_after = g.faces();
  rep.samples = (S::face_dependent || !g.CN.empty()) ? g.cv.size() : g.nv;
  rep.corners = g.cv.size();
  rep.misses = cx.counts.misses;
  rep.misses_mapped_by_surface = cx.counts.fallbacks;
  rep.misses_kept = cx.counts.kept;
  rep.outside = st.outside;
  rep.pole_corners = st.poles;
  rep.seam_faces = st.seam_faces;
  rep.box_faces_outside_cell = st.outside_cell;
  rep.target_seam_faces = st.chart_faces;  // after any cuts: the faces still evaluated by an extension
  rep.zero_normals = st.zero_normals;
  rep.distance_max = cx.counts.dist_max;
  rep.distance_mean = cx.counts.distances ? cx.counts.dist_sum / cx.counts.distances : 0;

  if (!soup_is_mesh) {
    // Crease, corner and hole tags follow the splits (a subdivision cage stays a valid cage).
    mesh = to_mesh(mesh, g, uv, rep.warnings);
  } else if (direct) {
    write_direct(mesh, std::move(g), cx, direct_uvs);
  } else {
    // The samples are done with: released before the corner UVs are written (the projection's memory peak).
    cx.vertex_samples = {};
    cx.face_ctx = {};
    cx.landed = {};
    pole = {};
    mesh.attrs.corner_uvs = true;
    request_attributes(mesh);
    PolyMesh& om = mesh.om;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, om.n_faces(), 4096), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t f = r.begin(); f < r.end(); ++f) {
        uint32_t k = g.offs[f];
        for (auto h : om.fh_range(OpenMesh::FaceHandle(static_cast<int>(f)))) om.set_texcoord2D(h, uv[k++]);
      }
    });
  }
}

}  // namespace

ProjectReport project_mesh(Mesh& mesh, const ProjectOptions& opt) {
  if (mesh.om.n_faces() == 0) throw MeshError(mesh.source, "the mesh has no faces to map");
  ProjectReport rep;
  // The faces as flat corner lists, once, for the centroid and the mapping (with each corner's halfedge: where the
  // UVs go when no later step reads them again; dropped in project_with otherwise).
  Polygons g = from_mesh(mesh);
  const Centroid cen = faces_centroid(g.P, g.nv, g.offs.data(), g.faces(), g.cv.data(), mesh.om.n_halfedges());
  rep.centroid = opt.centroid.value_or(cen.point);
  rep.centroid_is_volume = !opt.centroid && cen.volume;
  // The input's coordinate resolution, once: the fit's pole tolerance and --max-uv-error's narrowest tested face.
  const std::optional<double> resolution = opt.max_uv_error > 0 ? std::optional<double>(coordinate_resolution(mesh.om)) : std::nullopt;
  rep.surface = fit_surface(mesh.om, opt, cen.point, resolution);
  double min_width = 0;
  if (resolution) {
    const auto [lo, hi] = parallel_bounds(mesh.om.n_vertices(), [&](size_t i) { return mesh.om.point(OpenMesh::VertexHandle(static_cast<int>(i))); });
    min_width = std::min(*resolution, 1e-6 * (hi - lo).norm());
  }
  std::visit([&](const auto& s) { project_with(s, mesh, opt, rep, min_width, std::move(g)); }, rep.surface);
  return rep;
}

}  // namespace texmap
