#include "project_mesh.h"

#include "fit_surface.h"
#include "polygon_soup.h"
#include "mesh/centroid.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_soup.h"
#include "mesh/normals.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace texmap {
namespace {

// ---- O-mapping: (p, n) -> point on the intermediate surface, in the surface's local coordinates ----

// Of the line's intersections take the smallest t >= 0, else the largest t < 0.
bool pick_line_root(int n, const double t[2], double& out) {
  if (n == 0) return false;
  if (n == 1) {
    out = t[0];
    return true;
  }
  if (t[0] >= 0) out = t[0];
  else if (t[1] >= 0) out = t[1];
  else out = t[1];
  return true;
}
// On the ray from the centroid (t > 0), the nearest intersection.
bool pick_ray_root(int n, const double t[2], double& out) {
  for (int i = 0; i < n; ++i)
    if (t[i] > 0) {
      out = t[i];
      return true;
    }
  return false;
}

template <class S>
bool o_map(const S& s, Via via, const Vec3d& l, const Vec3d& ln, const Vec3d& lc, Vec3d& q) {
  double t[2], tt;
  switch (via) {
    case Via::Normal: {
      if (!(ln.sqrnorm() > 0)) return false;
      if (!pick_line_root(s.intersect(l, ln, t, s.noise.direction * ln.norm()), t, tt)) return false;
      q = l + tt * ln;
      return true;
    }
    case Via::Centroid: {
      const Vec3d d = l - lc;
      if (!(d.sqrnorm() > 0)) return false;
      if (!pick_ray_root(s.intersect(lc, d, t, s.noise.position), t, tt)) return false;
      q = lc + tt * d;
      return true;
    }
    case Via::Surface: return s.foot(l, q);
  }
  return false;
}

bool o_map_box(const BoxSurface& s, Via via, int side, const Vec3d& l, const Vec3d& ln, const Vec3d& lc, Vec3d& q) {
  double t[2];
  switch (via) {
    case Via::Normal:
      if (!s.intersect(l, ln, side, t, s.noise.direction * ln.norm())) return false;
      q = l + t[0] * ln;
      return true;
    case Via::Centroid: {
      const Vec3d d = l - lc;
      if (!s.intersect(lc, d, side, t, s.noise.position) || !(t[0] > 0)) return false;
      q = lc + t[0] * d;
      return true;
    }
    case Via::Surface: return s.foot(l, side, q);
  }
  return false;
}

const Frame& frame_of(const Surface& s) {
  return std::visit([](const auto& x) -> const Frame& { return x.frame; }, s);
}

struct Sample {
  SurfaceUV uv;
  bool miss = false;       // O-mapping missed and the fallback was "keep"
  bool fell_back = false;  // O-mapping missed and the point was mapped along the surface's normal instead
};

struct Context {
  const Surface* surface;
  const ProjectOptions* opt;
  Vec3d centroid_local;
  const Frame* frame;
  double min_width = 0;  // --max-uv-error: faces narrower than this (the input's own resolution) are not tested
};

// The exact mapping of one point (world coordinates) with its normal; side only for the box.
// Returns false on a miss of the asked-for O-mapping (the caller applies --on-miss).
bool map_local(const Context& cx, Via via, const Vec3d& p, const Vec3d& n, int side, SurfaceUV& out) {
  const Vec3d l = cx.frame->local(p);
  const Vec3d ln = cx.frame->local_dir(n);
  Vec3d q;
  return std::visit(
      [&](const auto& s) -> bool {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxSurface>) {
          if (!o_map_box(s, via, side, l, ln, cx.centroid_local, q)) return false;
          out = s.map(q, side);
        } else {
          if (!o_map(s, via, l, ln, cx.centroid_local, q)) return false;
          out = s.map(q);
        }
        return true;
      },
      *cx.surface);
}

int box_side(const Context& cx, const Polygons& g, size_t f) {
  const Vec3d d = cx.opt->via == Via::Centroid ? cx.frame->local(poly_center(g, f)) - cx.centroid_local
                                               : cx.frame->local_dir(poly_normal(g, f));
  return BoxSurface::side_for(d);
}

struct AssignStats {
  size_t misses = 0, fallbacks = 0, outside = 0, poles = 0, seam_faces = 0, zero_normals = 0, outside_cell = 0;
};

