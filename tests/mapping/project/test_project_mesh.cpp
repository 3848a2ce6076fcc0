// Per-corner assignment over whole meshes: seams, poles, the box's whole faces, extremes of scale and offset,
// and --max-uv-error checked by dense sampling independent of the refinement's own test points.
#include "mapping/project/project_mesh.h"
#include "tests/support/map_point.h"
#include "mapping/uv_quality.h"
#include "mesh/normals.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

std::vector<Vec2d> face_uvs(const Mesh& m, OpenMesh::FaceHandle f) {
  std::vector<Vec2d> r;
  for (auto h : m.om.fh_range(f)) r.push_back(m.om.texcoord2D(h));
  return r;
}

TEST(ProjectMesh, SeamFacesHaveContinuousUAndTrueWidth) {
  const int seg = 20;
  for (std::string k : {"sphere", "cylinder"}) {
    // Rotate the mesh a little so no vertex sits exactly on the seam, and once with vertices exactly on it.
    for (double rot : {0.0, 0.013}) {
      Mesh m = k == "sphere" ? shapes::uv_sphere(seg, 10) : shapes::cylinder(seg, 4);
      for (auto v : m.om.vertices()) {
        const Vec3d p = m.om.point(v);
        m.om.set_point(v, Vec3d(std::cos(rot) * p[0] - std::sin(rot) * p[1], std::sin(rot) * p[0] + std::cos(rot) * p[1], p[2]));
      }
      ProjectOptions o;
      o.onto = k;
      const ProjectReport r = project_mesh(m, o);
      EXPECT_GT(r.seam_faces, 0u);
      for (auto f : m.om.faces()) {
        double lo = 1e9, hi = -1e9;
        for (auto h : m.om.fh_range(f)) {
          const Vec3d p = m.om.point(m.om.to_vertex_handle(h));
          if (std::hypot(p[0], p[1]) < 1e-12) continue;  // pole
          lo = std::min(lo, m.om.texcoord2D(h)[0]);
          hi = std::max(hi, m.om.texcoord2D(h)[0]);
        }
        // Every face of these meshes spans exactly one segment: 1/seg in u.
        EXPECT_LE(hi - lo, 1.0 / seg + 1e-12) << "face " << f.idx();
        EXPECT_GE(hi - lo, 1.0 / seg - 1e-12) << "face " << f.idx();
        // Mean of the face in [0, 1).
        EXPECT_GE(0.5 * (lo + hi), 0.0);
        EXPECT_LT(0.5 * (lo + hi), 1.0);
      }
      // The seam edges carry two different UVs: the mesh has seam_length = the seam meridian's length (>0).
      EXPECT_GT(measure_uv_quality(m).seam_length, 0);
      EXPECT_EQ(measure_uv_quality(m).flipped_faces, 0u);
    }
  }
}

TEST(ProjectMesh, PoleCornersTakeTheirFaceMeanU) {
  Mesh m = shapes::uv_sphere(16, 8);
  ProjectOptions o;
  o.onto = "sphere";
  const ProjectReport r = project_mesh(m, o);
  EXPECT_EQ(r.pole_corners, 32u);  // 16 triangles at each pole
  for (auto f : m.om.faces()) {
    std::vector<double> others;
    double pole_u = NAN;
    for (auto h : m.om.fh_range(f)) {
      const Vec3d p = m.om.point(m.om.to_vertex_handle(h));
      const Vec2d t = m.om.texcoord2D(h);
      ASSERT_TRUE(std::isfinite(t[0]) && std::isfinite(t[1]));
      if (std::hypot(p[0], p[1]) == 0) {
        pole_u = t[0];
        EXPECT_EQ(t[1], p[2] > 0 ? 1.0 : 0.0);
      } else {
        others.push_back(t[0]);
      }
    }
    if (!std::isnan(pole_u)) { EXPECT_NEAR(pole_u, 0.5 * (others[0] + others[1]), 1e-15); }
  }
  // A cylinder with points on its axis: a cone apex.
  Mesh c = shapes::uv_sphere(12, 2);  // two pole vertices and one ring: a double cone
  o.onto = "cylinder";
  const ProjectReport rc = project_mesh(c, o);
  EXPECT_EQ(rc.pole_corners, 24u);
}

