// O-mappings against closed forms: a sphere mesh concentric with the intermediate sphere gives the same (u,v) under
// all three; an ellipsoid and a cone-like cylinder give the differences the geometry predicts.
#include "mapping/project/project_mesh.h"
#include "mesh/diagnostics.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

// Closed form of the whole-sphere mapping of direction d (z up, u from +x): an independent formula.
Vec2d sphere_uv_of_direction(const Vec3d& d) {
  double th = std::atan2(d[1], d[0]);
  if (th < 0) th += 2 * M_PI;
  const double phi = std::acos(std::clamp(d[2] / d.norm(), -1.0, 1.0));
  return Vec2d(th / (2 * M_PI), 1 - phi / M_PI);
}

// Compares u modulo 1 (a corner may sit one period away after unwrapping).
double u_dist(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, std::abs(d - 1));
}

TEST(Projections, ConcentricSphereSameUnderAllThree) {
  const Vec3d c(0.25, -0.5, 2.0);
  for (Via via : {Via::Normal, Via::Centroid, Via::Surface}) {
    Mesh m = shapes::uv_sphere(24, 12, 1.0, c);
    ProjectOptions o;
    o.onto = "sphere";
    o.via = via;
    o.center = c;
    o.radius = 1.5;  // a larger concentric sphere: every line still hits it radially
    o.centroid = c;
    // Input normals exactly radial, so the normal line is the radial line.
    m.attrs.vertex_normals = true;
    request_attributes(m);
    for (auto v : m.om.vertices()) m.om.set_normal(v, (m.om.point(v) - c).normalized());
    const ProjectReport r = project_mesh(m, o);
    EXPECT_EQ(r.misses, 0u);
    double worst = 0;
    for (auto f : m.om.faces())
      for (auto h : m.om.fh_range(f)) {
        const Vec3d d = m.om.point(m.om.to_vertex_handle(h)) - c;
        if (std::hypot(d[0], d[1]) < 1e-9) continue;  // poles: u from the face, checked elsewhere
        const Vec2d want = sphere_uv_of_direction(d), got = m.om.texcoord2D(h);
        worst = std::max({worst, u_dist(got[0], want[0]), std::abs(got[1] - want[1])});
      }
    EXPECT_LT(worst, 1e-12) << to_string(via);
  }
}

TEST(Projections, EllipsoidNormalDiffersAsTheGeometrySays) {
  // Ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 inside the sphere of radius R, centred at the origin.
  const double a = 1.0, b = 0.6, cz = 0.8, R = 2.0;
  Mesh m = shapes::uv_sphere(32, 16);
  for (auto v : m.om.vertices()) {
    Vec3d p = m.om.point(v);
    m.om.set_point(v, Vec3d(a * p[0], b * p[1], cz * p[2]));
  }
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) {
    const Vec3d p = m.om.point(v);
    m.om.set_normal(v, Vec3d(p[0] / (a * a), p[1] / (b * b), p[2] / (cz * cz)).normalized());
  }
  for (Via via : {Via::Normal, Via::Centroid, Via::Surface}) {
    Mesh w = m;
    ProjectOptions o;
    o.onto = "sphere";
    o.via = via;
    o.center = Vec3d(0, 0, 0);
    o.centroid = Vec3d(0, 0, 0);
    o.radius = R;
    project_mesh(w, o);
    double worst = 0;
    for (auto f : w.om.faces())
      for (auto h : w.om.fh_range(f)) {
        const auto v = w.om.to_vertex_handle(h);
        const Vec3d p = w.om.point(v);
        if (std::hypot(p[0], p[1]) < 1e-9) continue;
        Vec3d q = p;  // centroid and surface: the direction of p itself
        if (via == Via::Normal) {
          // |p + t n|^2 = R^2 with t >= 0 (p is inside): t = -p.n + sqrt((p.n)^2 - |p|^2 + R^2).
          const Vec3d n = w.om.normal(v);
          const double pn = dot(p, n);
          q = p + (-pn + std::sqrt(pn * pn - p.sqrnorm() + R * R)) * n;
        }
        const Vec2d want = sphere_uv_of_direction(q), got = w.om.texcoord2D(h);
        worst = std::max({worst, u_dist(got[0], want[0]), std::abs(got[1] - want[1])});
      }
    EXPECT_LT(worst, 1e-12) << to_string(via);
  }
}