double theta_span(const Surface& s) {
  if (auto* c = std::get_if<CylinderSurface>(&s)) return c->theta_span();
  if (auto* p = std::get_if<SphereSurface>(&s)) return p->theta_span();
  return 0;
}
double theta0(const Surface& s) {
  if (auto* p = std::get_if<SphereSurface>(&s)) return p->t0;
  return 0;
}

// One sample: map, and on a miss apply --on-miss. Returns the sample.
Sample sample_point(const Context& cx, const Vec3d& p, const Vec3d& n, int side, size_t element, bool per_corner) {
  Sample s;
  if (map_local(cx, cx.opt->via, p, n, side, s.uv)) return s;
  switch (cx.opt->on_miss) {
    case OnMiss::Surface:
      map_local(cx, Via::Surface, p, n, side, s.uv);
      s.miss = false;
      s.fell_back = true;
      break;
    case OnMiss::Error:
      throw MeshError("", std::string(per_corner ? "corner " : "vertex ") + std::to_string(element) + ": the line along " +
                              (cx.opt->via == Via::Normal ? "its normal" : "the centroid direction") +
                              " misses the intermediate surface (set " + field("ProjectOptions::on_miss") + " to surface or keep)");
    case OnMiss::Keep: s.miss = true; break;
  }
  return s;
}

