// Poles and the axis on meshes built the way real files are: decimals rounded by the writer (so a fitted centre is
// off the axis by more than rounding of the arithmetic), and closed scans whose pole falls inside a face.
#include "mapping/displace/displace.h"
#include "mapping/project/project_mesh.h"
#include "mapping/uv_quality.h"
#include "mapping/project/fit_surface.h"
#include "mesh/mesh_soup.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <algorithm>
#include <random>

namespace texmap {
namespace {

// An octahedron subdivided `level` times (midpoints), pushed onto the sphere of radius r: vertices exactly on the
// three axes. `rotate` is applied to every vertex, then coordinates are rounded to `decimals` (-1: not rounded), as a
// file written with that many decimals holds them.
Mesh octasphere(int level, double r, const std::function<Vec3d(const Vec3d&)>& rotate, int decimals) {
  std::vector<Vec3d> P = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<int, 3>> T = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      P.push_back((P[a] + P[b]).normalized());
      return mid[key] = static_cast<int>(P.size()) - 1;
    };
    std::vector<std::array<int, 3>> U;
    for (const auto& t : T) {
      const int a = m(t[0], t[1]), b = m(t[1], t[2]), c = m(t[2], t[0]);
      U.push_back({t[0], a, c}), U.push_back({a, t[1], b}), U.push_back({c, b, t[2]}), U.push_back({a, b, c});
    }
    T = U;
  }
  MeshSoup s;
  s.file = "octasphere";
  const double scale = decimals >= 0 ? std::pow(10.0, decimals) : 0;
  for (const Vec3d& p : P) {
    Vec3d q = rotate(r * p);
    if (decimals >= 0)
      for (int k = 0; k < 3; ++k) q[k] = std::round(q[k] * scale) / scale;
    s.positions.push_back(q);
  }
  for (const auto& t : T) {
    for (int k : t) s.corner_vertex.push_back(k);
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  }
  Warnings w;
  return build_mesh(std::move(s), w);
}

// Largest u span of a face over its corners that are not poles.
double u_span(const Mesh& m, OpenMesh::FaceHandle f, const std::vector<char>& pole_vertex) {
  double lo = 1e9, hi = -1e9;
  for (auto h : m.om.fh_range(f)) {
    if (pole_vertex[m.om.to_vertex_handle(h).idx()]) continue;
    lo = std::min(lo, m.om.texcoord2D(h)[0]), hi = std::max(hi, m.om.texcoord2D(h)[0]);
  }
  return hi - lo;
}

TEST(Poles, FittedCentreOffTheAxisByTheFilesRounding) {
  // CGAL's sphere.off: 4 decimals, poles exactly at (0, +-r, 0); the centroid is then off the y axis by ~1e-10 and
  // the pole vertices were not poles (0 pole corners, flipped faces). Projected about y, as the command.
  // Turned about y by an angle off every symmetry, so the rounding is not symmetric (as a generator's output is not).
  auto turn = [](const Vec3d& p) {
    const double a = 0.3;
    return Vec3d(std::cos(a) * p[0] + std::sin(a) * p[2], p[1], -std::sin(a) * p[0] + std::cos(a) * p[2]);
  };
  Mesh base = octasphere(3, 0.5, turn, 6);
  // One coordinate rounded the other way, one unit of the last digit (as a generator's own rounding does): the file
  // loses its symmetry and the fitted centre moves off the axis by about 1e-9, the poles staying exactly on it.
  {
    const auto v = OpenMesh::VertexHandle(7);
    ASSERT_GT(std::hypot(base.om.point(v)[0], base.om.point(v)[2]), 0.1);
    base.om.point(v)[0] += 1e-6;
  }
  ProjectOptions o;
  o.onto = "sphere";
  o.axis = Vec3d(0, 1, 0);
  o.ref = Vec3d(1, 0, 0);
  Mesh m = base;
  const ProjectReport r = project_mesh(m, o);
  const Vec3d c = std::get<SphereSurface>(r.surface).frame.c;
  const double off = std::hypot(c[0], c[2]);
  ASSERT_GT(off, 1e-12) << "the test needs a centre off the axis by more than rounding of the arithmetic";
  ASSERT_LT(off, 1e-5) << off;
  // Each pole vertex of the octasphere has valence 4: 8 pole corners, and no face flipped in UV.
  EXPECT_EQ(r.pole_corners, 8u);
  EXPECT_EQ(measure_uv_quality(m).flipped_faces, 0u);
  // The same with the centre given exactly: the same answer.
  o.center = Vec3d(0, 0, 0);
  Mesh m2 = base;
  const ProjectReport r2 = project_mesh(m2, o);
  EXPECT_EQ(r2.pole_corners, 8u);
  EXPECT_EQ(measure_uv_quality(m2).flipped_faces, 0u);
  // A given centre is exact: a vertex 1e-7 from that axis is not a pole; the axis then passes through one of the
  // four faces around it, which is split there (3 pole corners at each end).
  ProjectOptions near = o;
  near.center = Vec3d(1e-7, 0, 0);
  Mesh m3 = octasphere(3, 0.5, turn, -1);
  const ProjectReport r3 = project_mesh(m3, near);
  EXPECT_EQ(r3.axis_faces_split, 2u);
  EXPECT_EQ(r3.pole_corners, 6u);
}

