#include "fit_surface.h"

#include "mesh/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace texmap {
namespace {

// Extent of the mesh in the frame's local coordinates.
void local_extent(const PolyMesh& om, const Frame& f, Vec3d& lo, Vec3d& hi) {
  lo = Vec3d(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (auto v : om.vertices()) {
    const Vec3d l = f.local(om.point(v));
    lo.minimize(l);
    hi.maximize(l);
  }
}

void check_positive(double x, const char* what) {
  if (!(x > 0) || !std::isfinite(x)) throw UsageError(std::string(what) + " must be positive and finite");
}

}  // namespace

const char* to_string(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::Plane: return "plane";
    case SurfaceKind::Cylinder: return "cylinder";
    case SurfaceKind::Sphere: return "sphere";
    case SurfaceKind::Box: return "box";
  }
  return "?";
}
const char* to_string(Via v) {
  switch (v) {
    case Via::Normal: return "normal";
    case Via::Centroid: return "centroid";
    case Via::Surface: return "surface";
  }
  return "?";
}

Surface fit_surface(const PolyMesh& om, const ProjectOptions& opt, const Vec3d& centroid) {
  const Vec3d c = opt.center.value_or(centroid);
  Frame frame = make_frame(c, opt.axis, opt.ref);
  Vec3d lo, hi;
  local_extent(om, frame, lo, hi);
  const double size = std::max((hi - lo).norm(), std::numeric_limits<double>::min());
  // Local coordinates p - c carry an absolute rounding error of a few ulps of the largest coordinate: closer to the
  // axis than that, an angle around it is noise, so such points count as on the axis.
  double mag = 0;
  for (int k = 0; k < 3; ++k) mag = std::max(mag, std::abs(frame.c[k]));
  const double axis_eps = 16 * std::numeric_limits<double>::epsilon() * (mag + size);
  // Normals computed from positions carry that error divided by the edge lengths they come from.
  double edge_sum = 0;
  if (opt.via == Via::Normal)  // only lines along normals use it
    for (auto e : om.edges()) edge_sum += om.calc_edge_length(e);
  const double mean_edge = om.n_edges() && edge_sum > 0 ? edge_sum / om.n_edges() : size;
  NoiseLevel noise;
  noise.position = axis_eps;
  noise.direction = std::max(16 * std::numeric_limits<double>::epsilon(), mean_edge > 0 ? 4 * axis_eps / mean_edge : 0.0);
  switch (opt.onto) {
    case SurfaceKind::Plane: {
      PlaneSurface p;
      p.frame = frame;
      p.noise = noise;
      if (opt.bounds) {
        const auto& b = *opt.bounds;
        p.ul = b[0], p.ur = b[1], p.vl = b[2], p.vr = b[3];
        if (!(p.ur != p.ul) || !(p.vr != p.vl)) throw UsageError("--bounds: UL:UR and VL:VR must be non-empty ranges");
      } else {
        p.ul = lo[0], p.ur = hi[0], p.vl = lo[1], p.vr = hi[1];
        // A mesh that is a line (or a point) seen along the axis: give the empty direction the other's size.
        if (!(p.ur > p.ul)) p.ul -= 0.5 * size, p.ur += 0.5 * size;
        if (!(p.vr > p.vl)) p.vl -= 0.5 * size, p.vr += 0.5 * size;
      }
      return p;
    }
    case SurfaceKind::Cylinder: {
      CylinderSurface s;
      if (!opt.center) {
        // Axis through the centroid; the base circle's centre at the lowest point along the axis. Moving the centre
        // rounds: the lowest point may land an ulp below the base (v < 0). Step the centre down until it is not.
        const Vec3d c0 = frame.c;
        double step = lo[2];
        for (int it = 0; it < 64; ++it) {
          frame.c = c0 + step * frame.a;
          local_extent(om, frame, lo, hi);
          if (lo[2] >= 0) break;
          step += 2 * lo[2] - std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(step)) * (it + 1);
        }
      }
      s.frame = frame;
      double rmax = 0;
      for (auto v : om.vertices()) {
        const Vec3d l = frame.local(om.point(v));
        rmax = std::max(rmax, std::hypot(l[0], l[1]));
      }
      s.R = opt.radius.value_or(rmax > 0 ? rmax : size);
      s.axis_eps = axis_eps;
      s.noise = noise;
      s.H = opt.height.value_or(hi[2] - lo[2] > 0 ? hi[2] - std::min(0.0, lo[2]) : size);
      check_positive(s.R, "--radius");
      check_positive(s.H, "--height");
      return s;
    }
    case SurfaceKind::Sphere: {
      SphereSurface s;
      s.frame = frame;
      double rmax = 0;
      for (auto v : om.vertices()) rmax = std::max(rmax, (om.point(v) - frame.c).norm());
      s.R = opt.radius.value_or(rmax > 0 ? rmax : size);
      s.axis_eps = axis_eps;
      s.noise = noise;
      check_positive(s.R, "--radius");
      if (opt.theta_deg) {
        s.t0 = (*opt.theta_deg)[0] * M_PI / 180, s.t1 = (*opt.theta_deg)[1] * M_PI / 180;
        if (!(s.t1 > s.t0) || s.t1 - s.t0 > 2 * M_PI + 1e-12)
          throw UsageError("--theta T0:T1 needs T0 < T1 and T1 - T0 <= 360 degrees");
      }
      if (opt.phi_deg) {
        s.f0 = (*opt.phi_deg)[0] * M_PI / 180, s.f1 = (*opt.phi_deg)[1] * M_PI / 180;
        if (!(s.f1 > s.f0) || s.f0 < 0 || s.f1 > M_PI + 1e-12)
          throw UsageError("--phi F0:F1 needs 0 <= F0 < F1 <= 180 degrees");
      }
      return s;
    }
    case SurfaceKind::Box: {
      BoxSurface b;
      b.frame = frame;
      b.noise = noise;
      b.lo = lo, b.hi = hi;
      for (int k = 0; k < 3; ++k)
        if (!(b.hi[k] > b.lo[k])) b.lo[k] -= 0.5 * size, b.hi[k] += 0.5 * size;  // flat mesh: give the box depth
      return b;
    }
  }
  throw UsageError("unknown surface");
}

}  // namespace texmap
