#include "tessellate_patches.h"

#include "mapping/patch/ngon_layout.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_soup.h"
#include "mesh/normals.h"

#include "mapping/patch/bfr_types.h"
#include "mapping/refine/refine_loop.h"
#include <opensubdiv/bfr/tessellation.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

namespace texmap {

namespace Bfr = OpenSubdiv::Bfr;

namespace {


struct Rates {
  std::vector<int> edge;                  // per edge of the set
  std::vector<std::array<int, 2>> inner;  // per face: u and v (quads), or one rate (other faces: [0])
};

// One face's tessellation pattern with the current rates.
struct Pattern {
  int n = 0, nb = 0;
  std::vector<int> outer;  // rate of each edge
  std::vector<double> st;  // 2 per coordinate
  std::vector<int> facets; // corner lists: facet q is [foff[q], foff[q+1])
  std::vector<int> foff{0};
  size_t num_facets() const { return foff.size() - 1; }
  int start(int k) const {
    int s = 0;
    for (int j = 0; j < k; ++j) s += outer[j];
    return s;
  }
};

class Tessellator {
 public:
  Tessellator(const PatchSet& set, const TessellateOptions& opt) : set_(set), opt_(opt) {
    int nmax = 0;
    for (size_t f = 0; f < set.num_faces(); ++f) nmax = std::max(nmax, set.face_size(f));
    for (int n = 0; n <= nmax; ++n) layouts_.emplace_back(set.scheme(), std::max(n, 3));
  }

  const NGonLayout& layout(size_t f) const { return layouts_[set_.face_size(f)]; }

  Pattern pattern(size_t f, const Rates& r) const {
    Pattern p;
    p.n = set_.face_size(f);
    p.outer.resize(p.n);
    std::vector<int> rates(p.n + 2);
    for (int k = 0; k < p.n; ++k) rates[k] = p.outer[k] = r.edge[set_.face_edge(f, k)];
    int nr = p.n;
    rates[nr++] = r.inner[f][0];
    if (p.n == 4) rates[nr++] = r.inner[f][1];
    Bfr::Tessellation::Options o;
    o.SetFacetSize(opt_.quads ? 4 : 3);
    o.PreserveQuads(opt_.quads);
    const Bfr::Tessellation tess(parameterization(set_.scheme(), p.n), nr, rates.data(), o);
    p.nb = tess.GetNumBoundaryCoords();
    p.st.resize(2 * tess.GetNumCoords());
    tess.GetCoords(p.st.data());
    const int fs = tess.GetFacetSize();
    std::vector<int> raw(static_cast<size_t>(fs) * tess.GetNumFacets());
    tess.GetFacets(raw.data());
    p.facets.reserve(raw.size());
    p.foff.reserve(tess.GetNumFacets() + 1);
    for (size_t q = 0; q < raw.size(); q += fs) {
      for (int k = 0; k < fs; ++k)
        if (raw[q + k] >= 0) p.facets.push_back(raw[q + k]);  // a triangle among quads has -1 last
      p.foff.push_back(static_cast<int>(p.facets.size()));
    }
    return p;
  }

  // UV at st of face f, with its Jacobian columns d(uv)/ds, d(uv)/dt.
  Vec2d uv_at(size_t f, const double st[2], Vec2d& J0, Vec2d& J1) const {
    if (opt_.face_varying_uv) return set_.face_varying_uv(f, st, &J0, &J1);
    const AtlasTile& t = opt_.atlas->tiles[f];
    Vec2d xs, xt;
    const Vec2d x = layout(f).to_layout(st, &xs, &xt);
    const double w = t.u1 - t.u0, h = t.v1 - t.v0;
    J0 = Vec2d(w * xs[0], h * xs[1]);
    J1 = Vec2d(w * xt[0], h * xt[1]);
    return t.map(x[0], x[1]);
  }

  // The point between domain points (weights w), through the n-gon layout where (s, t) is discontinuous.
  void between(size_t f, const double* const pts[], const double w[], int n, double out[2]) const {
    const NGonLayout& L = layout(f);
    if (L.identity()) {
      out[0] = out[1] = 0;
      for (int i = 0; i < n; ++i) out[0] += w[i] * pts[i][0], out[1] += w[i] * pts[i][1];
      return;
    }
    Vec2d x(0, 0);
    for (int i = 0; i < n; ++i) x += w[i] * L.to_layout(pts[i]);
    L.to_domain(x, out);
  }