TEST(Poles, TriangleAroundThePoleIsSplitAtThePole) {
  // Rotate the octasphere so the z axis passes through the centres of two opposite faces: no vertex on the axis, a
  // triangle around each pole (as bunny, armadillo, fandisk and nefertiti each have).
  const Vec3d d = Vec3d(1, 1, 1).normalized();
  const Vec3d axis = cross(d, Vec3d(0, 0, 1)).normalized();
  const double ang = std::acos(dot(d, Vec3d(0, 0, 1)));
  auto rot = [&](const Vec3d& p) {  // Rodrigues: d -> +z
    return p * std::cos(ang) + cross(axis, p) * std::sin(ang) + axis * dot(axis, p) * (1 - std::cos(ang));
  };
  for (int decimals : {-1, 6}) {
    Mesh m = octasphere(3, 1.0, rot, decimals);
    for (auto v : m.om.vertices()) ASSERT_GT(std::hypot(m.om.point(v)[0], m.om.point(v)[1]), 1e-3);
    const size_t faces = m.om.n_faces();
    std::vector<std::vector<int>> loops;
    for (auto f : m.om.faces()) {
      loops.emplace_back();
      for (auto v : m.om.fv_range(f)) loops.back().push_back(v.idx());
    }
    ProjectOptions o;
    o.onto = "sphere";
    o.center = Vec3d(0, 0, 0);  // exact: the split points are then exactly the poles of the surface
    const ProjectReport r = project_mesh(m, o);
    EXPECT_EQ(r.axis_faces_split, 2u);
    EXPECT_EQ(m.om.n_faces(), faces + 4);  // each triangle became three around its pole
    // Split in place: every other face keeps its index and its corners (a script's face numbers still hold), and the
    // two faces split keep one piece each at their index, which has the new vertex.
    size_t kept = 0;
    for (size_t f = 0; f < faces; ++f) {
      std::vector<int> loop;
      for (auto v : m.om.fv_range(OpenMesh::FaceHandle(static_cast<int>(f)))) loop.push_back(v.idx());
      if (loop == loops[f]) {
        ++kept;
        continue;
      }
      EXPECT_TRUE(std::count(loop.begin(), loop.end(), static_cast<int>(m.om.n_vertices()) - 1) ||
                  std::count(loop.begin(), loop.end(), static_cast<int>(m.om.n_vertices()) - 2))
          << f;
    }
    EXPECT_EQ(kept, faces - 2);
    EXPECT_EQ(r.pole_corners, 6u);
    std::vector<char> pole(m.om.n_vertices(), 0);
    size_t on_axis = 0;
    for (auto v : m.om.vertices()) {
      const Vec3d p = m.om.point(v);
      if (std::hypot(p[0], p[1]) < 1e-12) pole[v.idx()] = 1, ++on_axis;
    }
    EXPECT_EQ(on_axis, 2u);  // the new vertices sit on the axis, on the faces' planes
    // No face spans more u than its true angular width: around a split pole each third spans about 1/3 turn, and
    // elsewhere faces are narrow; the nonsense spans (> 1/2 turn) are gone.
    for (auto f : m.om.faces()) EXPECT_LT(u_span(m, f, pole), 0.34) << f.idx();
    EXPECT_EQ(measure_uv_quality(m).flipped_faces, 0u);
    // Watertight still.
    for (auto h : m.om.halfedges()) ASSERT_FALSE(m.om.is_boundary(h));
  }
}

