// --onto mesh: UV transfer from a target with UVs, checked against closed forms and brute force.
#include "mapping/project/project_mesh.h"
#include "mapping/project/surfaces/mesh_target.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

// A lat-long sphere target with texmap's own sphere UVs (seam at u = 0/1, poles with their face's mean u).
Mesh sphere_target(int seg, double scale = 1, Vec3d offset = Vec3d(0, 0, 0)) {
  Mesh t = shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0, 0, 0), true);
  ProjectOptions o;
  o.onto = "sphere";
  o.center = Vec3d(0, 0, 0);
  project_mesh(t, o);
  for (auto v : t.om.vertices()) t.om.set_point(v, offset + scale * t.om.point(v));
  return t;
}

// A finer sphere, rotated off the target's grid, its radii noisy by +-noise.
Mesh noisy_sphere(int seg, double noise, double scale = 1, Vec3d offset = Vec3d(0, 0, 0)) {
  Mesh s = shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0, 0, 0), false);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  const double a = 0.3, b = 0.2;
  for (auto v : s.om.vertices()) {
    Vec3d p = s.om.point(v);
    p = Vec3d(std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1], p[2]);
    p = Vec3d(p[0], std::cos(b) * p[1] - std::sin(b) * p[2], std::sin(b) * p[1] + std::cos(b) * p[2]);
    s.om.set_point(v, offset + scale * (p * (1 + noise * U(rng))));
  }
  return s;
}

std::vector<std::vector<Vec2d>> face_uvs(const Mesh& m) {
  std::vector<std::vector<Vec2d>> out;
  for (auto f : m.om.faces()) {
    out.emplace_back();
    for (auto h : m.om.fh_range(f)) out.back().push_back(m.om.texcoord2D(h));
  }
  return out;
}

// The analytic sphere mapping (u in [0,1), v = 1 at +z) of a point.
Vec2d sphere_uv(const Vec3d& p) {
  double th = std::atan2(p[1], p[0]);
  if (th < 0) th += 2 * M_PI;
  return Vec2d(th / (2 * M_PI), 1 - std::atan2(std::hypot(p[0], p[1]), p[2]) / M_PI);
}

