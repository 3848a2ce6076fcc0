// A mesh with UVs as the intermediate surface (--onto mesh --target CAGE): UV transfer from a cage or a retopology.
// O-mappings run through the ray engine (lines along normals and rays from the centroid: nearest hits; --via
// surface: the closest point), each bounded by max_distance. S is the target's own mapping: the barycentric
// interpolation of the hit triangle's corner UVs, in double on that triangle.
// Seams: FaceContext::chart names the chart a face is evaluated in; a point whose triangle lies in another chart is
// mapped by the affine map of the nearest triangle of the face's chart (that chart extended across its seam), so a
// face never interpolates across the target's seam.
#pragma once

#include "mapping/project/fit_input.h"
#include "mapping/project/project_options.h"
#include "mapping/project/surfaces/mesh_target.h"
#include "mesh/diagnostics.h"

#include <limits>
#include <memory>

namespace texmap {

struct MeshSurface {
  static constexpr const char* name = "mesh";
  static constexpr unsigned accepts = PinTarget;
  static constexpr bool poles_on_axis = false;
  static constexpr bool face_dependent = false;
  static constexpr bool has_charts = true;  // faces whose corners land in different charts are evaluated in one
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
    if (tri < 0) {
      ClosestHit h;
      if (!target->engine().closest_point(p.q, std::numeric_limits<double>::infinity(), h)) return s;
      tri = h.triangle;
    }
    if (cx.chart >= 0 && target->chart(tri) != cx.chart) {
      ClosestHit h;
      if (target->engine().closest_point(p.q, std::numeric_limits<double>::infinity(), h, cx.chart)) tri = h.triangle;
    }
    const Vec2d uv = target->uv_at(tri, p.q, &s.du, &s.dv);
    s.u = uv[0], s.v = uv[1];
    s.chart = target->chart(tri);
    return s;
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
