#include "displace.h"

#include "mapping/refine/polygon_soup.h"
#include "mapping/refine/refine_loop.h"
#include "mesh/diagnostics.h"
#include "mesh/normals.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace texmap {
namespace {

double displacement(const HeightSource& src, const DisplaceOptions& opt, const Vec3d& p, const Vec2d& uv, double uv_sp,
                    double obj_sp) {
  return opt.scale * (src(p, uv, uv_sp, obj_sp) - opt.midlevel);
}

// Per vertex: the displacement (mean over its corners' samples; seams) and the local UV spacing (mean UV edge length
// of its corners).
// Also per corner (`dc`): the sample at the corner's own UV, which is d at a vertex with one UV; and the largest
// difference between the samples of one position (`seam_gap`: what UVs that disagree across a seam leave undefined).
void vertex_displacements(const Polygons& g, const HeightSource& src, const DisplaceOptions& opt, std::vector<double>& d,
                          std::vector<double>& dc, std::vector<double>& spacing, std::vector<double>& obj_spacing,
                          size_t* seam_positions, double* seam_gap) {
  const size_t nv = g.nv;
  std::vector<double> sum(nv, 0), len(nv, 0), len3(nv, 0);
  std::vector<int> cnt(nv, 0);
  std::vector<Vec2d> first(nv, Vec2d(std::numeric_limits<double>::quiet_NaN(), 0));
  std::vector<char> seam(nv, 0);
  // Spacing first: each corner's two UV edges.
  for (size_t f = 0; f < g.faces(); ++f) {
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    for (uint32_t k = b; k < e; ++k) {
      const uint32_t k2 = k + 1 < e ? k + 1 : b;
      const double l = (g.old_uv[k2] - g.old_uv[k]).norm();
      len[g.cv[k]] += l, len[g.cv[k2]] += l;
      const double l3 = (g.P[g.cv[k2]] - g.P[g.cv[k]]).norm();
      len3[g.cv[k]] += l3, len3[g.cv[k2]] += l3;
      cnt[g.cv[k]] += 2;
    }
  }
  spacing.assign(nv, 0);
  obj_spacing.assign(nv, 0);
  for (size_t v = 0; v < nv; ++v) {
    spacing[v] = cnt[v] ? len[v] / cnt[v] : 0;
    obj_spacing[v] = cnt[v] ? len3[v] / cnt[v] : 0;
  }
  // Distinct corner UVs per vertex, sampled once each.
  std::vector<std::vector<Vec2d>> uvs(nv);
  for (size_t k = 0; k < g.cv.size(); ++k) {
    auto& list = uvs[g.cv[k]];
    if (std::find(list.begin(), list.end(), g.old_uv[k]) == list.end()) list.push_back(g.old_uv[k]);
  }
  d.assign(nv, 0);
  std::vector<std::vector<double>> samples(nv);
  std::vector<double> gap(nv, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nv, 1024), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t v = r.begin(); v < r.end(); ++v) {
      double s = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Vec2d& uv : uvs[v]) {
        const double x = displacement(src, opt, g.P[v], uv, spacing[v], obj_spacing[v]);
        s += x, lo = std::min(lo, x), hi = std::max(hi, x);
        if (uvs[v].size() > 1) samples[v].push_back(x);
      }
      d[v] = uvs[v].empty() ? 0 : s / uvs[v].size();
      gap[v] = uvs[v].size() > 1 ? hi - lo : 0;
    }
  });
  dc.resize(g.cv.size());
  for (size_t k = 0; k < g.cv.size(); ++k) {
    const size_t v = static_cast<size_t>(g.cv[k]);
    if (samples[v].empty()) {
      dc[k] = d[v];
      continue;
    }
    const auto& list = uvs[v];
    dc[k] = samples[v][std::find(list.begin(), list.end(), g.old_uv[k]) - list.begin()];
  }
  if (seam_positions) {
    *seam_positions = 0;
    for (size_t v = 0; v < nv; ++v) *seam_positions += uvs[v].size() > 1;
  }
  if (seam_gap) *seam_gap = nv ? *std::max_element(gap.begin(), gap.end()) : 0;
}