  // Local UV spacing of face f's tessellation: its UV extent over its largest rate.
  double uv_spacing(size_t f, const Pattern& p, const Rates& r) const {
    int rmax = std::max(r.inner[f][0], r.inner[f][1]);
    for (int k = 0; k < p.n; ++k) rmax = std::max(rmax, p.outer[k]);
    double c[2];
    parameterization(set_.scheme(), p.n).GetCenterCoord(c);
    Vec2d J0(0, 0), J1(0, 0);
    uv_at(f, c, J0, J1);
    return std::max(J0.norm(), J1.norm()) / std::max(rmax, 1);
  }

  // The surface point tessellated: the limit (or Bezier) point, displaced when asked.
  Vec3d target(size_t f, const double st[2], double spacing, LimitSample& s) const {
    set_.evaluate(f, st, s);
    if (!opt_.displacement) return s.P;
    Vec2d J0(0, 0), J1(0, 0);
    const Vec2d uv = uv_at(f, st, J0, J1);
    return s.P + opt_.displacement(uv, spacing, s) * s.unit_normal();
  }

  struct FaceError {
    std::vector<double> edge;  // per face edge
    double inner[2] = {0, 0};
    double max = 0;
    size_t evaluations = 0;
  };

  FaceError measure(size_t f, const Rates& r) const {
    const Pattern p = pattern(f, r);
    FaceError e;
    e.edge.assign(p.n, 0);
    const size_t nc = p.st.size() / 2;
    const double spacing = opt_.displacement ? uv_spacing(f, p, r) : 0;
    std::vector<Vec3d> T(nc);
    LimitSample s;
    for (size_t i = 0; i < nc; ++i) T[i] = target(f, &p.st[2 * i], spacing, s);
    e.evaluations = nc;
    // Boundary coordinate -> the face edge it lies on (a corner: the edge it starts).
    std::vector<int> edge_of(p.nb);
    std::vector<char> corner(p.nb, 0);
    for (int k = 0, i = 0; k < p.n; ++k)
      for (int j = 0; j < p.outer[k]; ++j) corner[i] = j == 0, edge_of[i++] = k;
    auto boundary_segment = [&](int a, int b) -> int {  // the edge a boundary segment lies on, or -1
      if (a >= p.nb || b >= p.nb) return -1;
      if (b == a + 1 || (a == p.nb - 1 && b == 0)) return edge_of[a];
      if (a == b + 1 || (b == p.nb - 1 && a == 0)) return edge_of[b];
      return -1;
    };
    // An error seen near the boundary counts against the edges there too: the spacing of a transition facet along
    // the edge is the edge's rate, which no interior rate can change.
    auto charge_edges = [&](int c, double err) {
      if (c >= p.nb) return;
      e.edge[edge_of[c]] = std::max(e.edge[edge_of[c]], err);
      if (corner[c]) {
        const int prev = (edge_of[c] + p.n - 1) % p.n;
        e.edge[prev] = std::max(e.edge[prev], err);
      }
    };
    auto charge_inner = [&](int slot, double err) {
      if (slot < 0 || p.n == 4) {
        if (slot <= 0) e.inner[0] = std::max(e.inner[0], err);
        if (slot != 0 && p.n == 4) e.inner[1] = std::max(e.inner[1], err);
      } else {
        e.inner[0] = std::max(e.inner[0], err);
      }
    };
    for (size_t q = 0; q < p.num_facets(); ++q) {
      const int* c = &p.facets[p.foff[q]];
      const int m_c = p.foff[q + 1] - p.foff[q];
      for (int k = 0; k < m_c; ++k) {
        const int a = c[k], b = c[(k + 1) % m_c];
        const int seg = boundary_segment(a, b);
        if (a > b && seg < 0) continue;  // interior edges are shared by two facets: test once
        const double* ends[2] = {&p.st[2 * a], &p.st[2 * b]};
        const double half[2] = {0.5, 0.5};
        double m[2];
        between(f, ends, half, 2, m);
        const double err = (target(f, m, spacing, s) - 0.5 * (T[a] + T[b])).norm();
        ++e.evaluations;
        e.max = std::max(e.max, err);
        if (seg >= 0) {
          e.edge[seg] = std::max(e.edge[seg], err);
          continue;
        }
        // Against the interior rate of each direction the edge has a fair share of (a diagonal: both).
        const double ds = std::abs(p.st[2 * a] - p.st[2 * b]), dt = std::abs(p.st[2 * a + 1] - p.st[2 * b + 1]);
        if (ds >= 0.5 * dt) charge_inner(0, err);
        if (dt >= 0.5 * ds) charge_inner(1, err);
        charge_edges(a, err);
        charge_edges(b, err);
      }
      // The centroid (a quad's bilinear centre) against the mean of the corners.
      const double* corners[4];
      double w[4];
      Vec3d mean(0, 0, 0);
      for (int k = 0; k < m_c; ++k) corners[k] = &p.st[2 * c[k]], w[k] = 1.0 / m_c, mean += T[c[k]] / m_c;
      double m[2];
      between(f, corners, w, m_c, m);
      const double err = (target(f, m, spacing, s) - mean).norm();
      ++e.evaluations;
      e.max = std::max(e.max, err);
      charge_inner(-1, err);
      for (int k = 0; k < m_c; ++k) charge_edges(c[k], err);
    }
    return e;
  }

