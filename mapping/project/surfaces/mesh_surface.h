// A mesh with UVs as the intermediate surface (--onto mesh --target CAGE): UV transfer from a cage or a retopology.
// O-mappings run through the ray engine (lines along normals and rays from the centroid: nearest hits; --via
// surface: the closest point), each bounded by max_distance. S is the target's own mapping: the barycentric
// interpolation of the hit triangle's corner UVs, in double on that triangle.
// Seams: a face whose corners land on more than one triangle is evaluated on one side of the target's seams, the side
// its centre lands on (face_side): every corner is mapped by the nearest triangle of the centre triangle's
// UV-continuous neighbourhood, the chart extended across its seam where a corner lies beyond it, so a face never
// interpolates across a seam.
#pragma once

#include "mapping/project/fit_input.h"
#include "mapping/project/project_options.h"
#include "mapping/project/surfaces/mesh_target.h"
#include "mesh/diagnostics.h"

#include <algorithm>
#include <limits>
#include <memory>

namespace texmap {

struct MeshSurface {
  static constexpr const char* name = "mesh";
  static constexpr unsigned accepts = PinTarget;
  static constexpr bool poles_on_axis = false;
  static constexpr bool face_dependent = false;
  static constexpr bool has_charts = true;  // faces may land across a seam: cut along it, or evaluated on one side
  Frame frame;  // identity: the target's own coordinates (the ray engine keeps its floats near its own centre)
  std::shared_ptr<const MeshTarget> target;
  double max_distance = std::numeric_limits<double>::infinity();
  NoiseLevel noise;

  double u_period() const { return 0; }
  double v_period() const { return 0; }

  static MeshSurface fit(const FitInput& in, const ProjectOptions& opt) {
    if (!opt.target) throw UsageError(field("ProjectOptions::target") + " is required for the mesh surface (a mesh with UVs)");
    MeshSurface m;
    m.target = opt.target;
    m.noise = in.noise;
    if (opt.max_distance < 0 || !std::isfinite(opt.max_distance))
      throw UsageError(field("ProjectOptions::max_distance") + " must be a positive distance (0: the target's diagonal)");
    m.max_distance = opt.max_distance > 0 ? opt.max_distance : opt.target->diagonal();
    return m;
  }
  FaceContext face_context(const Vec3d&) const { return {}; }

  SurfaceUV map(const SurfacePoint& p, const FaceContext& cx = {}) const {
    SurfaceUV s;
    int tri = p.element;
    if (cx.anchor >= 0) {
      // On the anchor's side: the nearest triangle of its UV-continuous neighbourhood; among triangles at the same
      // distance (a point on a vertex where the target's UVs differ, a cone point such as a pole) the one nearest the
      // anchor in the neighbourhood's breadth-first order.
      thread_local std::vector<int> side;
      target->region(cx.anchor, cx.center, cx.reach, side);
      const int nearest = target->nearest_of(side, p.q);
      // The point's own triangle where it is on this side and agrees there to rounding: the value its vertex has in
      // every other face, bit for bit (a vertex on an edge between two triangles of one chart is not a seam).
      if (p.element >= 0 && p.element != nearest && std::find(side.begin(), side.end(), p.element) != side.end() &&
          (target->uv_at(p.element, p.q) - target->uv_at(nearest, p.q)).norm() <= 1e-12)
        tri = p.element;
      else
        tri = nearest;
      s.beyond = (target->engine().closest_on_triangle(static_cast<size_t>(tri), p.q) - p.q).norm();
    } else if (tri < 0) {
      ClosestHit h;
      if (!target->engine().closest_point(p.q, std::numeric_limits<double>::infinity(), h)) return s;
      tri = h.triangle;
    }
    const Vec2d uv = target->uv_at(tri, p.q, &s.du, &s.dv);
    s.u = uv[0], s.v = uv[1];
    return s;
  }
  // Below this a point is on its side of a seam (not beyond it): rounding of the target's coordinates.
  double seam_tolerance() const { return 1e-9 * target->diagonal(); }
  // Whether a face's corners (points q[k], skip[k] = a miss) landed on more than one triangle: only then can the face
  // cross a seam of the target.
  static bool spans_elements(const SurfacePoint* q, const char* skip, size_t n) {
    int first = -1;
    for (size_t k = 0; k < n; ++k) {
      if (skip[k]) continue;
      if (first < 0) first = static_cast<int>(k);
      else if (q[k].element != q[first].element) return true;
    }
    return false;
  }
  // The context a face spanning several triangles is evaluated in: the side of the target's seams that the face's
  // centre (`centre`, where its O-mapping landed) lies on, over the face's surroundings (the corners' points).
  FaceContext face_side(const SurfacePoint& centre, const SurfacePoint* q, const char* skip, size_t n) const {
    FaceContext cx;
    if (centre.element < 0) return cx;
    cx.anchor = centre.element;
    cx.center = centre.q;
    double far = 0;
    for (size_t k = 0; k < n; ++k)
      if (!skip[k]) far = std::max(far, (q[k].q - centre.q).norm());
    cx.reach = 2 * far + 1e-12 * target->diagonal();
    return cx;
  }
  // Nearest hits ahead of o along d and (unless ahead_only) behind it, as ascending roots.
  Roots intersect(const Vec3d& o, const Vec3d& d, const FaceContext& = {}, double par_tol = 0, bool ahead_only = false) const {
    Roots r;
    const double dn = d.norm();
    if (!(dn > par_tol) || !(dn > 0)) return r;
    RayHit back, ahead;
    const double reach = max_distance / dn;
    const bool has_back = !ahead_only && target->engine().nearest_hit(o, -d, 0, reach, back);
    const bool has_ahead = target->engine().nearest_hit(o, d, 0, reach, ahead);
    if (has_back) r.add(-back.t, back.triangle);
    if (has_ahead) r.add(ahead.t, ahead.triangle);
    return r;
  }
  bool foot(const Vec3d& l, const FaceContext&, SurfacePoint& q) const {
    ClosestHit h;
    if (!target->engine().closest_point(l, max_distance, h)) return false;
    q = SurfacePoint(h.point, h.triangle);
    return true;
  }
  std::vector<SurfaceField> fields() const {
    return {{"target", {}, "ProjectOptions::target", ',', target->source()},
            {"target_triangles", {double(target->triangle_count())}},
            {"target_charts", {double(target->chart_count())}},
            {"target_seam_edges", {double(target->seam_edges())}},
            {"max_distance", {max_distance}, "ProjectOptions::max_distance"}};
  }
};

}  // namespace texmap