TEST(Projections, ConeLikeCylinderNormalShiftsV) {
  // Surface of revolution r(z) = 1 + k z, z in [0, 2], projected onto the cylinder R = 2 (axis z, base at 0, H = 2).
  const double k = 0.2, R = 2.0, H = 2.0;
  Mesh m = shapes::cylinder(24, 8, 1.0, 2.0);
  for (auto v : m.om.vertices()) {
    const Vec3d p = m.om.point(v);
    const double r = 1 + k * p[2];
    m.om.set_point(v, Vec3d(r * p[0], r * p[1], p[2]));
  }
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) {
    const Vec3d p = m.om.point(v);
    const double th = std::atan2(p[1], p[0]);
    m.om.set_normal(v, Vec3d(std::cos(th), std::sin(th), -k).normalized());
  }
  for (Via via : {Via::Normal, Via::Surface}) {
    Mesh w = m;
    ProjectOptions o;
    o.onto = "cylinder";
    o.via = via;
    o.center = Vec3d(0, 0, 0);
    o.radius = R;
    o.height = H;
    project_mesh(w, o);
    double worst = 0;
    for (auto f : w.om.faces())
      for (auto h : w.om.fh_range(f)) {
        const Vec3d p = w.om.point(w.om.to_vertex_handle(h));
        double th = std::atan2(p[1], p[0]);
        if (th < 0) th += 2 * M_PI;
        const double r = 1 + k * p[2];
        // Along the normal (cos, sin, -k)/|.|: the radius grows by 1/|.| per unit t and z drops by k/|.|, so at
        // radius R: z' = z - k (R - r).
        const double z = via == Via::Normal ? p[2] - k * (R - r) : p[2];
        const Vec2d got = w.om.texcoord2D(h);
        worst = std::max({worst, u_dist(got[0], th / (2 * M_PI)), std::abs(got[1] - z / H)});
      }
    EXPECT_LT(worst, 1e-12) << to_string(via);
  }
}

TEST(Projections, MissesFallBackErrorOrKeep) {
  // A flat disc facing +z projected onto a z-axis cylinder along its normals: every line is parallel to the axis.
  Mesh m = shapes::grid(4, 4);
  for (auto v : m.om.vertices()) m.om.set_point(v, m.om.point(v) - Vec3d(0.5, 0.5, 0));
  ProjectOptions o;
  o.onto = "cylinder";
  o.via = Via::Normal;
  o.radius = 2;
  o.center = Vec3d(0, 0, -1);
  o.height = 2;
  Mesh a = m;
  ProjectReport r = project_mesh(a, o);
  // Every line misses; the misses are counted whatever --on-miss does (issue 15), and all of them fell back to --via
  // surface.
  EXPECT_EQ(r.misses, a.om.n_vertices());
  EXPECT_EQ(r.misses_mapped_by_surface, a.om.n_vertices());
  // Fallback is the radial projection: u from the angle of the point, v = (z + 1) / 2 = 0.5.
  for (auto f : a.om.faces())
    for (auto h : a.om.fh_range(f)) EXPECT_NEAR(a.om.texcoord2D(h)[1], 0.5, 1e-15);
  o.on_miss = OnMiss::Error;
  Mesh b = m;
  EXPECT_THROW(project_mesh(b, o), MeshError);
  o.on_miss = OnMiss::Keep;
  Mesh c = m;
  r = project_mesh(c, o);
  EXPECT_EQ(r.misses, c.om.n_vertices());
  // The grid's own UVs (x + 0.5, y + 0.5) were kept.
  for (auto f : c.om.faces())
    for (auto h : c.om.fh_range(f)) {
      const Vec3d p = c.om.point(c.om.to_vertex_handle(h));
      EXPECT_EQ(c.om.texcoord2D(h), Vec2d(p[0] + 0.5, p[1] + 0.5));
    }
}

TEST(Projections, ZeroNormalsAndZeroAreaFacesStayFinite) {
  Mesh m = shapes::uv_sphere(8, 4);
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) m.om.set_normal(v, Vec3d(0, 0, 0));
  // Collapse one face to a point.
  ProjectOptions o;
  o.onto = "sphere";
  o.via = Via::Normal;
  const ProjectReport r = project_mesh(m, o);
  EXPECT_EQ(r.zero_normals, m.om.n_vertices());
  for (auto h : m.om.halfedges())
    if (!m.om.is_boundary(h)) { EXPECT_TRUE(std::isfinite(m.om.texcoord2D(h)[0]) && std::isfinite(m.om.texcoord2D(h)[1])); }
  Mesh z = shapes::uv_sphere(8, 4);
  for (auto v : z.om.vertices()) z.om.set_point(v, Vec3d(1, 2, 3));  // every face zero-area, all points equal
  for (std::string k : {"plane", "cylinder", "sphere", "box", "torus"})
    for (Via via : {Via::Normal, Via::Centroid, Via::Surface}) {
      Mesh w = z;
      o.onto = k;
      o.via = via;
      project_mesh(w, o);
      for (auto h : w.om.halfedges())
        if (!w.om.is_boundary(h)) { ASSERT_TRUE(std::isfinite(w.om.texcoord2D(h)[0]) && std::isfinite(w.om.texcoord2D(h)[1])); }
    }
}

}  // namespace
}  // namespace texmap