// The same mesh moved far away and scaled gives the same UVs.
TEST(ProjectMesh, InvariantUnderOffsetAndScale) {
  const Mesh base = shapes::uv_sphere(24, 12, 1.0, Vec3d(0.1, 0.2, 0.3), true);
  for (std::string k : {"plane", "cylinder", "sphere", "box", "torus"})
    for (Via via : {Via::Normal, Via::Centroid, Via::Surface}) {
      ProjectOptions o;
      o.onto = k;
      o.via = via;
      Mesh ref = base;
      project_mesh(ref, o);
      for (auto [scale, offset] : {std::pair{1.0, 1e7}, std::pair{1e-6, 0.0}, std::pair{1e6, 0.0}, std::pair{1e-6, 1e-3}}) {
        Mesh m = base;
        for (auto v : m.om.vertices()) m.om.set_point(v, m.om.point(v) * scale + Vec3d(offset, -offset, offset));
        project_mesh(m, o);
        double worst = 0;
        for (auto h : m.om.halfedges()) {
          if (m.om.is_boundary(h)) continue;
          const Vec2d a = m.om.texcoord2D(h), c = ref.om.texcoord2D(h);
          ASSERT_TRUE(std::isfinite(a[0]) && std::isfinite(a[1]));
          // u modulo whole periods: a face centred on the seam may be placed one period over.
          auto du = [](double x, double y) { const double d = std::abs(x - y); return std::min(d, std::abs(d - 1)); };
          worst = std::max({worst, du(a[0], c[0]), std::abs(a[1] - c[1])});
        }
        // The input itself is rounded: p' = p * scale + offset carries up to ulp(offset) per coordinate, and so does
        // the fitted centre, so p - c can be off by sqrt(3) * eps * offset, relative to the mesh: / scale. That moves
        // u by up to that / (2 pi rho) on this mesh's first ring (rho = sin(pi/12)). texmap must add nothing beyond.
        const double rel = std::sqrt(3.0) * 2.220446e-16 * offset / scale;
        double bound = std::max(1e-12, rel / (2 * M_PI * std::sin(M_PI / 12)));
        // Lines amplify it: normals computed from the rounded positions err by 2 rel / h (h = 0.068, the shortest
        // edge) and the hit moves by t (<= 0.75) times that; rays from the centroid to the first ring hit the
        // cylinder 3.9 units away at a grazing angle (amplification ~ 3.9^2). Both stay under 25x.
        if (via != Via::Surface) bound *= 25;
        // The torus fitted to this sphere is a horn torus (tube 1.4 x the core radius, R = 0.55): its lines meet it in
        // a quartic whose roots near the self-intersection move ~40x more than the cylinder's for the same rounding
        // of the input (measured 3.8e-10 at scale 1e-6, offset 1e-3, where the cylinder's bound is 2.5e-11).
        if (via != Via::Surface && k == "torus") bound *= 40;
        EXPECT_LT(worst, bound) << k << " " << to_string(via) << " scale " << scale << " offset " << offset;
      }
    }
}

TEST(ProjectMesh, BoxMapsEachFaceWholeIntoOneCell) {
  Mesh m = shapes::uv_sphere(16, 8, 1.0, Vec3d(0, 0, 0), true);
  ProjectOptions o;
  o.onto = "box";
  project_mesh(m, o);
  int per_cell[6] = {0, 0, 0, 0, 0, 0};
  for (auto f : m.om.faces()) {
    const auto uv = face_uvs(m, f);
    const int col = static_cast<int>(std::floor(((uv[0][0] + uv[1][0] + uv[2][0]) / 3) * 3));
    const int row = static_cast<int>(std::floor(((uv[0][1] + uv[1][1] + uv[2][1]) / 3) * 2));
    for (const Vec2d& t : uv) {
      EXPECT_GE(t[0], col / 3.0 - 1e-12);
      EXPECT_LE(t[0], (col + 1) / 3.0 + 1e-12);
      EXPECT_GE(t[1], row / 2.0 - 1e-12);
      EXPECT_LE(t[1], (row + 1) / 2.0 + 1e-12);
    }
    // The cell is the side the face normal points to most (independent: from the face's own vertices).
    const Vec3d n = newell_normal(m.om, f);
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(n[i]) > std::abs(n[k])) k = i;
    const int side = n[k] >= 0 ? k : k + 3;
    EXPECT_EQ(col, side % 3);
    EXPECT_EQ(row, side < 3 ? 1 : 0);
    per_cell[side]++;
  }
  for (int s = 0; s < 6; ++s) EXPECT_GT(per_cell[s], 0);
  EXPECT_EQ(measure_uv_quality(m).flipped_faces, 0u);
}

