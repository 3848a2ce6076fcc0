#include "tessellate_patches.h"

#include "mesh/diagnostics.h"
#include "mesh/mesh_soup.h"
#include "mesh/normals.h"

#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/bfr/tessellation.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

namespace texmap {

namespace Bfr = OpenSubdiv::Bfr;
namespace Sdc = OpenSubdiv::Sdc;

namespace {

Bfr::Parameterization parameterization(PatchScheme scheme, int n) {
  const Sdc::SchemeType t = scheme == PatchScheme::Loop       ? Sdc::SCHEME_LOOP
                            : scheme == PatchScheme::Bilinear ? Sdc::SCHEME_BILINEAR
                                                              : Sdc::SCHEME_CATMARK;
  return Bfr::Parameterization(t, n);
}

struct Rates {
  std::vector<int> edge;                  // per edge of the set
  std::vector<std::array<int, 2>> inner;  // per face: u and v (quads), or one rate (other faces: [0])
};

// One face's tessellation pattern with the current rates.
struct Pattern {
  int n = 0, nb = 0;
  int outer[8];  // faces here have 3 or 4 edges (n-gons are rejected before)
  std::vector<double> st;  // 2 per coordinate
  std::vector<int> facets; // 3 per facet
  int start(int k) const {
    int s = 0;
    for (int j = 0; j < k; ++j) s += outer[j];
    return s;
  }
};

class Tessellator {
 public:
  Tessellator(const PatchSet& set, const TessellateOptions& opt) : set_(set), opt_(opt) {}

  Pattern pattern(size_t f, const Rates& r) const {
    Pattern p;
    p.n = set_.face_size(f);
    int rates[6];
    for (int k = 0; k < p.n; ++k) rates[k] = p.outer[k] = r.edge[set_.face_edge(f, k)];
    int nr = p.n;
    rates[nr++] = r.inner[f][0];
    if (p.n == 4) rates[nr++] = r.inner[f][1];
    Bfr::Tessellation::Options o;
    o.SetFacetSize(3);
    const Bfr::Tessellation tess(parameterization(set_.scheme(), p.n), nr, rates, o);
    p.nb = tess.GetNumBoundaryCoords();
    p.st.resize(2 * tess.GetNumCoords());
    tess.GetCoords(p.st.data());
    p.facets.resize(3 * tess.GetNumFacets());
    tess.GetFacets(p.facets.data());
    return p;
  }

  // UV at st of face f, with its Jacobian columns d(uv)/ds, d(uv)/dt.
  Vec2d uv_at(size_t f, const double st[2], Vec2d& J0, Vec2d& J1) const {
    if (opt_.face_varying_uv) return set_.face_varying_uv(f, st, &J0, &J1);
    const AtlasTile& t = opt_.atlas->tiles[f];
    const double ext = domain_extent(set_.scheme(), set_.face_size(f));
    J0 = Vec2d((t.u1 - t.u0) / ext, 0);
    J1 = Vec2d(0, (t.v1 - t.v0) / ext);
    return t.map(st[0] / ext, st[1] / ext);
  }

  // Local UV spacing of face f's tessellation: its UV extent over its largest rate.
  double uv_spacing(size_t f, const Pattern& p, const Rates& r) const {
    int rmax = std::max(r.inner[f][0], r.inner[f][1]);
    for (int k = 0; k < p.n; ++k) rmax = std::max(rmax, p.outer[k]);
    const double c[2] = {0.5, 0.5};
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
    double edge[4] = {0, 0, 0, 0};
    double inner[2] = {0, 0};
    double max = 0;
    size_t evaluations = 0;
  };