// Maps every corner. per_corner: samples per corner (corner normals); box: always per corner (side per face).
// winds (optional): per face, 1 when its corners' angles wind around the axis (the face contains the axis, with no
// corner on it); only for surfaces periodic over a whole turn.
void assign(const Context& cx, const Polygons& g, std::vector<Vec2d>& uv, std::vector<char>& pole, AssignStats& st,
            std::vector<char>* winds = nullptr) {
  const Surface& surf = *cx.surface;
  const bool is_box = std::holds_alternative<BoxSurface>(surf);
  const bool per_corner = is_box || !g.CN.empty();
  const size_t nf = g.faces();
  const size_t ncorner = g.cv.size();
  std::vector<Sample> samples(per_corner ? ncorner : g.nv);
  std::vector<int> side(is_box ? nf : 0);
  if (is_box)
    tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 4096), [&](const auto& r) {
      for (size_t f = r.begin(); f < r.end(); ++f) side[f] = box_side(cx, g, f);
    });
  std::vector<uint32_t> face_of_corner;
  if (is_box) {
    face_of_corner.resize(ncorner);
    for (size_t f = 0; f < nf; ++f)
      for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k) face_of_corner[k] = static_cast<uint32_t>(f);
  }
  tbb::parallel_for(tbb::blocked_range<size_t>(0, samples.size(), 4096), [&](const auto& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      if (per_corner) {
        const Vec3d n = !g.CN.empty() ? g.CN[i] : g.N.empty() ? Vec3d(0, 0, 0) : g.N[g.cv[i]];
        samples[i] = sample_point(cx, g.P[g.cv[i]], n, is_box ? side[face_of_corner[i]] : 0, i, true);
      } else {
        samples[i] = sample_point(cx, g.P[i], g.N.empty() ? Vec3d(0, 0, 0) : g.N[i], 0, i, false);
      }
    }
  });
  for (const auto& s : samples) st.misses += s.miss || s.fell_back, st.fallbacks += s.fell_back;
  // Vertices placed on the axis (where a face around it was split) are poles whatever rounding says.
  if (!g.on_axis.empty())
    for (size_t i = 0; i < samples.size(); ++i)
      if (g.on_axis[per_corner ? g.cv[i] : i]) samples[i].uv.theta_defined = false;
  if (cx.opt->via == Via::Normal) {
    if (g.CN.empty()) {
      for (const auto& n : g.N) st.zero_normals += !(n.sqrnorm() > 0);
    } else {
      for (const auto& n : g.CN) st.zero_normals += !(n.sqrnorm() > 0);
    }
  }

  // ---- Per face: unwrap the seam, fill poles, write corner UVs ----
  uv.assign(ncorner, Vec2d(0, 0));
  pole.assign(ncorner, 0);
  const double span = theta_span(surf), t0 = theta0(surf);
  const bool periodic = span > 0;
  const bool check_u = !periodic || span < 2 * M_PI - 1e-12;  // a whole revolution has no "outside" in u
  if (winds) winds->assign(periodic && !check_u ? nf : 0, 0);
  tbb::combinable<AssignStats> part;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 2048), [&](const tbb::blocked_range<size_t>& range) {
  AssignStats& local = part.local();  // this thread's counts, summed into st below
  std::vector<double> th;
  for (size_t f = range.begin(); f < range.end(); ++f) {
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    auto S = [&](uint32_t k) -> const Sample& { return samples[per_corner ? k : g.cv[k]]; };
    if (periodic) {
      th.assign(e - b, 0);
      int ref = -1;
      for (uint32_t k = b; k < e; ++k)
        if (!S(k).miss && S(k).uv.theta_defined) {
          ref = static_cast<int>(k);
          break;
        }
      bool unwrapped = false;
      double mean = 0;
      int defined = 0;
      if (ref >= 0) {
        const double tr = S(ref).uv.theta;
        for (uint32_t k = b; k < e; ++k) {
          const Sample& s = S(k);
          if (s.miss || !s.uv.theta_defined) continue;
          // The period that puts this corner within half a turn of the reference corner.
          const double turns = std::nearbyint((tr - s.uv.theta) / (2 * M_PI));
          if (turns != 0) unwrapped = true;
          th[k - b] = s.uv.theta + turns * 2 * M_PI;
          mean += th[k - b];
          ++defined;
        }
        mean /= defined;
        // Shift the whole face by whole turns so its mean angle lies in [t0, t0 + 2pi).
        const double shift = std::floor((mean - t0) / (2 * M_PI)) * 2 * M_PI;
        if (shift != 0) unwrapped = true;
        mean -= shift;
        for (uint32_t k = b; k < e; ++k) th[k - b] -= shift;
      }
      local.seam_faces += unwrapped;
      if (winds && !winds->empty()) {
        // The turning of the corners' angles around the face: +-2pi when the axis passes through the face.
        double turn = 0;
        bool all = true;
        for (uint32_t k = b; k < e && all; ++k) {
          const Sample& s0 = S(k);
          const Sample& s1 = S(k + 1 < e ? k + 1 : b);
          all = !s0.miss && !s1.miss && s0.uv.theta_defined && s1.uv.theta_defined;
          turn += std::remainder(s1.uv.theta - s0.uv.theta, 2 * M_PI);
        }
        if (all && std::abs(turn) > M_PI) (*winds)[f] = 1;
      }
      const double mean_u = ref >= 0 ? (mean - t0) / span : 0.5;
      for (uint32_t k = b; k < e; ++k) {
        const Sample& s = S(k);
        if (s.miss) continue;
        double u;
        if (s.uv.theta_defined && ref >= 0) {
          u = (th[k - b] - t0) / span;
        } else {
          u = mean_u;  // pole or axis: the mean unwrapped u of the face's other corners
          ++local.poles;
          pole[k] = 1;
        }
        uv[k] = Vec2d(u, s.uv.v);
      }
    } else {
      for (uint32_t k = b; k < e; ++k)
        if (!S(k).miss) uv[k] = Vec2d(S(k).uv.u, S(k).uv.v);
    }
    // A sphere's centre has no direction: its v (and u) from the face's other corners.
    double vsum = 0;
    int vn = 0;
    for (uint32_t k = b; k < e; ++k)
      if (!S(k).miss && S(k).uv.v_defined) vsum += uv[k][1], ++vn;
    for (uint32_t k = b; k < e; ++k) {
      const Sample& s = S(k);
      if (s.miss) {
        uv[k] = g.old_uv.empty() ? Vec2d(0, 0) : g.old_uv[k];
        continue;
      }
      if (!s.uv.v_defined) uv[k][1] = vn ? vsum / vn : 0.5;
      if ((check_u && (uv[k][0] < 0 || uv[k][0] > 1)) || uv[k][1] < 0 || uv[k][1] > 1) ++local.outside;
    }
    if (is_box) {
      // The six cells are promised disjoint: a face whose corners leave its side's cell (a line along the normal
      // that lands past the side's edge) is counted.
      const int sd = side[f], col = sd % 3, row = sd < 3 ? 1 : 0;
      const double tol = 1e-12;
      bool out = false;
      for (uint32_t k = b; k < e && !out; ++k)
        out = uv[k][0] < col / 3.0 - tol || uv[k][0] > (col + 1) / 3.0 + tol || uv[k][1] < row / 2.0 - tol ||
              uv[k][1] > (row + 1) / 2.0 + tol;
      local.outside_cell += out;
    }
  }
  });
  part.combine_each([&](const AssignStats& p) {
    st.outside += p.outside;
    st.poles += p.poles;
    st.seam_faces += p.seam_faces;
    st.outside_cell += p.outside_cell;
  });
}