 private:
  const PatchSet& set_;
  const TessellateOptions& opt_;
  std::vector<NGonLayout> layouts_;  // by face size
};

// Facet q's corners with repeats of one output point removed (a collapsed edge maps several coordinates to one
// vertex): their number, and the coordinates kept in `out` (when given).
int distinct_corners(const std::vector<size_t>& id, const Pattern& p, size_t q, int* out) {
  int n = 0;
  size_t seen[8];
  for (int k = p.foff[q]; k < p.foff[q + 1]; ++k) {
    const size_t v = id[p.facets[k]];
    bool dup = false;
    for (int j = 0; j < n; ++j) dup = dup || seen[j] == v;
    if (dup) continue;
    seen[n] = v;
    if (out) out[n] = p.facets[k];
    ++n;
  }
  return n;
}

// About how many triangles the rates make (each face: its interior grid, two triangles per cell; the transitions add
// about the same again at most), to refuse or stop before running out of memory.
double estimated_faces(const PatchSet& set, const std::vector<int>& edge, const std::vector<std::array<int, 2>>& inner) {
  double n = 0;
  for (size_t f = 0; f < set.num_faces(); ++f) {
    if (!set.face_has_surface(f)) continue;
    const int k = set.face_size(f);
    double outer = 0;
    for (int j = 0; j < k; ++j) outer += edge[set.face_edge(f, j)];
    const double in = k == 4 ? 2.0 * inner[f][0] * inner[f][1] : (k == 3 ? 1.0 : 2.0 * k / 4) * inner[f][0] * inner[f][0];
    n += in + outer;
  }
  return n;
}

int grown(int r, double err, double tol, int max_rate) {
  const double want = std::ceil(r * std::sqrt(err / tol) * 1.1);
  return static_cast<int>(std::min<double>(max_rate, std::max<double>(r + 1, want)));
}

// Rates: uniform (--rate), or grown round by round where the test points are over the tolerance.
Rates choose_rates(const PatchSet& set, const Tessellator& tz, const TessellateOptions& opt, TessellateReport& rep) {
  const size_t nf = set.num_faces();
  Rates r;
  const int r0 = opt.tolerance > 0 ? opt.min_rate : opt.rate;
  r.edge.assign(set.num_edges(), r0);
  r.inner.assign(nf, {r0, r0});
  std::vector<Tessellator::FaceError> err(nf);
  std::vector<char> dirty(nf, 1);
  std::atomic<size_t> evals{0};
  auto measure_dirty = [&]() {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 16), [&](const tbb::blocked_range<size_t>& b) {
      size_t local = 0;
      for (size_t f = b.begin(); f < b.end(); ++f)
        if (dirty[f] && set.face_has_surface(f)) {
          err[f] = tz.measure(f, r);
          local += err[f].evaluations;
        }
      evals += local;
    });
  };
  const double estimate = opt.tolerance <= 0 ? estimated_faces(set, r.edge, r.inner) : 0;
  if (estimate > static_cast<double>(opt.max_faces))
    throw UsageError(field("TessellateOptions::rate") + " " + std::to_string(opt.rate) + " would make about " +
                     std::to_string(static_cast<long long>(estimate)) + " faces, more than the limit of " +
                     std::to_string(opt.max_faces) + " (raise " + field("TessellateOptions::max_faces") + " if you mean it)");
  measure_dirty();
  if (opt.tolerance > 0) {
    const double tol = opt.tolerance;
    Rates next;       // what the failing test points ask for
    size_t over = 0;  // faces over the tolerance
    const RefineStop stop = refine_until<Rates>(
        RefineLimits{opt.max_faces, opt.max_rounds}, rep.rounds, RefineStop::Tolerance,
        [&] {
          next = r;
          over = 0;
          for (size_t f = 0; f < nf; ++f) {
            const auto& e = err[f];
            if (!(e.max > tol)) continue;
            ++over;
            for (int k = 0; k < set.face_size(f); ++k) {
              if (!(e.edge[k] > tol)) continue;
              const int id = set.face_edge(f, k);
              next.edge[id] = std::max(next.edge[id], grown(r.edge[id], e.edge[k], tol, opt.max_rate));
            }
            for (int k = 0; k < 2; ++k)
              if (e.inner[k] > tol) next.inner[f][k] = grown(r.inner[f][k], e.inner[k], tol, opt.max_rate);
          }
          return over > 0;
        },
        [&]() -> std::optional<Rates> {
          bool changed = false;
          for (size_t f = 0; f < nf; ++f) {
            bool d = next.inner[f] != r.inner[f];
            for (int k = 0; k < set.face_size(f); ++k) d = d || next.edge[set.face_edge(f, k)] != r.edge[set.face_edge(f, k)];
            dirty[f] = d;
            changed = changed || d;
          }
          if (!changed) return std::nullopt;  // every failing rate is at the maximum rate
          return std::move(next);
        },
        [&](const Rates& n) { return estimated_faces(set, n.edge, n.inner); },
        [&](Rates&& n) {
          r = std::move(n);
          measure_dirty();
          if (opt.progress) opt.progress(rep.rounds + 1, over);
        });
    rep.stop_reason = stop_reason(stop);
    rep.tolerance_reached = target_met(stop);
    rep.stopped_at_max_faces = stop == RefineStop::FaceLimit;
  }
  rep.evaluations = evals;
  for (size_t f = 0; f < nf; ++f) rep.max_error = std::max(rep.max_error, err[f].max);
  err.clear();
  err.shrink_to_fit();