TEST(Poles, SplitPoleFansConvergeUnderMaxUVError) {
  const Vec3d d = Vec3d(1, 1, 1).normalized();
  const Vec3d axis = cross(d, Vec3d(0, 0, 1)).normalized();
  const double ang = std::acos(dot(d, Vec3d(0, 0, 1)));
  auto rot = [&](const Vec3d& p) {
    return p * std::cos(ang) + cross(axis, p) * std::sin(ang) + axis * dot(axis, p) * (1 - std::cos(ang));
  };
  Mesh m = octasphere(2, 1.0, rot, -1);
  ProjectOptions o;
  o.onto = "sphere";
  o.max_uv_error = 0.002;
  const ProjectReport r = project_mesh(m, o);
  EXPECT_EQ(r.stop_reason, "tolerance reached");
  EXPECT_LE(r.max_uv_error, 0.002);
  EXPECT_LT(r.refine_rounds, 20);
}

TEST(Poles, EdgeNextToTheAxisConvergesUnderMaxUVError) {
  // One triangle of CGAL's nefertiti.off (its file's 6 decimals), with the centre fitted to the whole mesh: its edge
  // from the first corner to the third passes 0.0013 from the axis, so u sweeps half a turn along it. Splits there
  // made slivers 1e-8 wide (below the file's resolution) and one more of them every round: the whole mesh stopped at
  // the round limit with 0.0015 left of --max-uv-error 0.001 (this triangle alone: the same). Faces narrower than
  // the input's resolution are not tested now; the refinement converges.
  MeshSoup s;
  s.file = "nefertiti-face";
  s.positions = {{-0.013028, -0.0897, 0.47098}, {-0.10595, 0.20633, 0.17771}, {0.103299, 0.40905, 0.21137}};
  s.corner_vertex = {2, 1, 0};
  s.face_offsets = {0, 3};
  for (double tol : {0.001, 0.0003}) {
    MeshSoup copy = s;
    Warnings w;
    Mesh m = build_mesh(std::move(copy), w);
    ProjectOptions o;
    o.onto = "sphere";
    o.center = Vec3d(0.00415469259, -0.0187317757, -0.544118978);
    o.max_uv_error = tol;
    const ProjectReport r = project_mesh(m, o);
    EXPECT_EQ(r.stop_reason, "tolerance reached") << tol << " " << r.max_uv_error << " after " << r.refine_rounds;
    EXPECT_LE(r.max_uv_error, tol);
    EXPECT_LT(r.refine_rounds, 30);
  }
}

// A height map whose content differs between longitudes near the poles (as the Earth's does: land and sea at 80 N),
// equirectangular, periodic in u.
Texture polar_map(int w, int h) {
  Image img;
  img.width = w, img.height = h, img.channels = 1;
  img.texels.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w, v = (y + 0.5) / h, near_pole = std::max(0.0, 1 - std::min(v, 1 - v) / 0.3);
      img.at(x, y, 0) = static_cast<float>(0.5 + 0.5 * near_pole * std::sin(2 * M_PI * 3 * u) + 0.1 * std::sin(2 * M_PI * 4 * v));
    }
  return Texture(img, WrapMode{Wrap::Periodic, Wrap::Clamp});
}