// Largest |linear interpolation - exact| over many random barycentric points per face.
double dense_error(const Mesh& m, const ProjectReport& r, Via via) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  const std::vector<Vec3d> vn = vertex_normals(m.om, NormalWeighting::Angle);
  double worst = 0;
  for (auto f : m.om.faces()) {
    std::vector<OpenMesh::HalfedgeHandle> hs;
    for (auto h : m.om.fh_range(f)) hs.push_back(h);
    if (hs.size() != 3) continue;
    for (int s = 0; s < 20; ++s) {
      double a = U(rng), b = U(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const double c = 1 - a - b;
      Vec3d p(0, 0, 0);
      Vec2d lin(0, 0);
      const double w[3] = {a, b, c};
      for (int i = 0; i < 3; ++i) {
        p += w[i] * m.om.point(m.om.to_vertex_handle(hs[i]));
        lin += w[i] * m.om.texcoord2D(hs[i]);
      }
      SurfaceUV ex;
      if (!map_point(r.surface, via, p, Vec3d(0, 0, 1), r.centroid, 0, ex)) continue;
      double du = ex.u - lin[0];
      du -= std::nearbyint(du);  // whole sphere: period 1 in u
      // u is not measured on triangles touching a pole (the pole has no u of its own).
      bool at_pole = false;
      for (int i = 0; i < 3; ++i) {
        const Vec3d q = m.om.point(m.om.to_vertex_handle(hs[i]));
        at_pole |= std::hypot(q[0], q[1]) == 0;
      }
      worst = std::max({worst, at_pole ? 0.0 : std::abs(du), std::abs(ex.v - lin[1])});
    }
  }
  return worst;
}

TEST(ProjectMesh, MaxUVErrorIsReachedAndOnlyWhereNeeded) {
  // A coarse octahedron-like sphere: large faces, large interpolation error under the central projection.
  const Mesh base = shapes::uv_sphere(6, 4, 1.0, Vec3d(0, 0, 0), true);
  ProjectOptions o;
  o.onto = "sphere";
  o.via = Via::Surface;
  Mesh coarse = base;
  const ProjectReport r0 = project_mesh(coarse, o);
  const double e0 = dense_error(coarse, r0, Via::Surface);
  EXPECT_GT(e0, 0.01);
  EXPECT_EQ(coarse.om.n_faces(), base.om.n_faces());  // nothing split without the option
  double prev_faces = 0;
  for (double E : {0.01, 0.002}) {
    Mesh m = base;
    o.max_uv_error = E;
    const ProjectReport r = project_mesh(m, o);
    EXPECT_FALSE(r.refine_capped);
    EXPECT_LE(r.max_uv_error, E);
    EXPECT_GT(m.om.n_faces(), prev_faces);
    prev_faces = m.om.n_faces();
    // Geometry unchanged: every vertex on the original faces (the mesh stays inside the unit sphere, on its chords).
    for (auto v : m.om.vertices()) EXPECT_LE(m.om.point(v).norm(), 1 + 1e-12);
    // Midpoint-and-centroid tests bound the error between them; dense random points may exceed E by the
    // curvature between test points, which the midpoint rule leaves at most about (4/3) E for a quadratic error.
    EXPECT_LE(dense_error(m, r, Via::Surface), 1.4 * E) << E;
    // Watertight: no boundary appeared (new points are shared by both faces of an edge).
    for (auto h : m.om.halfedges()) ASSERT_FALSE(m.om.is_boundary(h));
  }
  // A plane projection of a flat grid is exactly linear: nothing to split whatever E.
  Mesh g = shapes::grid(4, 4);
  ProjectOptions p;
  p.onto = "plane";
  p.max_uv_error = 1e-9;
  const ProjectReport rg = project_mesh(g, p);
  EXPECT_EQ(rg.faces_after, rg.faces_before);
}

TEST(ProjectMesh, OutsideOfAPartIsCountedNotClamped) {
  Mesh m = shapes::uv_sphere(16, 8);
  ProjectOptions o;
  o.onto = "sphere";
  o.theta_deg = std::array<double, 2>{0, 90};
  o.phi_deg = std::array<double, 2>{45, 90};
  const ProjectReport r = project_mesh(m, o);
  size_t outside = 0;
  double umax = 0;
  for (auto h : m.om.halfedges()) {
    if (m.om.is_boundary(h)) continue;
    const Vec2d t = m.om.texcoord2D(h);
    umax = std::max(umax, t[0]);
    outside += t[0] < 0 || t[0] > 1 || t[1] < 0 || t[1] > 1;
  }
  EXPECT_GT(umax, 1.5);  // not clamped
  EXPECT_GT(r.outside, m.om.n_faces());
  EXPECT_EQ(outside, r.outside);
}

}  // namespace
}  // namespace texmap