  return r;
}

// The points of every face at those rates (shared ids for cage vertices and edge points, then each face's
// interior points; each evaluated once, by its owner), as a soup with per-coordinate derivatives.
struct TessellatedPoints {
  MeshSoup soup;
  std::vector<Vec3d> du, dv, ou, ov;  // per face coordinate (when derivatives / frames)
  std::vector<int> base_face;         // per facet
  size_t facets = 0;
};

TessellatedPoints assemble_points(const PatchSet& set, const Tessellator& tz, const Rates& r, const TessellateOptions& opt,
                                  const std::string& source, TessellateReport& rep) {
  const size_t nf = set.num_faces();
  TessellatedPoints pts;
  MeshSoup& soup = pts.soup;
  std::vector<int>& out_base_face = pts.base_face;
  std::vector<Vec3d>&du = pts.du, &dv = pts.dv, &ou = pts.ou, &ov = pts.ov;
  // ---- The output: shared ids for cage vertices and edge points, then each face's interior points. ----
  const size_t nv = set.num_vertices(), ne = set.num_edges();
  std::vector<size_t> edge_base(ne + 1, 0);
  for (size_t e = 0; e < ne; ++e) edge_base[e + 1] = edge_base[e] + (set.edge_collapsed(e) ? 0 : r.edge[e] - 1);
  rep.min_edge_rate = ne ? *std::min_element(r.edge.begin(), r.edge.end()) : 0;
  rep.max_edge_rate = ne ? *std::max_element(r.edge.begin(), r.edge.end()) : 0;
  double rate_sum = 0;
  for (int x : r.edge) rate_sum += x;
  rep.mean_edge_rate = ne ? rate_sum / ne : 0;

  // Pass 1 (per face): the pattern, the id of every coordinate, and how many facets survive (a collapsed edge makes
  // some degenerate).
  struct FaceOut {
    Pattern p;
    std::vector<size_t> id;  // per coordinate
    size_t facets = 0, corners = 0;  // kept (corners repeated by a collapsed edge removed)
  };
  std::vector<FaceOut> fo(nf);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 16), [&](const tbb::blocked_range<size_t>& b) {
    for (size_t f = b.begin(); f < b.end(); ++f)
      if (set.face_has_surface(f)) fo[f].p = tz.pattern(f, r);  // a hole keeps an empty pattern: no points, no facets
  });
  std::vector<size_t> face_base(nf + 1, 0), coord_base(nf + 1, 0), facet_base(nf + 1, 0), corner_base(nf + 1, 0);
  for (size_t f = 0; f < nf; ++f) {
    face_base[f + 1] = face_base[f] + (fo[f].p.st.size() / 2 - fo[f].p.nb);
    coord_base[f + 1] = coord_base[f] + fo[f].p.st.size() / 2;
  }
  const size_t interior0 = nv + edge_base[ne];
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 16), [&](const tbb::blocked_range<size_t>& b) {
    for (size_t f = b.begin(); f < b.end(); ++f) {
      FaceOut& o = fo[f];
      const Pattern& p = o.p;
      const size_t nc = p.st.size() / 2;
      if (nc == 0) continue;  // a face without surface
      o.id.resize(nc);
      int i = 0;
      for (int k = 0; k < p.n; ++k) {
        const int e = set.face_edge(f, k);
        const bool rev = set.face_edge_reversed(f, k), col = set.edge_collapsed(e);
        o.id[i++] = static_cast<size_t>(set.face_vertex(f, k));
        for (int j = 0; j < p.outer[k] - 1; ++j)
          o.id[i++] = col ? static_cast<size_t>(set.face_vertex(f, k))
                          : nv + edge_base[e] + static_cast<size_t>(rev ? p.outer[k] - 2 - j : j);
      }
      for (size_t c = p.nb; c < nc; ++c) o.id[c] = interior0 + face_base[f] + (c - p.nb);
      for (size_t q = 0; q < p.num_facets(); ++q) {
        const int kept = distinct_corners(o.id, p, q, nullptr);
        if (kept >= 3) ++o.facets, o.corners += kept;
      }
    }
  });
  for (size_t f = 0; f < nf; ++f) {
    facet_base[f + 1] = facet_base[f] + fo[f].facets;
    corner_base[f + 1] = corner_base[f] + fo[f].corners;
  }
  rep.collapsed_facets = 0;
  for (size_t f = 0; f < nf; ++f) rep.collapsed_facets += fo[f].p.num_facets() - fo[f].facets;
  const size_t nout = interior0 + face_base[nf], ncoords = coord_base[nf], nfacets = facet_base[nf];
  const size_t ncorners = corner_base[nf];
  // The owner of a point is the first face that has it: it alone writes the point (no race), unless a
  // displacement is averaged over the faces (below).
  std::vector<uint32_t> owner(nout, std::numeric_limits<uint32_t>::max());
  for (size_t f = nf; f-- > 0;)
    for (size_t id : fo[f].id) owner[id] = static_cast<uint32_t>(f);

  soup.file = source;
  soup.positions.resize(nout);
  soup.vertex_normals.resize(nout);
  soup.uv_pool.resize(ncoords);  // one UV per face coordinate: corners index them
  soup.corner_vertex.assign(ncorners, 0);
  soup.corner_uv.assign(ncorners, 0);
  soup.face_offsets.resize(nfacets + 1);
  du.resize(opt.derivatives ? ncoords : 0), dv.resize(du.size());
  ou.resize(opt.frames ? ncoords : 0), ov.resize(ou.size());
  out_base_face.resize(nfacets);
  // Displaced points shared by several faces: each face's own target, summed afterwards.
  std::vector<Vec3d> shared_sum(opt.displacement ? nout : 0, Vec3d(0, 0, 0));
  std::vector<std::vector<std::pair<size_t, Vec3d>>> shared_parts(opt.displacement ? nf : 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 16), [&](const tbb::blocked_range<size_t>& b) {
    for (size_t f = b.begin(); f < b.end(); ++f) {
      const FaceOut& o = fo[f];
      const Pattern& p = o.p;
      const size_t nc = p.st.size() / 2;
      if (nc == 0) continue;  // a face without surface
      const double spacing = opt.displacement ? tz.uv_spacing(f, p, r) : 0;
      for (size_t c = 0; c < nc; ++c) {
        LimitSample s;
        const Vec3d T = tz.target(f, &p.st[2 * c], spacing, s);
        Vec2d J0(0, 0), J1(0, 0);
        const size_t k = coord_base[f] + c;
        soup.uv_pool[k] = tz.uv_at(f, &p.st[2 * c], J0, J1);
        if (opt.derivatives) du[k] = s.Du, dv[k] = s.Dv;
        if (opt.frames) {
          // [Du Dv] = [O_u O_v] J, J = [J0 J1]: O_u = (Du J1.v - Dv J0.v) / det, O_v = (Dv J0.u - Du J1.u) / det.
          const double det = J0[0] * J1[1] - J1[0] * J0[1];
          if (det != 0 && std::isfinite(det)) {
            ou[k] = (s.Du * J1[1] - s.Dv * J0[1]) / det;
            ov[k] = (s.Dv * J0[0] - s.Du * J1[0]) / det;
          } else {
            ou[k] = ov[k] = Vec3d(0, 0, 0);
          }
        }
        const size_t id = o.id[c];
        if (owner[id] == f) {
          soup.positions[id] = T;
          soup.vertex_normals[id] = s.unit_normal();
        }
        if (opt.displacement && c < static_cast<size_t>(p.nb)) shared_parts[f].emplace_back(id, T);
      }
      size_t qi = facet_base[f], ci = corner_base[f];
      int kept_c[8];
      for (size_t q = 0; q < p.num_facets(); ++q) {
        const int kept = distinct_corners(o.id, p, q, kept_c);
        if (kept < 3) continue;
        out_base_face[qi] = static_cast<int>(f);
        soup.face_offsets[qi + 1] = static_cast<uint32_t>(ci + kept);
        ++qi;
        for (int k = 0; k < kept; ++k) {
          soup.corner_vertex[ci] = static_cast<int64_t>(o.id[kept_c[k]]);
          soup.corner_uv[ci] = static_cast<int64_t>(coord_base[f] + kept_c[k]);
          ++ci;
        }
      }
    }
  });
  soup.face_offsets[0] = 0;
  if (opt.displacement) {  // points on shared edges and vertices: the mean of their faces' displaced points
    std::vector<int> count(nout, 0);
    for (const auto& parts : shared_parts)
      for (const auto& [id, T] : parts) shared_sum[id] += T, ++count[id];
    for (size_t id = 0; id < nout; ++id)
      if (count[id] > 1) soup.positions[id] = shared_sum[id] / count[id];
  }
  // Points no face with a surface has (cage vertices and edge points of holes only): dropped, the rest renumbered.
  if (std::find(owner.begin(), owner.end(), std::numeric_limits<uint32_t>::max()) != owner.end()) {
    std::vector<int64_t> new_id(nout, -1);
    size_t n = 0;
    for (size_t id = 0; id < nout; ++id)
      if (owner[id] != std::numeric_limits<uint32_t>::max()) {
        new_id[id] = static_cast<int64_t>(n);
        soup.positions[n] = soup.positions[id];
        soup.vertex_normals[n] = soup.vertex_normals[id];
        ++n;
      }
    soup.positions.resize(n);
    soup.vertex_normals.resize(n);
    for (int64_t& v : soup.corner_vertex) v = new_id[static_cast<size_t>(v)];
  }
  for (const Vec3d& n : soup.vertex_normals) rep.degenerate_normals += n == Vec3d(0, 0, 0);
  fo.clear();
  fo.shrink_to_fit();
  pts.facets = nfacets;
  return pts;
}