TEST(Poles, DisplacementNextToAPoleVertexConverges) {
  // CGAL's sphere.off with an Earth height map ran to the face limit (3.1M faces, error stuck above the tolerance):
  // next to a pole vertex each face has its own u, so the faces on both sides of an edge from the pole sample the map
  // at different longitudes, and the face-centroid test compared each face with the mean of both, a gap no split
  // closes. Each face is now tested against its own samples (the gap is reported on its own). The same map on a
  // latitude-longitude sphere of the same size (whose pole faces are fans too) is the reference for the face count.
  const Texture map = polar_map(512, 256);
  auto run = [&](Mesh m) {
    ProjectOptions po;
    po.onto = "sphere";
    project_mesh(m, po);
    DisplaceOptions o;
    o.scale = 0.05;
    o.tolerance = 0.001;
    o.max_faces = 400000;
    return displace_mesh(m, map, o);
  };
  const DisplaceReport ico = run(octasphere(3, 1.0, [](const Vec3d& p) { return p; }, 4));  // 512 faces, 4 decimals
  const DisplaceReport uvs = run(shapes::uv_sphere(32, 16));
  EXPECT_TRUE(uvs.tolerance_reached);
  EXPECT_TRUE(ico.tolerance_reached) << ico.stop_reason << " " << ico.faces_out << " " << ico.estimated_error;
  EXPECT_EQ(ico.stop_reason, "tolerance reached");
  EXPECT_LE(ico.estimated_error, 0.001);
  EXPECT_GT(uvs.faces_out, 4 * 512u);  // the map asks for refinement
  EXPECT_LT(ico.faces_out, 3 * uvs.faces_out) << uvs.faces_out;
  EXPECT_EQ(ico.flipped_faces, 0u);
  // The gap at the poles is there and said: the samples of one position differ by at most the map's range there.
  EXPECT_GT(ico.seam_gap, 0.001);
  EXPECT_LE(ico.seam_gap, 0.05 * 1.2 + 1e-9);
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

TEST(AxisAuto, PrincipalAxisOfARotatedOffCentreScan) {
  // A Y-up "scan": a cylinder of radius 0.3 and height 2 along y, moved far off the origin and tilted by a known small
  // rotation about z; the principal axis is the tilted y axis (the surface's second moment is largest along it).
  Mesh m = shapes::cylinder(48, 12, 0.3, 2.0);  // along z
  const double tilt = 0.05;
  for (auto v : m.om.vertices()) {
    const Vec3d p = m.om.point(v);
    const Vec3d y_up(p[0], p[2], -p[1]);  // z -> y
    const Vec3d t(std::cos(tilt) * y_up[0] - std::sin(tilt) * y_up[1], std::sin(tilt) * y_up[0] + std::cos(tilt) * y_up[1], y_up[2]);
    m.om.set_point(v, t + Vec3d(1e4, -3e3, 250));
  }
  const Vec3d a = principal_axis(m.om);
  const Vec3d expect(-std::sin(tilt), std::cos(tilt), 0);  // sign: the largest component (y) positive
  EXPECT_NEAR((a - expect).norm(), 0, 1e-9) << a;
  // Through project: the fitted cylinder's axis is that one, and the whole height maps to v in [0, 1] exactly.
  ProjectOptions o;
  o.onto = "cylinder";
  o.axis_auto = true;
  Mesh p = m;
  const ProjectReport r = project_mesh(p, o);
  const auto& cyl = std::get<CylinderSurface>(r.surface);
  EXPECT_NEAR((cyl.frame.a - expect).norm(), 0, 1e-9);
  EXPECT_NEAR(cyl.H, 2.0, 1e-9);
  EXPECT_EQ(r.outside, 0u);
  double vlo = 1, vhi = 0;
  for (auto h : p.om.halfedges())
    if (!p.om.is_boundary(h)) vlo = std::min(vlo, p.om.texcoord2D(h)[1]), vhi = std::max(vhi, p.om.texcoord2D(h)[1]);
  EXPECT_GE(vlo, 0.0);  // the fitted base is exactly at or below the lowest point (never an ulp above)
  EXPECT_LE(vhi, 1.0);
  EXPECT_NEAR(vlo, 0.0, 1e-12);
  EXPECT_NEAR(vhi, 1.0, 1e-12);
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

TEST(ProjectTags, CreaseAndCornerTagsFollowTheSplitsOfMaxUVError) {
  // A tagged cage (a crease loop around the equator of a coarse sphere, a sharp corner at a pole) projected with
  // --max-uv-error: the crease becomes the chain of its pieces, every piece an edge of the output, same sharpness.
  Mesh m = shapes::uv_sphere(8, 4);
  // Equator: the vertices with z == 0.
  std::vector<int> eq;
  for (auto v : m.om.vertices())
    if (std::abs(m.om.point(v)[2]) < 1e-12) eq.push_back(v.idx());
  ASSERT_EQ(eq.size(), 8u);
  std::sort(eq.begin(), eq.end(), [&](int a, int b) {
    const Vec3d pa = m.om.point(OpenMesh::VertexHandle(a)), pb = m.om.point(OpenMesh::VertexHandle(b));
    return std::atan2(pa[1], pa[0]) < std::atan2(pb[1], pb[0]);
  });
  for (int i = 0; i < 8; ++i) {
    m.sharpness.crease_edges.emplace_back(eq[i], eq[(i + 1) % 8]);
    m.sharpness.crease_sharpness.push_back(2.5);
  }
  m.sharpness.corner_vertices = {0};
  m.sharpness.corner_sharpness = {4};
  ProjectOptions o;
  o.onto = "sphere";
  o.via = Via::Centroid;
  o.max_uv_error = 0.002;
  const ProjectReport r = project_mesh(m, o);
  ASSERT_GT(r.faces_after, r.faces_before);
  // Every crease piece is an edge of the output and lies on the original equator chord it came from.
  double length = 0;
  for (size_t i = 0; i < m.sharpness.crease_edges.size(); ++i) {
    const auto [a, b] = m.sharpness.crease_edges[i];
    const auto va = OpenMesh::VertexHandle(a), vb = OpenMesh::VertexHandle(b);
    EXPECT_TRUE(m.om.find_halfedge(va, vb).is_valid()) << a << " " << b;
    EXPECT_EQ(m.sharpness.crease_sharpness[i], 2.5);
    EXPECT_NEAR(m.om.point(va)[2], 0, 1e-12);
    length += (m.om.point(va) - m.om.point(vb)).norm();
  }
  EXPECT_GT(m.sharpness.crease_edges.size(), 8u);  // the equator was split
  EXPECT_NEAR(length, 8 * 2 * std::sin(M_PI / 8), 1e-9);  // the pieces add up to the eight chords
  EXPECT_EQ(m.sharpness.corner_vertices, std::vector<int>{0});
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

TEST(ProjectBox, FacesOutsideTheirCellAreCounted) {
  // A unit sphere with exact radial normals onto its bounding box along the normals: a corner near a side's edge
  // lands past it. The count is computed here from the closed form: side by the face's normal, the line p + t n
  // against that side's plane x_k = +-1, outside when another coordinate of the hit exceeds 1.
  Mesh m = shapes::uv_sphere(24, 12, 1.0, Vec3d(0, 0, 0), true);
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) m.om.set_normal(v, m.om.point(v).normalized());
  size_t expect = 0;
  for (auto f : m.om.faces()) {
    std::vector<Vec3d> p;
    for (auto v : m.om.fv_range(f)) p.push_back(m.om.point(v));
    const Vec3d n = cross(p[1] - p[0], p[2] - p[0]);
    int k = 0;
    for (int j = 1; j < 3; ++j)
      if (std::abs(n[j]) > std::abs(n[k]) + 1e-15) k = j;
    const double plane = n[k] >= 0 ? 1 : -1;
    bool out = false;
    for (const Vec3d& q : p) {
      const Vec3d d = q.normalized();
      const Vec3d hit = q + ((plane - q[k]) / d[k]) * d;
      for (int j = 0; j < 3; ++j)
        if (j != k && std::abs(hit[j]) > 1 + 1e-9) out = true;
    }
    expect += out;
  }
  ASSERT_GT(expect, 0u);
  ProjectOptions o;
  o.onto = "box";
  o.via = Via::Normal;
  o.center = Vec3d(0, 0, 0);
  Mesh a = m;
  EXPECT_EQ(project_mesh(a, o).box_faces_outside_cell, expect);
  o.via = Via::Surface;  // the orthographic foot never leaves the side
  Mesh b = m;
  EXPECT_EQ(project_mesh(b, o).box_faces_outside_cell, 0u);
}

}  // namespace
}  // namespace texmap