// ---- Refinement for --max-uv-error ----

// The exact UV of an interior point of face f, unwrapped to lie near `near` (the linear interpolation).
bool exact_near(const Context& cx, const Polygons& g, size_t f, int side, const Vec3d& p, const Vec3d& n, const Vec2d& near,
                Vec2d& out) {
  Sample s = sample_point(cx, p, n, side, f, false);
  if (s.miss) return false;
  out = Vec2d(s.uv.u, s.uv.v);
  const double span = theta_span(*cx.surface);
  if (span > 0) {
    if (!s.uv.theta_defined) out[0] = near[0];
    const double period = 2 * M_PI / span;
    out[0] += std::nearbyint((near[0] - out[0]) / period) * period;
  }
  if (!s.uv.v_defined) out[1] = near[1];
  return true;
}

// Tests every face edge's midpoint and each fan triangle's centroid; returns the largest error and fills the marks.
//
// At a pole or on the axis u has no value of its own (the corner carries its face's mean u), so u errors on edges
// and triangles that touch such a corner are not counted: refining there cannot reduce them, and on the surface
// they are errors of zero length. v errors are counted everywhere.
double measure(const Context& cx, const Polygons& g, const std::vector<Vec2d>& uv, const std::vector<char>& pole, double tol,
               std::unordered_map<uint64_t, int>& edge_marks) {
  const bool is_box = std::holds_alternative<BoxSurface>(*cx.surface);
  const size_t nf = g.faces();
  std::vector<double> face_err(nf, 0);
  std::vector<std::vector<uint64_t>> local_marks(nf);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 1024), [&](const auto& r) {
    for (size_t f = r.begin(); f < r.end(); ++f) {
      const uint32_t b = g.offs[f], e = g.offs[f + 1];
      const int side = is_box ? box_side(cx, g, f) : 0;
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
        if (!exact_near(cx, g, f, side, m, unit_or_zero(normal(k) + normal(k2)), lin, ex)) continue;
        const double eu = (pole[k] || pole[k2]) ? 0.0 : std::abs(ex[0] - lin[0]);
        const double err = std::max(eu, std::abs(ex[1] - lin[1]));
        worst = std::max(worst, err);
        if (err > tol) local_marks[f].push_back(EdgeKey::of(g.cv[k], g.cv[k2]));
      }
      // Centroids of the fan triangles (the face itself for a triangle).
      for (uint32_t k = b + 1; k + 1 < e; ++k) {
        const Vec3d m = (g.P[g.cv[b]] + g.P[g.cv[k]] + g.P[g.cv[k + 1]]) / 3.0;
        const Vec2d lin = (uv[b] + uv[k] + uv[k + 1]) / 3.0;
        Vec2d ex;
        if (!exact_near(cx, g, f, side, m, unit_or_zero(normal(b) + normal(k) + normal(k + 1)), lin, ex)) continue;
        const double eu = (pole[b] || pole[k] || pole[k + 1]) ? 0.0 : std::abs(ex[0] - lin[0]);
        const double err = std::max(eu, std::abs(ex[1] - lin[1]));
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
          if (pole[k]) touches_pole = true;
          else ulo = std::min(ulo, uv[k][0]), uhi = std::max(uhi, uv[k][0]);
        }
        const bool wide_fan = touches_pole && uhi - ulo > 0.125 * (2 * M_PI / std::max(theta_span(*cx.surface), 1e-300));
        for (uint32_t k = b; k < e; ++k) {
          const uint32_t k2 = k + 1 < e ? k + 1 : b;
          if (!wide_fan || (!pole[k] && !pole[k2])) local_marks[f].push_back(EdgeKey::of(g.cv[k], g.cv[k2]));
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

}  // namespace

bool map_point(const Surface& s, Via via, const Vec3d& p, const Vec3d& n, const Vec3d& centroid, int side, SurfaceUV& out) {
  ProjectOptions opt;
  opt.via = via;
  Context cx{&s, &opt, frame_of(s).local(centroid), &frame_of(s)};
  return map_local(cx, via, p, n, side, out);
}

ProjectReport project_mesh(Mesh& mesh, const ProjectOptions& opt) {
  if (mesh.om.n_faces() == 0) throw MeshError(mesh.source, "the mesh has no faces to map");
  ProjectReport rep;
  const Centroid cen = mesh_centroid(mesh.om);
  rep.centroid = opt.centroid.value_or(cen.point);
  rep.centroid_is_volume = !opt.centroid && cen.volume;
  rep.surface = fit_surface(mesh.om, opt, cen.point);
  Context cx{&rep.surface, &opt, frame_of(rep.surface).local(rep.centroid), &frame_of(rep.surface)};
  if (opt.max_uv_error > 0) {
    Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (auto v : mesh.om.vertices()) lo.minimize(mesh.om.point(v)), hi.maximize(mesh.om.point(v));
    cx.min_width = std::min(coordinate_resolution(mesh.om), 1e-6 * (hi - lo).norm());
  }

  Polygons g = from_mesh(mesh);
  prepare_normals(mesh, opt, g, rep.normals_used);
  rep.faces_before = g.faces();
  std::vector<Vec2d> uv;
  std::vector<char> pole;
  AssignStats st;
  std::unordered_map<uint64_t, int> all_splits;  // every edge split, over all rounds: edge key -> its midpoint
  try {
    std::vector<char> winds;
    assign(cx, g, uv, pole, st, &winds);
    // A face around the axis with no corner on it (a triangle around the pole of a closed scan) would get a u span of
    // more than half a turn. It contains the pole: split it there, the new vertex a pole like any other.
    std::vector<std::pair<uint32_t, Vec3d>> at;
    for (size_t f = 0; f < winds.size(); ++f) {
      if (!winds[f]) continue;
      const uint32_t b = g.offs[f], e = g.offs[f + 1];
      Vec3d n(0, 0, 0);
      const Vec3d l0 = cx.frame->local(g.P[g.cv[b]]);
      for (uint32_t k = b + 1; k + 1 < e; ++k)
        n += cross(cx.frame->local(g.P[g.cv[k]]) - l0, cx.frame->local(g.P[g.cv[k + 1]]) - l0);
      if (!(std::abs(n[2]) > 1e-9 * n.norm())) continue;  // parallel to the axis: the axis does not cross it
      const double t = dot(n, l0) / n[2];
      at.emplace_back(static_cast<uint32_t>(f), cx.frame->world(Vec3d(0, 0, t)));
    }
    if (!at.empty()) {
      g = split_faces_at(g, at);
      rep.axis_faces_split = at.size();
      st = AssignStats{};
      assign(cx, g, uv, pole, st);
    }
    if (opt.max_uv_error > 0) {
      while (true) {
        std::unordered_map<uint64_t, int> marks;
        rep.max_uv_error = measure(cx, g, uv, pole, opt.max_uv_error, marks);
        if (marks.empty()) {
          rep.stop_reason = "tolerance reached";
          break;
        }
        if (g.faces() >= opt.max_faces) {
          rep.refine_capped = true;
          rep.stop_reason = "face limit";
          break;
        }
        if (rep.refine_rounds >= opt.max_rounds) {
          rep.refine_capped = true;
          rep.stop_reason = "round limit";
          break;
        }
        Polygons next = split(g, marks);
        if (next.faces() > opt.max_faces) {  // a limit, never overshot: the round that would pass it is not taken
          rep.refine_capped = true;
          rep.stop_reason = "face limit";
          break;
        }
        g = std::move(next);
        for (const auto& [key, mid] : marks) all_splits.emplace(key, mid);
        ++rep.refine_rounds;
        if (opt.progress) opt.progress(rep.refine_rounds, g.faces());
        st = AssignStats{};
        assign(cx, g, uv, pole, st);
      }
    }
  } catch (const MeshError& e) {
    throw MeshError(mesh.source, e.diagnostic().message);
  }
  rep.faces_after = g.faces();
  rep.samples = (std::holds_alternative<BoxSurface>(rep.surface) || !g.CN.empty()) ? g.cv.size() : g.nv;
  rep.corners = g.cv.size();
  rep.misses = st.misses;
  rep.misses_mapped_by_surface = st.fallbacks;
  rep.outside = st.outside;
  rep.pole_corners = st.poles;
  rep.seam_faces = st.seam_faces;
  rep.box_faces_outside_cell = st.outside_cell;
  rep.zero_normals = st.zero_normals;

  if (rep.faces_after != rep.faces_before) {
    // Crease and corner tags follow the splits (a subdivision cage stays a valid cage).
    const SharpnessTags tags = carry_tags(mesh.sharpness, all_splits, rep.hole_tags_dropped);
    mesh = to_mesh(mesh, g, uv);
    mesh.sharpness = tags;
  } else {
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
  return rep;
}

}  // namespace texmap