TEST(MeshTarget, SphereTransferEqualsTheSphereMappingWithinTheTargetsInterpolationError) {
  const Mesh target = sphere_target(32);
  const auto mt = MeshTarget::build(target);
  // The target's own interpolation error, per triangle, from the triangles themselves: its linear UVs against the
  // sphere mapping of points on it (a 24 x 24 barycentric grid; its maximum
  // is within a few percent of the true one, hence the 1.1 below), u only away from the poles (rho > 0.2).
  const RayEngine& e = mt->engine();
  std::vector<double> tri_err(e.triangle_count(), 0);
  for (size_t t = 0; t < e.triangle_count(); ++t) {
    const auto& tr = e.triangle(t);
    for (int i = 0; i <= 24; ++i)
      for (int j = 0; i + j <= 24; ++j) {
        const double b1 = i / 24.0, b2 = j / 24.0;
        const Vec3d q = (1 - b1 - b2) * e.point(tr[0]) + b1 * e.point(tr[1]) + b2 * e.point(tr[2]);
        const Vec2d lin = mt->uv_at(static_cast<int>(t), q), ex = sphere_uv(q);
        double du = std::remainder(lin[0] - ex[0], 1.0);
        if (std::hypot(q[0], q[1]) < 0.2) du = 0;
        tri_err[t] = std::max({tri_err[t], std::abs(du), std::abs(lin[1] - ex[1])});
      }
  }
  Mesh src = noisy_sphere(96, 0.01);
  ProjectOptions o;
  o.onto = "mesh";
  o.target = mt;
  const ProjectReport rep = project_mesh(src, o);
  EXPECT_EQ(rep.misses, 0u);

  size_t checked = 0, pole_folds = 0;
  double worst = 0;
  for (auto f : src.om.faces()) {
    std::vector<Vec2d> uv;
    for (auto h : src.om.fh_range(f)) {
      const Vec3d p = src.om.point(src.om.to_vertex_handle(h));
      const Vec2d got = src.om.texcoord2D(h);
      uv.push_back(got);
      if (std::hypot(p[0], p[1]) < 0.15) continue;
      ClosestHit c;
      ASSERT_TRUE(e.closest_point(p, 10, c));
      const Vec2d ex = sphere_uv(c.point);
      // Near the poles (rho < 0.2) the target's pole fan is a seam in u at every spoke, and corners there are mapped by
      // a neighbour's extension: its error is not the interpolation error (the flips and spans below still apply).
      if (std::hypot(c.point[0], c.point[1]) < 0.2) continue;
      const double du = std::remainder(got[0] - ex[0], 1.0);
      const double err = std::max(std::abs(du), std::abs(got[1] - ex[1]));
      // The bound of the triangle it landed in and its neighbours' (a point near an edge may be mapped by either).
      double bound = 0;
      // Corners beside a seam are mapped by the extension of a triangle up to a source face away (0.07 here): the
      // bound is over the triangles that near, with a quarter more for the extension's growth beyond its triangle.
      for (size_t t = 0; t < e.triangle_count(); ++t)
        if ((e.closest_on_triangle(t, c.point) - c.point).norm() < 0.1) bound = std::max(bound, tri_err[t]);
      EXPECT_LE(err, 1.25 * bound + 1e-12) << p;
      worst = std::max(worst, err);
      ++checked;
    }
    // Seams continuous: no face spans the seam the long way (u span < half a turn), none is flipped.
    double lo = 1e9, hi = -1e9, area = 0;
    for (size_t k = 0; k < uv.size(); ++k) {
      lo = std::min(lo, uv[k][0]), hi = std::max(hi, uv[k][0]);
      const Vec2d& a = uv[k];
      const Vec2d& b = uv[(k + 1) % uv.size()];
      area += a[0] * b[1] - b[0] * a[1];
    }
    EXPECT_LT(hi - lo, 0.5);
    // A face over the target's pole, where all of the pole fan's seams meet, cannot be cut into pieces each on one
    // side by a chord (the seams end inside it): such faces may fold, and are left to the pole test below.
    const Vec3d p0 = src.om.point(src.om.to_vertex_handle(*src.om.fh_range(f).begin()));
    if (std::hypot(p0[0], p0[1]) < 0.15) {
      pole_folds += !(area > 0);
      continue;
    }
    EXPECT_GT(area, 0) << "a flipped face, corners " << uv.size() << " at " << p0;
  }
  EXPECT_GT(checked, 10000u);
  EXPECT_GT(rep.target_seam_faces_split, 100u);  // the u = 0/1 seam and the pole fans' spokes
  EXPECT_LE(pole_folds, 6u) << "more folded faces at the poles than the faces over the two pole points";
  std::printf("sphere transfer: worst UV difference from the sphere mapping %.3g (target's own interpolation error up to %.3g)\n", worst,
              *std::max_element(tri_err.begin(), tri_err.end()));
}

