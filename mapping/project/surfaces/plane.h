// S-mapping onto a plane (the seed's y-z projection, generalized): the plane through the frame's origin with
// normal a; u runs along r, v along s = a x r, over bounds [ul, ur] x [vl, vr] in object units:
//   (u, v) = ((x - ul) / (ur - ul), (y - vl) / (vr - vl)).
#pragma once

#include "mapping/project/fit_input.h"
#include "mapping/project/project_options.h"
#include "mesh/diagnostics.h"

namespace texmap {

struct PlaneSurface {
  static constexpr const char* name = "plane";
  static constexpr unsigned accepts = PinBounds;
  static constexpr bool poles_on_axis = false;
  static constexpr bool face_dependent = false;  // the face context is not needed to sample a point
  static constexpr bool has_charts = false;
  Frame frame;
  double ul = 0, ur = 1, vl = 0, vr = 1;
  NoiseLevel noise;

  double u_period() const { return 0; }
  double v_period() const { return 0; }

  static PlaneSurface fit(const FitInput& in, const ProjectOptions& opt) {
    PlaneSurface p;
    p.frame = in.frame;
    p.noise = in.noise;
    if (opt.bounds) {
      const auto& b = *opt.bounds;
      p.ul = b[0], p.ur = b[1], p.vl = b[2], p.vr = b[3];
      if (!(p.ur != p.ul) || !(p.vr != p.vl))
        throw UsageError(field("ProjectOptions::bounds") + ": UL:UR and VL:VR must be non-empty ranges");
    } else {
      p.ul = in.lo[0], p.ur = in.hi[0], p.vl = in.lo[1], p.vr = in.hi[1];
      // A mesh that is a line (or a point) seen along the axis: give the empty direction the other's size.
      if (!(p.ur > p.ul)) p.ul -= 0.5 * in.size, p.ur += 0.5 * in.size;
      if (!(p.vr > p.vl)) p.vl -= 0.5 * in.size, p.vr += 0.5 * in.size;
    }
    return p;
  }
  FaceContext face_context(const Vec3d&) const { return {}; }

  // (u, v) of a point given in local coordinates (its z is ignored: the point is on the plane).
  SurfaceUV map(const SurfacePoint& p, const FaceContext& = {}) const {
    SurfaceUV s;
    s.u = (p.q[0] - ul) / (ur - ul);
    s.v = (p.q[1] - vl) / (vr - vl);
    s.du = Vec3d(1 / (ur - ul), 0, 0);
    s.dv = Vec3d(0, 1 / (vr - vl), 0);
    return s;
  }
  // The surface point of (u, v), in world coordinates, with dP/du and dP/dv.
  Vec3d point(double u, double v, Vec3d* dpdu = nullptr, Vec3d* dpdv = nullptr) const {
    if (dpdu) *dpdu = (ur - ul) * frame.r;
    if (dpdv) *dpdv = (vr - vl) * frame.s;
    return frame.world(Vec3d(ul + u * (ur - ul), vl + v * (vr - vl), 0));
  }
  // The line o + t d (local coordinates) against the plane z = 0; a direction whose part along the normal is not
  // above par_tol (its rounding noise) is parallel to the plane: a miss.
  Roots intersect(const Vec3d& o, const Vec3d& d, const FaceContext& = {}, double par_tol = 0, bool = false) const {
    Roots r;
    if (std::abs(d[2]) > par_tol) r.add(-o[2] / d[2]);
    return r;
  }
  // The foot of p along the surface's own normal: orthographic projection.
  bool foot(const Vec3d& l, const FaceContext&, SurfacePoint& q) const {
    q = SurfacePoint(Vec3d(l[0], l[1], 0));
    return true;
  }
  std::vector<SurfaceField> fields() const { return {{"bounds", {ul, ur, vl, vr}, "ProjectOptions::bounds", ':'}}; }
};

}  // namespace texmap
