#include "fit_surface.h"

#include "mesh/diagnostics.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>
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
  if (!(x > 0) || !std::isfinite(x)) throw UsageError(field(what) + " must be positive and finite");
}

}  // namespace

// The resolution of the input's coordinates: the largest spacing of the grid its numbers lie on, read from the numbers
// themselves. A coordinate that is a float32 value resolves to float's ulp; one written with 6 decimals to 1e-6; a
// full double to its own ulp. A centre fitted from such data (centroid, lowest point) can be off by about this much
// from the centre the data were made around, so a point closer to the fitted axis than this cannot be told from one
// on it (CGAL's icosphere: 6-decimal coordinates, poles exactly on the axis, a centroid 1e-10 off).
double coordinate_resolution(const PolyMesh& om) {
  const size_t n = om.n_vertices();
  const size_t step = std::max<size_t>(1, n / 65536);
  double decimal = std::numeric_limits<double>::infinity(), float_ulp = 0, double_ulp = 0;
  bool all_float = true;
  char buf[64];
  for (size_t i = 0; i < n; i += step) {
    const Vec3d& p = om.point(OpenMesh::VertexHandle(static_cast<int>(i)));
    for (int k = 0; k < 3; ++k) {
      const double x = p[k];
      if (x == 0 || !std::isfinite(x)) continue;
      const float xf = static_cast<float>(x);
      if (static_cast<double>(xf) == x) float_ulp = std::max(float_ulp, double(std::abs(std::nextafter(xf, 0.0f) - xf)));
      else all_float = false;
      double_ulp = std::max(double_ulp, std::abs(std::nextafter(x, 0.0) - x));
      // The shortest decimal that reads back as x: the place of its last digit. Every coordinate of a file written
      // with D decimals lies on the 10^-D grid (some by chance on a coarser one), so the grid is the finest place seen.
      const auto res = std::to_chars(buf, buf + sizeof buf, x);
      const std::string_view t(buf, static_cast<size_t>(res.ptr - buf));
      const size_t e = t.find('e');
      const std::string_view mant = t.substr(0, e);
      const int exp10 = e == std::string_view::npos ? 0 : std::atoi(std::string(t.substr(e + 1)).c_str());
      const size_t dot = mant.find('.');
      const int frac = dot == std::string_view::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
      decimal = std::min(decimal, std::pow(10.0, exp10 - frac));
    }
  }
  if (all_float && float_ulp > 0) return float_ulp;  // float32 data (binary PLY, STL, Draco)
  return std::isfinite(decimal) ? std::max(decimal, double_ulp) : double_ulp;
}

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

Vec3d principal_axis(const PolyMesh& om) {
  // Second moments of each fan triangle (a, b, c; area A): A/12 (sum_i v_i v_i^T + (sum_i v_i)(sum_i v_i)^T), taken
  // about the first vertex for accuracy far from the origin, then moved to the area centroid.
  const Vec3d o = om.n_vertices() ? om.point(OpenMesh::VertexHandle(0)) : Vec3d(0, 0, 0);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Vector3d S = Eigen::Vector3d::Zero();
  double area = 0;
  for (auto f : om.faces()) {
    auto h = om.halfedge_handle(f);
    const Vec3d p0 = om.point(om.to_vertex_handle(h)) - o;
    h = om.next_halfedge_handle(h);
    for (size_t k = 2; k < om.valence(f); ++k) {
      const Vec3d p1 = om.point(om.to_vertex_handle(h)) - o;
      h = om.next_halfedge_handle(h);
      const Vec3d p2 = om.point(om.to_vertex_handle(h)) - o;
      const double A = 0.5 * cross(p1 - p0, p2 - p0).norm();
      const Eigen::Vector3d a(p0[0], p0[1], p0[2]), b(p1[0], p1[1], p1[2]), c(p2[0], p2[1], p2[2]);
      const Eigen::Vector3d s = a + b + c;
      M += A / 12 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
      S += A / 3 * s;
      area += A;
    }
  }
  if (!(area > 0)) throw MeshError("", field("ProjectOptions::axis_auto") + ": the mesh has no surface area to take a principal axis from");
  const Eigen::Vector3d m = S / area;
  const Eigen::Matrix3d C = M / area - m * m.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d e = es.eigenvectors().col(2);  // eigenvalues ascending: the last is the largest
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(e[k]) > std::abs(e[big]) + 1e-12) big = k;
  if (e[big] < 0) e = -e;
  return Vec3d(e[0], e[1], e[2]).normalized();
}