TEST(MeshTarget, OffsetsAndScalesGiveTheSameUVs) {
  Mesh base = noisy_sphere(48, 0.01);
  {
    ProjectOptions o;
    o.onto = "mesh";
    o.split_target_seams = false;  // the same faces in every copy, to compare corner by corner
    o.target = MeshTarget::build(sphere_target(24));
    project_mesh(base, o);
  }
  const auto ref = face_uvs(base);
  for (const auto& [scale, offset] : std::vector<std::pair<double, Vec3d>>{{1.0, Vec3d(1e7, -1e7, 2e7)}, {1e-6, Vec3d(0, 0, 0)}, {1e6, Vec3d(0, 0, 0)}}) {
    Mesh src = noisy_sphere(48, 0.01, scale, offset);
    ProjectOptions o;
    o.onto = "mesh";
    o.split_target_seams = false;
    o.target = MeshTarget::build(sphere_target(24, scale, offset));
    project_mesh(src, o);
    const auto got = face_uvs(src);
    ASSERT_EQ(got.size(), ref.size());
    double worst = 0;
    for (size_t f = 0; f < got.size(); ++f)
      for (size_t k = 0; k < got[f].size(); ++k) {
        // Faces at the target's poles are left out: there every spoke of the pole fan is a seam in u, and which
        // neighbour's extension a corner takes is decided by distances that tie to rounding (measured: a pole face's
        // u differs by 0.01 between the offset and the unit copy; both are the target's u on one side of a spoke).
        if (ref[f][k][1] > 0.9 || ref[f][k][1] < 0.1) continue;
        worst = std::max(worst, (got[f][k] - ref[f][k]).norm());
      }
    // 1e7 from the origin a coordinate keeps 1e-9 of a unit mesh: UVs agree to a few times that.
    EXPECT_LT(worst, 1e-7) << "scale " << scale << " offset " << offset;
  }
}

TEST(MeshTarget, HolesAreMissesCountedExactly) {
  // Target: the sphere with every 7th triangle removed; source rays along the radial normals, reach 0.5.
  Mesh full = sphere_target(24);
  Mesh target;
  target.attrs.corner_uvs = true;
  request_attributes(target);
  std::vector<OpenMesh::VertexHandle> vh;
  for (auto v : full.om.vertices()) vh.push_back(target.om.add_vertex(full.om.point(v)));
  int fi = 0;
  for (auto f : full.om.faces()) {
    if (fi++ % 7 == 3) continue;
    std::vector<OpenMesh::VertexHandle> vs;
    std::vector<Vec2d> uvs;
    for (auto h : full.om.fh_range(f)) vs.push_back(vh[full.om.to_vertex_handle(h).idx()]), uvs.push_back(full.om.texcoord2D(h));
    auto nf = target.om.add_face(vs);
    size_t k = 0;
    for (auto h : target.om.fh_range(nf)) target.om.set_texcoord2D(h, uvs[k++]);
  }
  Mesh src = noisy_sphere(60, 0.0);
  src.attrs.vertex_normals = true;
  request_attributes(src);
  for (auto v : src.om.vertices()) src.om.set_normal(v, src.om.point(v).normalized());
  ProjectOptions o;
  o.onto = "mesh";
  o.via = Via::Normal;
  o.on_miss = OnMiss::Keep;
  o.max_distance = 0.5;
  o.split_target_seams = false;  // samples = the source's own vertices (cuts would add some)
  o.target = MeshTarget::build(target);
  // Expected misses by brute force: the vertex's line along its normal meets no remaining triangle within 0.5.
  size_t expected = 0;
  const RayEngine& e = o.target->engine();
  for (auto v : src.om.vertices()) {
    const Vec3d p = src.om.point(v), n = p.normalized();
    bool hit = false;
    for (size_t t = 0; t < e.triangle_count() && !hit; ++t) {
      const auto& tr = e.triangle(t);
      const Vec3d a = e.point(tr[0]), e1 = e.point(tr[1]) - a, e2 = e.point(tr[2]) - a;
      const Vec3d pv = cross(n, e2);
      const double det = dot(e1, pv);
      if (std::abs(det) < 1e-14) continue;
      const Vec3d tv = p - a, qv = cross(tv, e1);
      const double u = dot(tv, pv) / det, w = dot(n, qv) / det, tt = dot(e2, qv) / det;
      hit = u >= -1e-12 && w >= -1e-12 && u + w <= 1 + 1e-12 && std::abs(tt) <= 0.5;
    }
    expected += !hit;
  }
  const ProjectReport rep = project_mesh(src, o);
  EXPECT_GT(expected, 0u);
  EXPECT_EQ(rep.misses, expected);
  EXPECT_EQ(rep.misses_kept, expected);
}