// The OpenMesh mesh of the points, with each corner's derivatives and frame on its halfedge.
PatchTessellation build_output(TessellatedPoints&& pts, const TessellateOptions& opt, const std::string& source,
                               TessellateReport& rep) {
  MeshSoup& soup = pts.soup;
  const std::vector<Vec3d>&du = pts.du, &dv = pts.dv, &ou = pts.ou, &ov = pts.ov;
  const size_t nfacets = pts.facets;
  // Corner attributes per halfedge afterwards: keep each corner's face coordinate and position to match them.
  BulkVector<int64_t> corner_coord;
  if (opt.derivatives || opt.frames) corner_coord = soup.corner_uv;
  const std::vector<Vec3d> positions = (opt.derivatives || opt.frames) ? soup.positions : std::vector<Vec3d>();
  const std::vector<int64_t> cv = (opt.derivatives || opt.frames) ? std::vector<int64_t>(soup.corner_vertex.begin(), soup.corner_vertex.end()) : std::vector<int64_t>();
  const std::vector<uint32_t> offs = (opt.derivatives || opt.frames) ? soup.face_offsets : std::vector<uint32_t>();
  Warnings w;  // (a tessellation is manifold: build_mesh finds nothing to warn of)
  // Constructed in place: OpenMesh meshes copy rather than move.
  PatchTessellation out{build_mesh(std::move(soup), w), {}, {}, {}, {}};
  out.mesh.source = source;
  out.base_face = std::move(pts.base_face);
  PolyMesh& om = out.mesh.om;
  if (om.n_faces() != nfacets) throw MeshError(source, "internal: the tessellation lost faces while building the mesh");
  if (opt.derivatives || opt.frames) {
    const size_t nh = om.n_halfedges();
    if (opt.derivatives) out.mesh.corner_du.assign(nh, Vec3d(0, 0, 0)), out.mesh.corner_dv.assign(nh, Vec3d(0, 0, 0));
    if (opt.frames) out.corner_Ou.assign(nh, Vec3d(0, 0, 0)), out.corner_Ov.assign(nh, Vec3d(0, 0, 0));
    // Matched by position: build_mesh may give faces on non-manifold edges their own vertex copies.
    for (auto f : om.faces()) {
      const size_t b = offs[f.idx()], e = offs[f.idx() + 1];
      for (auto h : om.fh_range(f)) {
        const Vec3d& P = om.point(om.to_vertex_handle(h));
        size_t m = b;
        while (m + 1 < e && !(positions[cv[m]] == P)) ++m;
        const size_t k = static_cast<size_t>(corner_coord[m]);
        if (opt.derivatives) out.mesh.corner_du[h.idx()] = du[k], out.mesh.corner_dv[h.idx()] = dv[k];
        if (opt.frames) out.corner_Ou[h.idx()] = ou[k], out.corner_Ov[h.idx()] = ov[k];
      }
    }
  }
  out.mesh.attrs.corner_derivatives = opt.derivatives && !opt.displacement;
  if (opt.displacement) {  // the limit's normals and derivatives describe the undisplaced surface: recompute normals
    out.mesh.corner_du.clear();
    out.mesh.corner_dv.clear();
    const std::vector<Vec3d> vn = vertex_normals(om, NormalWeighting::Angle);
    for (auto v : om.vertices()) om.set_normal(v, vn[v.idx()]);
  }
  rep.faces_out = om.n_faces();
  rep.vertices_out = om.n_vertices();
  return out;
}

}  // namespace