  FaceError measure(size_t f, const Rates& r) const {
    const Pattern p = pattern(f, r);
    FaceError e;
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
    for (size_t q = 0; q < p.facets.size(); q += 3) {
      const int* c = &p.facets[q];
      for (int k = 0; k < 3; ++k) {
        const int a = c[k], b = c[(k + 1) % 3];
        const int seg = boundary_segment(a, b);
        if (a > b && seg < 0) continue;  // interior edges are shared by two facets: test once
        const double m[2] = {0.5 * (p.st[2 * a] + p.st[2 * b]), 0.5 * (p.st[2 * a + 1] + p.st[2 * b + 1])};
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
      const double m[2] = {(p.st[2 * c[0]] + p.st[2 * c[1]] + p.st[2 * c[2]]) / 3,
                           (p.st[2 * c[0] + 1] + p.st[2 * c[1] + 1] + p.st[2 * c[2] + 1]) / 3};
      const double err = (target(f, m, spacing, s) - (T[c[0]] + T[c[1]] + T[c[2]]) / 3).norm();
      ++e.evaluations;
      e.max = std::max(e.max, err);
      charge_inner(-1, err);
      for (int k = 0; k < 3; ++k) charge_edges(c[k], err);
    }
    return e;
  }

 private:
  const PatchSet& set_;
  const TessellateOptions& opt_;
};

int grown(int r, double err, double tol, int max_rate) {
  const double want = std::ceil(r * std::sqrt(err / tol) * 1.1);
  return static_cast<int>(std::min<double>(max_rate, std::max<double>(r + 1, want)));
}

}  // namespace

PatchTessellation tessellate_patches(const PatchSet& set, const TessellateOptions& opt, const std::string& source) {
  const size_t nf = set.num_faces();
  if (!opt.face_varying_uv && (!opt.atlas || opt.atlas->tiles.size() != nf))
    throw UsageError("internal: --uv patch needs one atlas tile per face");
  if (opt.face_varying_uv && !set.has_face_varying_uv()) throw MeshError(source, "the input has no face-varying UVs");
  if (opt.tolerance <= 0 && opt.rate < 1) throw UsageError("--rate must be at least 1");
  if (opt.tolerance > 0 && (opt.min_rate < 1 || opt.max_rate < opt.min_rate))
    throw UsageError("--min-rate must be at least 1 and at most --max-rate");
  for (size_t f = 0; f < nf; ++f) {
    const int n = set.face_size(f);
    if (n != 4 && !(n == 3 && set.scheme() == PatchScheme::Loop))
      throw MeshError(source, "face " + std::to_string(f) + " has " + std::to_string(n) + " vertices: texmap patch maps quads (" +
                                  to_string(set.scheme()) +
                                  ") and triangles (loop); n-gons have no unit square to map (quadrangulate the cage first)");
  }
  PatchTessellation out;
  TessellateReport& rep = out.report;
  rep.faces_in = nf;
  rep.tolerance = opt.tolerance;
  const Tessellator tz(set, opt);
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
        if (dirty[f]) {
          err[f] = tz.measure(f, r);
          local += err[f].evaluations;
        }
      evals += local;
    });
  };
  measure_dirty();
  if (opt.tolerance > 0) {
    const double tol = opt.tolerance;
    while (true) {
      std::vector<int> edge_new = r.edge;
      auto inner_new = r.inner;
      size_t over = 0;
      for (size_t f = 0; f < nf; ++f) {
        const auto& e = err[f];
        if (!(e.max > tol)) continue;
        ++over;
        for (int k = 0; k < set.face_size(f); ++k) {
          if (!(e.edge[k] > tol)) continue;
          const int id = set.face_edge(f, k);
          edge_new[id] = std::max(edge_new[id], grown(r.edge[id], e.edge[k], tol, opt.max_rate));
        }
        for (int k = 0; k < 2; ++k)
          if (e.inner[k] > tol) inner_new[f][k] = grown(r.inner[f][k], e.inner[k], tol, opt.max_rate);
      }
      if (over == 0) break;
      std::fill(dirty.begin(), dirty.end(), 0);
      bool changed = false;
      for (size_t f = 0; f < nf; ++f) {
        bool d = inner_new[f] != r.inner[f];
        for (int k = 0; k < set.face_size(f); ++k) d = d || edge_new[set.face_edge(f, k)] != r.edge[set.face_edge(f, k)];
        dirty[f] = d;
        changed = changed || d;
      }
      if (!changed || rep.rounds >= 40) {  // every failing rate is at --max-rate
        rep.tolerance_reached = false;
        break;
      }
      r.edge.swap(edge_new);
      r.inner.swap(inner_new);
      ++rep.rounds;
      measure_dirty();
      if (opt.progress) opt.progress(rep.rounds, over);
    }
  }
  rep.evaluations = evals;
  for (size_t f = 0; f < nf; ++f) rep.max_error = std::max(rep.max_error, err[f].max);

  // ---- The output: shared ids for cage vertices and edge points, then each face's interior points. ----
  const size_t nv = set.num_vertices(), ne = set.num_edges();
  std::vector<size_t> edge_base(ne + 1, 0);
  for (size_t e = 0; e < ne; ++e) edge_base[e + 1] = edge_base[e] + (set.edge_collapsed(e) ? 0 : r.edge[e] - 1);
  rep.min_edge_rate = ne ? *std::min_element(r.edge.begin(), r.edge.end()) : 0;
  rep.max_edge_rate = ne ? *std::max_element(r.edge.begin(), r.edge.end()) : 0;
  double rate_sum = 0;
  for (int x : r.edge) rate_sum += x;
  rep.mean_edge_rate = ne ? rate_sum / ne : 0;

  struct FaceOut {
    Pattern p;
    std::vector<size_t> id;        // per coordinate
    std::vector<LimitSample> s;    // per coordinate
    std::vector<Vec3d> T;          // target per coordinate
    std::vector<Vec2d> uv, J0, J1; // per coordinate
  };
  std::vector<FaceOut> fo(nf);
  std::vector<size_t> face_base(nf + 1, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 16), [&](const tbb::blocked_range<size_t>& b) {
    for (size_t f = b.begin(); f < b.end(); ++f) fo[f].p = tz.pattern(f, r);
  });
  for (size_t f = 0; f < nf; ++f) face_base[f + 1] = face_base[f] + (fo[f].p.st.size() / 2 - fo[f].p.nb);
  const size_t interior0 = nv + edge_base[ne];
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 16), [&](const tbb::blocked_range<size_t>& b) {
    for (size_t f = b.begin(); f < b.end(); ++f) {
      FaceOut& o = fo[f];
      const Pattern& p = o.p;
      const size_t nc = p.st.size() / 2;
      o.id.resize(nc);
      o.s.resize(nc);
      o.T.resize(nc);
      o.uv.resize(nc), o.J0.resize(nc), o.J1.resize(nc);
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
      const double spacing = opt.displacement ? tz.uv_spacing(f, p, r) : 0;
      for (size_t c = 0; c < nc; ++c) {
        o.T[c] = tz.target(f, &p.st[2 * c], spacing, o.s[c]);
        o.uv[c] = tz.uv_at(f, &p.st[2 * c], o.J0[c], o.J1[c]);
      }
    }
  });
  const size_t nout = interior0 + face_base[nf];
  MeshSoup soup;
  soup.file = source;
  soup.positions.assign(nout, Vec3d(0, 0, 0));
  soup.vertex_normals.assign(nout, Vec3d(0, 0, 0));
  std::vector<int> count(nout, 0);
  std::vector<Vec3d> du, dv, ou, ov;
  for (size_t f = 0; f < nf; ++f) {
    const FaceOut& o = fo[f];
    for (size_t c = 0; c < o.id.size(); ++c) {
      const size_t id = o.id[c];
      if (count[id] == 0) soup.vertex_normals[id] = o.s[c].unit_normal();
      if (count[id] == 0 || opt.displacement) soup.positions[id] += o.T[c];
      ++count[id];
    }
    for (size_t q = 0; q < o.p.facets.size(); q += 3) {
      const int* c = &o.p.facets[q];
      const size_t a = o.id[c[0]], b = o.id[c[1]], d = o.id[c[2]];
      if (a == b || b == d || a == d) {
        ++rep.collapsed_facets;
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        const int ci = c[k];
        soup.corner_vertex.push_back(static_cast<int64_t>(o.id[ci]));
        soup.uv_pool.push_back(o.uv[ci]);
        const LimitSample& s = o.s[ci];
        du.push_back(s.Du);
        dv.push_back(s.Dv);
        // [Du Dv] = [O_u O_v] J, J = [J0 J1]: O_u = (Du J1.v - Dv J0.v) / det, O_v = (Dv J0.u - Du J1.u) / det.
        const Vec2d& j0 = o.J0[ci];
        const Vec2d& j1 = o.J1[ci];
        const double det = j0[0] * j1[1] - j1[0] * j0[1];
        if (det != 0 && std::isfinite(det)) {
          ou.push_back((s.Du * j1[1] - s.Dv * j0[1]) / det);
          ov.push_back((s.Dv * j0[0] - s.Du * j1[0]) / det);
        } else {
          ou.push_back(Vec3d(0, 0, 0));
          ov.push_back(Vec3d(0, 0, 0));
        }
      }
      soup.face_offsets.push_back(static_cast<uint32_t>(soup.corner_vertex.size()));
      out.base_face.push_back(static_cast<int>(f));
    }
  }
  for (size_t id = 0; id < nout; ++id) {
    if (count[id] > 1 && opt.displacement) soup.positions[id] /= count[id];
    rep.degenerate_normals += soup.vertex_normals[id] == Vec3d(0, 0, 0) && count[id] > 0;
  }
  fo.clear();
  soup.corner_uv.resize(soup.uv_pool.size());
  for (size_t k = 0; k < soup.corner_uv.size(); ++k) soup.corner_uv[k] = static_cast<int64_t>(k);
  const std::vector<uint32_t> offs = soup.face_offsets;
  const std::vector<int64_t> cv = soup.corner_vertex;
  const std::vector<Vec3d> positions = soup.positions;
  Warnings w;
  out.mesh = build_mesh(std::move(soup), w);
  out.mesh.source = source;
  PolyMesh& om = out.mesh.om;
  if (om.n_faces() != offs.size() - 1)
    throw MeshError(source, "internal: the tessellation lost faces while building the mesh");
  // Soup corner -> halfedge (faces keep their order; a face's corners are distinct vertices).
  const size_t nh = om.n_halfedges();
  out.mesh.corner_du.assign(nh, Vec3d(0, 0, 0));
  out.mesh.corner_dv.assign(nh, Vec3d(0, 0, 0));
  out.corner_Ou.assign(nh, Vec3d(0, 0, 0));
  out.corner_Ov.assign(nh, Vec3d(0, 0, 0));
  // Matched by position: build_mesh may give faces on non-manifold edges their own vertex copies.
  for (auto f : om.faces()) {
    const uint32_t b = offs[f.idx()], e = offs[f.idx() + 1];
    for (auto h : om.fh_range(f)) {
      const Vec3d& P = om.point(om.to_vertex_handle(h));
      uint32_t m = b;
      while (m + 1 < e && !(positions[cv[m]] == P)) ++m;
      out.mesh.corner_du[h.idx()] = du[m];
      out.mesh.corner_dv[h.idx()] = dv[m];
      out.corner_Ou[h.idx()] = ou[m];
      out.corner_Ov[h.idx()] = ov[m];
    }
  }
  out.mesh.attrs.corner_derivatives = !opt.displacement;
  if (opt.displacement) {  // the limit's normals and derivatives describe the undisplaced surface: recompute normals
    out.mesh.corner_du.clear();
    out.mesh.corner_dv.clear();
    const std::vector<Vec3d> vn = vertex_normals(om, NormalWeighting::Angle);
    for (auto v : om.vertices()) om.set_normal(v, vn[v.idx()]);
  }
  rep.triangles_out = om.n_faces();
  rep.vertices_out = om.n_vertices();
  return out;
}

}  // namespace texmap