TEST(MeshTarget, CubeAtlasFacesStayInOneCell) {
  const Mesh cube = shapes::cube(0.5);
  // The source: a finer, noisy cube (a sphere's vertices pushed radially onto the cube, 1% off it either way), so
  // its closest points on the target are continuous (a source well inside would jump across the medial axis).
  Mesh src = noisy_sphere(40, 0.0);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-0.01, 0.01);
  for (auto v : src.om.vertices()) {
    const Vec3d p = src.om.point(v);
    const double m = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    src.om.set_point(v, p * (0.5 / m) * (1 + U(rng)));
  }
  const Mesh input = src;
  for (bool split : {false, true}) {
  src = input;
  ProjectOptions o;
  o.onto = "mesh";
  o.split_target_seams = split;
  o.target = MeshTarget::build(cube);
  const ProjectReport rep = project_mesh(src, o);
  EXPECT_EQ(rep.misses, 0u);
  // The cells: the atlas's 4 x 3 grid. A face's corners may reach past its cell's border only by the chart's own
  // extension across the seam: no farther than twice the face's own size in UV.
  size_t multi_side = 0;
  for (auto f : src.om.faces()) {
    std::vector<Vec2d> uv;
    std::vector<int> sides;
    double diam = 0;
    std::vector<Vec3d> ps;
    for (auto h : src.om.fh_range(f)) {
      uv.push_back(src.om.texcoord2D(h));
      const Vec3d p = src.om.point(src.om.to_vertex_handle(h));
      ps.push_back(p);
      int k = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(p[i]) > std::abs(p[k])) k = i;
      sides.push_back(p[k] > 0 ? k : k + 3);
    }
    for (const auto& a : ps)
      for (const auto& b : ps) diam = std::max(diam, (a - b).norm());
    bool several = false;
    for (int s : sides) several |= s != sides[0];
    multi_side += several;
    Vec2d c(0, 0);
    for (const auto& x : uv) c += x / double(uv.size());
    const Vec2d cell(std::floor(c[0] * 4) / 4, std::floor(c[1] * 3) / 3);
    const double slack = 2 * (1.0 / 3) * diam + 1e-12;  // 1/3 UV per object unit in v, 1/4 in u
    // No face interpolates across a seam: a jump across one is at least a cell's width (0.25), while a face's own
    // UV extent is about its size (0.2 object units at most here, 1/3 UV per unit; a corner extended around a cube
    // corner goes a little farther). Across the cross's continuous borders (-Y to +Z, say) a face may span two cells.
    double uv_diam = 0;
    for (const auto& x : uv)
      for (const auto& y : uv) uv_diam = std::max(uv_diam, (x - y).norm());
    EXPECT_LT(uv_diam, 0.2);
    EXPECT_LE(uv_diam, 1.5 * slack);
    if (!several)  // a face on one side of the cube: inside its cell exactly
      for (const auto& x : uv) {
        EXPECT_GE(x[0], cell[0] - 1e-12);
        EXPECT_LE(x[0], cell[0] + 0.25 + 1e-12);
        EXPECT_GE(x[1], cell[1] - 1e-12);
        EXPECT_LE(x[1], cell[1] + 1.0 / 3 + 1e-12);
      }
  }
  if (split) {
    EXPECT_GT(rep.target_seam_faces_split, 0u);  // cut along the seams: every piece on one side
    EXPECT_LT(rep.target_seam_faces, rep.target_seam_faces_split);  // left extended: faces the seam crosses twice (cube corners)
  } else {
    EXPECT_GT(rep.target_seam_faces, 0u);
    EXPECT_LE(rep.target_seam_faces, multi_side);  // only faces across the cube's edges cross seams (some edges are not)
    EXPECT_EQ(rep.target_seam_faces_split, 0u);
  }
  }
}

TEST(MeshTarget, TargetWithoutUVsIsRefusedNamingIt) {
  Mesh t = shapes::uv_sphere(8, 4);
  t.source = "cage_without_uvs.obj";
  try {
    MeshTarget::build(t);
    FAIL() << "no error";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("cage_without_uvs.obj"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace texmap