// Displacement at an interior point given the UVs it has in each face around it (one for a face interior, two for
// an edge that is a seam): the mean of the samples, as at vertices.
struct Tester {
  const Polygons& g;
  const HeightSource& src;
  const DisplaceOptions& opt;
  const std::vector<double>& d;
  const std::vector<double>& dc;  // per corner: the sample at the corner's own UV
  const std::vector<double>& spacing;
  const std::vector<double>& obj_spacing;
};

double measure(const Tester& t, std::unordered_map<uint64_t, int>& marks, double tol) {
  const Polygons& g = t.g;
  const size_t nf = g.faces();
  // Edge midpoints: collect each edge's UV midpoints from both sides first, then test once per edge.
  struct EdgeSample {
    Vec2d uv[2];
    uint32_t ca[2], cb[2];  // per side: the corners at the edge's ends a and b
    int n = 0;
    int a, b;
  };
  std::unordered_map<uint64_t, EdgeSample> edges;
  edges.reserve(g.cv.size());
  for (size_t f = 0; f < nf; ++f) {
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    for (uint32_t k = b; k < e; ++k) {
      const uint32_t k2 = k + 1 < e ? k + 1 : b;
      auto& es = edges[EdgeKey::of(g.cv[k], g.cv[k2])];
      if (es.n == 0) es.a = g.cv[k], es.b = g.cv[k2];
      if (es.n < 2) {
        const bool same = g.cv[k] == es.a;
        es.ca[es.n] = same ? k : k2, es.cb[es.n] = same ? k2 : k;
        es.uv[es.n++] = 0.5 * (g.old_uv[k] + g.old_uv[k2]);
      }
    }
  }
  std::vector<std::pair<uint64_t, EdgeSample>> list(edges.begin(), edges.end());
  std::vector<double> err(list.size(), 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, list.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const EdgeSample& es = list[i].second;
      const Vec3d m = 0.5 * (g.P[es.a] + g.P[es.b]);
      const Vec3d n = unit_or_zero(g.N[es.a] + g.N[es.b]);
      const double sp = 0.5 * (t.spacing[es.a] + t.spacing[es.b]);
      const double sp3 = 0.5 * (t.obj_spacing[es.a] + t.obj_spacing[es.b]);
      // Each side against its own samples at the ends (where the sides' UVs disagree, the mean the output takes
      // differs from both by what no split changes: the seam gap, reported on its own).
      double e = 0;
      for (int k = 0; k < es.n; ++k) {
        const Vec3d exact = m + displacement(t.src, t.opt, m, es.uv[k], 0.5 * sp, 0.5 * sp3) * n;
        const Vec3d chord = 0.5 * (g.P[es.a] + t.dc[es.ca[k]] * g.N[es.a] + g.P[es.b] + t.dc[es.cb[k]] * g.N[es.b]);
        e = std::max(e, (exact - chord).norm());
      }
      err[i] = e;
    }
  });
  double worst = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    worst = std::max(worst, err[i]);
    if (err[i] > tol) marks.emplace(list[i].first, -1);
  }
  // Fan-triangle centroids: a face whose interior departs splits all its edges.
  std::vector<double> ferr(nf, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 1024), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t f = r.begin(); f < r.end(); ++f) {
      const uint32_t b = g.offs[f], e = g.offs[f + 1];
      for (uint32_t k = b + 1; k + 1 < e; ++k) {
        const int v0 = g.cv[b], v1 = g.cv[k], v2 = g.cv[k + 1];
        const Vec3d m = (g.P[v0] + g.P[v1] + g.P[v2]) / 3.0;
        const Vec3d n = unit_or_zero(g.N[v0] + g.N[v1] + g.N[v2]);
        const Vec2d uv = (g.old_uv[b] + g.old_uv[k] + g.old_uv[k + 1]) / 3.0;
        const double sp = (t.spacing[v0] + t.spacing[v1] + t.spacing[v2]) / 3.0;
        const double sp3 = (t.obj_spacing[v0] + t.obj_spacing[v1] + t.obj_spacing[v2]) / 3.0;
        const Vec3d exact = m + displacement(t.src, t.opt, m, uv, 0.5 * sp, 0.5 * sp3) * n;
        // Against the face's own samples at its corners: at a seam whose sides sample different values (UVs that
        // disagree, as next to a pole) the mean the output takes there is not this face's surface, and no split
        // brings them closer; that gap is reported on its own (seam_gap), the face's own interpolation is tested.
        auto own = [&](uint32_t c) { return g.P[g.cv[c]] + t.dc[c] * g.N[g.cv[c]]; };
        const Vec3d lin = (own(b) + own(k) + own(k + 1)) / 3.0;
        ferr[f] = std::max(ferr[f], (exact - lin).norm());
      }
    }
  });
  for (size_t f = 0; f < nf; ++f) {
    worst = std::max(worst, ferr[f]);
    if (ferr[f] > tol) {
      const uint32_t b = g.offs[f], e = g.offs[f + 1];
      for (uint32_t k = b; k < e; ++k) marks.emplace(EdgeKey::of(g.cv[k], g.cv[k + 1 < e ? k + 1 : b]), -1);
    }
  }
  return worst;
}

}  // namespace