PatchTessellation tessellate_patches(const PatchSet& set, const TessellateOptions& opt, const std::string& source) {
  const size_t nf = set.num_faces();
  if (!opt.face_varying_uv && (!opt.atlas || opt.atlas->tiles.size() != nf))
    throw UsageError("internal: patch UVs need one atlas tile per face");
  if (opt.face_varying_uv && !set.has_face_varying_uv()) throw MeshError(source, "the input has no face-varying UVs");
  if (opt.tolerance <= 0 && opt.rate < 1) throw UsageError(field("TessellateOptions::rate") + " must be at least 1");
  if (opt.tolerance > 0 && (opt.min_rate < 1 || opt.max_rate < opt.min_rate))
    throw UsageError(field("TessellateOptions::min_rate") + " must be at least 1 and at most " + field("TessellateOptions::max_rate"));
  TessellateReport rep;
  rep.faces_in = nf;
  for (size_t f = 0; f < nf; ++f) rep.faces_without_surface += !set.face_has_surface(f);
  rep.tolerance = opt.tolerance;
  const Tessellator tz(set, opt);
  const auto t_start = std::chrono::steady_clock::now();
  const Rates r = choose_rates(set, tz, opt, rep);
  const auto t_rates = std::chrono::steady_clock::now();
  TessellatedPoints pts = assemble_points(set, tz, r, opt, source, rep);
  const auto t_points = std::chrono::steady_clock::now();
  PatchTessellation out = build_output(std::move(pts), opt, source, rep);
  const auto t_end = std::chrono::steady_clock::now();
  auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  rep.seconds_rates = sec(t_start, t_rates);
  rep.seconds_points = sec(t_rates, t_points);
  rep.seconds_mesh = sec(t_points, t_end);
  out.report = rep;
  return out;
}

}  // namespace texmap