Surface fit_surface(const PolyMesh& om, const ProjectOptions& opt, const Vec3d& centroid) {
  const Vec3d c = opt.center.value_or(centroid);
  Vec3d axis = opt.axis, ref = opt.ref;
  if (opt.axis_auto) {
    axis = principal_axis(om);
    // The default reference is +x; across an axis near x take +y instead.
    if (std::abs(dot(ref.normalized(), axis)) > 0.99) ref = std::abs(axis[1]) < 0.9 ? Vec3d(0, 1, 0) : Vec3d(0, 0, 1);
  }
  Frame frame = make_frame(c, axis, ref);
  Vec3d lo, hi;
  local_extent(om, frame, lo, hi);
  const double size = std::max((hi - lo).norm(), std::numeric_limits<double>::min());
  // Local coordinates p - c carry an absolute rounding error of a few ulps of the largest coordinate: closer to the
  // axis than that, an angle around it is noise, so such points count as on the axis.
  double mag = 0;
  for (int k = 0; k < 3; ++k) mag = std::max(mag, std::abs(frame.c[k]));
  const double axis_eps = 16 * std::numeric_limits<double>::epsilon() * (mag + size);
  // Poles and axis points: also within the error of a fitted centre (the data's own resolution, see above).
  // Never more than 1e-6 of the mesh's size: past that a point is off the axis whatever the data's grid.
  const double pole_eps = opt.center ? axis_eps : std::max(axis_eps, std::min(coordinate_resolution(om), 1e-6 * size));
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
        if (!(p.ur != p.ul) || !(p.vr != p.vl)) throw UsageError(field("ProjectOptions::bounds") + ": UL:UR and VL:VR must be non-empty ranges");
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
      s.axis_eps = pole_eps;
      s.noise = noise;
      s.H = opt.height.value_or(hi[2] - lo[2] > 0 ? hi[2] - std::min(0.0, lo[2]) : size);
      check_positive(s.R, "ProjectOptions::radius");
      check_positive(s.H, "ProjectOptions::height");
      return s;
    }
    case SurfaceKind::Sphere: {
      SphereSurface s;
      s.frame = frame;
      double rmax = 0;
      for (auto v : om.vertices()) rmax = std::max(rmax, (om.point(v) - frame.c).norm());
      s.R = opt.radius.value_or(rmax > 0 ? rmax : size);
      s.axis_eps = pole_eps;
      s.noise = noise;
      check_positive(s.R, "ProjectOptions::radius");
      if (opt.theta_deg) {
        s.t0 = (*opt.theta_deg)[0] * M_PI / 180, s.t1 = (*opt.theta_deg)[1] * M_PI / 180;
        if (!(s.t1 > s.t0) || s.t1 - s.t0 > 2 * M_PI + 1e-12)
          throw UsageError(field("ProjectOptions::theta_deg") + " T0:T1 needs T0 < T1 and T1 - T0 <= 360 degrees");
      }
      if (opt.phi_deg) {
        s.f0 = (*opt.phi_deg)[0] * M_PI / 180, s.f1 = (*opt.phi_deg)[1] * M_PI / 180;
        if (!(s.f1 > s.f0) || s.f0 < 0 || s.f1 > M_PI + 1e-12)
          throw UsageError(field("ProjectOptions::phi_deg") + " F0:F1 needs 0 <= F0 < F1 <= 180 degrees");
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
