#include "fit_surface.h"

#include "mesh/diagnostics.h"
#include "mesh/parallel_each.h"

#include <Eigen/Eigenvalues>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>
#include <cmath>
#include <limits>
#include <tuple>

namespace texmap {

void local_extent(const PolyMesh& om, const Frame& f, Vec3d& lo, Vec3d& hi) {
  std::tie(lo, hi) = parallel_bounds(om.n_vertices(), [&](size_t i) { return f.local(om.point(OpenMesh::VertexHandle(static_cast<int>(i)))); });
}

void check_positive(double x, const char* what) {
  if (!(x > 0) || !std::isfinite(x)) throw UsageError(field(what) + " must be positive and finite");
}

// The resolution of the input's coordinates: the largest spacing of the grid its numbers lie on, read from the numbers
// themselves. A coordinate that is a float32 value resolves to float's ulp; one written with 6 decimals to 1e-6; a
// full double to its own ulp. A centre fitted from such data (centroid, lowest point) can be off by about this much
// from the centre the data were made around, so a point closer to the fitted axis than this cannot be told from one
// on it (CGAL's icosphere: 6-decimal coordinates, poles exactly on the axis, a centroid 1e-10 off).
double coordinate_resolution(const PolyMesh& om) {
  const size_t n = om.n_vertices();
  const size_t step = std::max<size_t>(1, n / 65536);
  // Over a sample of the coordinates, in parallel (every part is a min, a max or an and: the same for any order).
  struct Grid {
    double decimal = std::numeric_limits<double>::infinity(), float_ulp = 0, double_ulp = 0;
    bool all_float = true;
  };
  const Grid g = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, (n + step - 1) / step, 4096), Grid{},
      [&](const tbb::blocked_range<size_t>& r, Grid acc) {
        char buf[64];
        for (size_t s = r.begin(); s < r.end(); ++s) {
          const Vec3d& p = om.point(OpenMesh::VertexHandle(static_cast<int>(s * step)));
          for (int k = 0; k < 3; ++k) {
            const double x = p[k];
            if (x == 0 || !std::isfinite(x)) continue;
            const float xf = static_cast<float>(x);
            if (static_cast<double>(xf) == x) acc.float_ulp = std::max(acc.float_ulp, double(std::abs(std::nextafter(xf, 0.0f) - xf)));
            else acc.all_float = false;
            acc.double_ulp = std::max(acc.double_ulp, std::abs(std::nextafter(x, 0.0) - x));
            // The shortest decimal that reads back as x: the place of its last digit. Every coordinate of a file
            // written with D decimals lies on the 10^-D grid (some by chance on a coarser one), so the grid is the
            // finest place seen.
            const auto res = std::to_chars(buf, buf + sizeof buf, x);
            const std::string_view t(buf, static_cast<size_t>(res.ptr - buf));
            const size_t e = t.find('e');
            const std::string_view mant = t.substr(0, e);
            int exp10 = 0;
            if (e != std::string_view::npos) {
              const char* q = t.data() + e + 1;
              if (*q == '+') ++q;
              std::from_chars(q, t.data() + t.size(), exp10);
            }
            const size_t dot = mant.find('.');
            const int frac = dot == std::string_view::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
            acc.decimal = std::min(acc.decimal, std::pow(10.0, exp10 - frac));
          }
        }
        return acc;
      },
      [](Grid a, const Grid& b) {
        a.decimal = std::min(a.decimal, b.decimal), a.float_ulp = std::max(a.float_ulp, b.float_ulp);
        a.double_ulp = std::max(a.double_ulp, b.double_ulp), a.all_float = a.all_float && b.all_float;
        return a;
      });
  if (g.all_float && g.float_ulp > 0) return g.float_ulp;  // float32 data (binary PLY, STL, Draco)
  return std::isfinite(g.decimal) ? std::max(g.decimal, g.double_ulp) : g.double_ulp;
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

Surface fit_surface(const PolyMesh& om, const ProjectOptions& opt, const Vec3d& centroid, std::optional<double> resolution) {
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
  const double pole_eps = opt.center ? axis_eps : std::max(axis_eps, std::min(resolution ? *resolution : coordinate_resolution(om), 1e-6 * size));
  // Normals computed from positions carry that error divided by the edge lengths they come from.
  const double edge_sum = opt.via != Via::Normal ? 0.0  // only lines along normals use it
                                                 : parallel_sum(om.n_edges(), [&](size_t e) {
                                                     return om.calc_edge_length(OpenMesh::EdgeHandle(static_cast<int>(e)));
                                                   });
  const double mean_edge = om.n_edges() && edge_sum > 0 ? edge_sum / om.n_edges() : size;
  NoiseLevel noise;
  noise.position = axis_eps;
  noise.direction = std::max(16 * std::numeric_limits<double>::epsilon(), mean_edge > 0 ? 4 * axis_eps / mean_edge : 0.0);
  const auto kind = surface_index(opt.onto);
  if (!kind) throw UsageError(field("ProjectOptions::onto") + " '" + opt.onto + "' is not a surface (" + surface_names() + ")");
  const FitInput in{om, frame, lo, hi, size, noise, pole_eps, opt.center.has_value()};
  return fit_surface_at(*kind, in, opt);
}


}  // namespace texmap