DisplaceReport displace_mesh(Mesh& mesh, const Texture& map, const DisplaceOptions& opt) {
  if (opt.channel < 0 || opt.channel >= map.channels())
    throw UsageError(field("channel") + " " + std::to_string(opt.channel) + ": the map has " + std::to_string(map.channels()) + " channel(s)");
  const HeightSource src = [&map, &opt](const Vec3d&, const Vec2d& uv, double sp, double) {
    float v[4];
    map.lookup(opt.filter, uv[0], uv[1], Footprint{sp, 0, 0, sp}, v);
    return static_cast<double>(v[opt.channel]);
  };
  return displace_mesh(mesh, src, true, opt);
}

DisplaceReport displace_mesh(Mesh& mesh, const HeightSource& src, bool needs_uv, const DisplaceOptions& opt) {
  if (needs_uv && !mesh.attrs.corner_uvs) throw MeshError(mesh.source, "the mesh has no UVs (give it UVs first: " + field("ProjectOptions::onto") + ")");
  const bool had_uv = mesh.attrs.corner_uvs;
  DisplaceReport rep;
  rep.faces_in = mesh.om.n_faces();
  Polygons g = from_mesh(mesh);
  if (!had_uv) g.old_uv.assign(g.cv.size(), Vec2d(0, 0));  // carried through splits, not written
  // Unit normals per position (corner normals averaged: one normal per position keeps seams closed).
  if (mesh.attrs.vertex_normals) {
    g.N.resize(g.nv);
    for (size_t v = 0; v < g.nv; ++v) g.N[v] = unit_or_zero(mesh.om.normal(OpenMesh::VertexHandle(static_cast<int>(v))));
  } else if (mesh.attrs.corner_normals) {
    g.N.assign(g.nv, Vec3d(0, 0, 0));
    for (size_t k = 0; k < g.cv.size(); ++k) g.N[g.cv[k]] += unit_or_zero(g.attr_cn[k]);
    for (auto& n : g.N) n = unit_or_zero(n);
  } else {
    g.N = vertex_normals(mesh.om, NormalWeighting::Angle);
  }
  g.attr_cn.clear();  // normals are recomputed from the displaced geometry
  g.attr_vn.clear();
  if (opt.scale == 0) {  // nothing moves: the mesh stays exactly as it is
    rep.faces_out = rep.faces_in;
    rep.vertices_out = mesh.om.n_vertices();
    return rep;
  }
  Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (size_t v = 0; v < g.nv; ++v) lo.minimize(g.P[v]), hi.maximize(g.P[v]);
  rep.tolerance = opt.tolerance > 0 ? opt.tolerance : 1e-3 * (hi - lo).norm();
  std::vector<double> d, dc, spacing, obj_spacing;
  if (opt.uniform > 0) g = fan_triangulate(g);  // so that every round is a clean 1-to-4 split of every triangle
  // Uniform levels: every edge marked each round, until the level (the face limit still applies, rounds do not).
  const bool uniform = opt.uniform >= 0;
  const RefineLimits limits{opt.max_faces, uniform ? std::numeric_limits<int>::max() : opt.max_rounds};
  std::unordered_map<uint64_t, int> marks;
  const RefineStop stop = refine_until<Polygons>(
      limits, rep.rounds, uniform ? RefineStop::Level : RefineStop::Tolerance,
      [&] {
        vertex_displacements(g, src, opt, d, dc, spacing, obj_spacing, nullptr, nullptr);
        marks.clear();
        if (uniform) {
          if (rep.rounds >= opt.uniform) return false;
          for (size_t f = 0; f < g.faces(); ++f)
            for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k)
              marks.emplace(EdgeKey::of(g.cv[k], g.cv[k + 1 < g.offs[f + 1] ? k + 1 : g.offs[f]]), -1);
          return true;
        }
        const Tester t{g, src, opt, d, dc, spacing, obj_spacing};
        rep.estimated_error = measure(t, marks, rep.tolerance);
        return !marks.empty();
      },
      [&] { return std::optional<Polygons>(split(g, marks, true)); },
      [](const Polygons& next) { return static_cast<double>(next.faces()); },
      [&](Polygons&& next) {
        g = std::move(next);
        if (opt.progress) opt.progress(rep.rounds + 1, g.faces());
      });
  rep.stop_reason = stop_reason(stop);
  rep.tolerance_reached = uniform || target_met(stop);
  if (uniform) {  // the error the uniform level leaves, measured at the output's test points
    const Tester t{g, src, opt, d, dc, spacing, obj_spacing};
    std::unordered_map<uint64_t, int> none;
    rep.estimated_error = measure(t, none, std::numeric_limits<double>::infinity());
  }
  vertex_displacements(g, src, opt, d, dc, spacing, obj_spacing, &rep.seam_positions, &rep.seam_gap);
  if (!had_uv) rep.seam_positions = 0, rep.seam_gap = 0;
  // Move the points; the output mesh keeps its corner UVs.
  std::vector<Vec3d> before(g.P, g.P + g.nv);
  g.P_own.assign(g.P, g.P + g.nv);
  for (size_t v = 0; v < g.nv; ++v) g.P_own[v] += d[v] * g.N[v];
  g.P = g.P_own.data();
  const bool had_normals = mesh.attrs.vertex_normals || mesh.attrs.corner_normals;
  Mesh out = to_mesh(mesh, g, g.old_uv, rep.warnings);
  if (!had_uv) out.attrs.corner_uvs = false;  // the zeros were only carried along
  // Flipped faces: the displaced face's normal against the same face before.
  for (size_t f = 0; f < g.faces(); ++f) {
    FanNormal n0;
    for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k) n0.add(before[g.cv[k]]);
    rep.flipped_faces += dot(n0.normal(), poly_normal(g, f)) < 0;
  }
  if (had_normals) {
    out.attrs.vertex_normals = true;
    out.attrs.corner_normals = false;
    request_attributes(out);
    const std::vector<Vec3d> vn = vertex_normals(out.om, NormalWeighting::Angle);
    for (auto v : out.om.vertices()) out.om.set_normal(v, vn[v.idx()]);
  }
  mesh = std::move(out);
  rep.faces_out = mesh.om.n_faces();
  rep.vertices_out = mesh.om.n_vertices();
  return rep;
}

}  // namespace texmap
