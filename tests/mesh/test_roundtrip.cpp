// Round trips through every format: what both formats hold survives (exactly for text and float formats,
// within the quantization bound for Draco); geometry-only formats refuse to drop attributes unless told.
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace texmap {
namespace {

struct CornerValue {
  Vec3d p;
  Vec2d uv{0, 0};
  Vec3d n{0, 0, 0};
  Vec4uc c{0, 0, 0, 0};
};

// Corners of face f in order, rotated to start at the corner with the smallest position (lexicographic), so two
// meshes whose faces start at different corners compare equal.
std::vector<CornerValue> corners(const Mesh& m, int f) {
  const PolyMesh& om = m.om;
  std::vector<CornerValue> cs;
  for (auto h : om.fh_range(OpenMesh::FaceHandle(f))) {
    CornerValue c;
    const auto v = om.to_vertex_handle(h);
    c.p = om.point(v);
    if (m.attrs.corner_uvs) c.uv = om.texcoord2D(h);
    if (m.attrs.corner_normals) c.n = om.normal(h);
    else if (m.attrs.vertex_normals) c.n = om.normal(v);
    if (m.attrs.vertex_colors) c.c = om.color(v);
    cs.push_back(c);
  }
  size_t best = 0;
  for (size_t i = 1; i < cs.size(); ++i)
    if (std::lexicographical_compare(cs[i].p.data(), cs[i].p.data() + 3, cs[best].p.data(), cs[best].p.data() + 3)) best = i;
  std::rotate(cs.begin(), cs.begin() + best, cs.end());
  return cs;
}

void expect_same_corners(const Mesh& a, const Mesh& b, bool colors) {
  ASSERT_EQ(a.om.n_faces(), b.om.n_faces());
  for (size_t f = 0; f < a.om.n_faces(); ++f) {
    const auto ca = corners(a, static_cast<int>(f)), cb = corners(b, static_cast<int>(f));
    ASSERT_EQ(ca.size(), cb.size()) << f;
    for (size_t k = 0; k < ca.size(); ++k) {
      EXPECT_EQ(ca[k].p, cb[k].p) << "face " << f;
      EXPECT_EQ(ca[k].uv, cb[k].uv) << "face " << f;
      EXPECT_EQ(ca[k].n, cb[k].n) << "face " << f;
      if (colors) { EXPECT_EQ(ca[k].c, cb[k].c) << "face " << f; }
    }
  }
}

// A cube with seams (corner UVs), flat corner normals, vertex colours, and positions that need all 17 digits.
Mesh rich_cube() {
  Mesh m = shapes::cube(0.5);
  m.attrs.vertex_colors = true;
  request_attributes(m);
  std::mt19937 rng(3);
  for (auto v : m.om.vertices()) {
    m.om.set_point(v, m.om.point(v) * (1.0 + 1e-9 * std::uniform_real_distribution<double>(0, 1)(rng)) + Vec3d(1e6 / 3.0, 0.1, -7.0 / 3.0));
    m.om.set_color(v, Vec4uc(static_cast<unsigned char>(rng()), static_cast<unsigned char>(rng()), static_cast<unsigned char>(rng()), 255));
  }
  for (auto h : m.om.halfedges())
    if (!m.om.is_boundary(h)) m.om.set_texcoord2D(h, m.om.texcoord2D(h) + Vec2d(1.0 / 3.0, 1e-12));
  return m;
}

TEST(RoundTrip, ObjKeepsEverythingExactly) {
  test::TempDir d;
  const Mesh m = rich_cube();
  write_mesh(m, d.file("c.obj"));
  Warnings w;
  const Mesh b = read_mesh(d.file("c.obj"), w);
  EXPECT_EQ(b.om.n_vertices(), 8u);  // seams are corner UVs, not split vertices
  EXPECT_TRUE(b.attrs.corner_uvs && b.attrs.corner_normals && b.attrs.vertex_colors);
  expect_same_corners(m, b, true);
}

// Many vertices (several of the writer's blocks of 4096), each with one to three distinct UVs and normals among its
// corners: the file has one vt (vn) per distinct (vertex, value) pair, counted here from the mesh, and every corner
// reads back its own value.
TEST(RoundTrip, ObjNumbersEachVertexsDistinctCornerValuesAcrossBlocks) {
  test::TempDir d;
  Mesh m = shapes::uv_sphere(420, 130, 1.0, Vec3d(0.25, -3, 7));
  m.attrs.corner_uvs = m.attrs.corner_normals = true;
  request_attributes(m);
  // Per corner: a value from its face's index mod 3 (so a vertex's corners share some values, not all).
  std::set<std::pair<int, std::array<double, 2>>> uvs;
  std::set<std::pair<int, std::array<double, 3>>> normals;
  for (auto f : m.om.faces())
    for (auto h : m.om.fh_range(f)) {
      const int v = m.om.to_vertex_handle(h).idx(), k = f.idx() % 3;
      const Vec2d uv(v / 1e5 + k / 7.0, 1.0 / (k + 3));
      const Vec3d n = k == 2 ? Vec3d(0, 0, 1) : Vec3d(1.0 / 3.0, k, 0);
      m.om.set_texcoord2D(h, uv);
      m.om.set_normal(h, n);
      uvs.insert({v, {uv[0], uv[1]}});
      normals.insert({v, {n[0], n[1], n[2]}});
    }
  ASSERT_GT(m.om.n_vertices(), 3 * 4096u);
  write_mesh(m, d.file("s.obj"));
  size_t vt = 0, vn = 0;
  std::istringstream text(test::read_text(d.file("s.obj")));
  for (std::string line; std::getline(text, line);) vt += line.rfind("vt ", 0) == 0, vn += line.rfind("vn ", 0) == 0;
  EXPECT_EQ(vt, uvs.size());
  EXPECT_EQ(vn, normals.size());
  EXPECT_GT(uvs.size(), 2 * m.om.n_vertices());  // the case is not trivial: most vertices have several values
  Warnings w;
  const Mesh b = read_mesh(d.file("s.obj"), w);
  EXPECT_EQ(b.om.n_vertices(), m.om.n_vertices());
  expect_same_corners(m, b, false);
}

// Two fans of triangles meeting at one vertex only (a gap on either side: boundary halfedges in the middle of its
// circulation), whose 22 corners there carry 20 distinct UVs (two repeated, not next to one another), past the
// writer's per-vertex case of one value; rim corners one or two each. The vt count is the distinct (vertex, value)
// pairs counted here, and every corner reads back its own value.
TEST(RoundTrip, ObjNumbersAVertexWithManyDistinctCornerValues) {
  test::TempDir d;
  Mesh m;
  PolyMesh& om = m.om;
  const int n = 24;
  const auto centre = om.add_vertex(Vec3d(0.5, -0.25, 3));
  std::vector<OpenMesh::VertexHandle> rim;
  for (int i = 0; i < n; ++i) rim.push_back(om.add_vertex(Vec3d(0.5 + std::cos(i * 2 * M_PI / n), -0.25 + std::sin(i * 2 * M_PI / n), 3)));
  for (int i = 0; i < n; ++i) {
    if (i == 12 || i == 23) continue;  // the gaps
    ASSERT_TRUE(om.add_face(centre, rim[static_cast<size_t>(i)], rim[static_cast<size_t>((i + 1) % n)]).is_valid());
  }
  m.attrs.corner_uvs = true;
  request_attributes(m);
  std::set<std::pair<int, std::array<double, 2>>> uvs;
  for (auto f : om.faces())
    for (auto h : om.fh_range(f)) {
      const int v = om.to_vertex_handle(h).idx();
      const Vec2d uv = v == centre.idx() ? Vec2d((f.idx() * 7 % 20) / 20.0, 1.0 / 3.0) : Vec2d(v / 100.0, (f.idx() % 2) / 3.0);
      om.set_texcoord2D(h, uv);
      uvs.insert({v, {uv[0], uv[1]}});
    }
  EXPECT_EQ(om.valence(centre), 24u);  // 22 faces' edges, 2 of them boundary on each side of a gap
  ASSERT_EQ(std::count_if(uvs.begin(), uvs.end(), [&](const auto& e) { return e.first == centre.idx(); }), 20);
  write_mesh(m, d.file("fan.obj"));
  size_t vt = 0;
  std::istringstream text(test::read_text(d.file("fan.obj")));
  for (std::string line; std::getline(text, line);) vt += line.rfind("vt ", 0) == 0;
  EXPECT_EQ(vt, uvs.size());
  Warnings w;
  const Mesh b = read_mesh(d.file("fan.obj"), w);
  expect_same_corners(m, b, false);
}

// Faces of 3 to 400 corners with UVs and normals per corner, coordinates of 17 digits: every corner reads back as
// written. (An overrun of the room the writer asks for would not show here, the block's buffer having room to spare
// from the longer v lines; TextBlock::commit aborts on one.)
TEST(RoundTrip, ObjKeepsFacesOfManyCorners) {
  test::TempDir d;
  Mesh m;
  PolyMesh& om = m.om;
  for (int n : {3, 4, 5, 17, 40, 400}) {
    std::vector<OpenMesh::VertexHandle> loop;
    for (int i = 0; i < n; ++i)
      loop.push_back(om.add_vertex(Vec3d(n + std::cos(i * 2 * M_PI / n) / 3.0, std::sin(i * 2 * M_PI / n) / 7.0, -1.0 / 3.0)));
    ASSERT_TRUE(om.add_face(loop).is_valid());
  }
  m.attrs.corner_uvs = m.attrs.corner_normals = true;
  request_attributes(m);
  for (auto h : om.halfedges())
    if (!om.is_boundary(h)) om.set_texcoord2D(h, Vec2d(h.idx() / 3.0, -h.idx() / 11.0)), om.set_normal(h, Vec3d(0, h.idx() % 2, 1));
  write_mesh(m, d.file("ngons.obj"));
  Warnings w;
  const Mesh b = read_mesh(d.file("ngons.obj"), w);
  EXPECT_EQ(b.om.n_faces(), 6u);
  expect_same_corners(m, b, false);
}

TEST(RoundTrip, PlyBinaryAndAsciiSplitSeamVerticesAndKeepValues) {
  const Mesh m = rich_cube();
  // Independent count: each of the 8 cube vertices has 3 corners with 3 different flat normals -> 24 vertices.
  for (bool ascii : {false, true}) {
    test::TempDir d;
    WriteOptions o;
    o.ply_ascii = ascii;
    const WriteReport r = write_mesh(m, d.file("c.ply"), o);
    EXPECT_EQ(r.vertices_written, 24u);
    EXPECT_EQ(r.vertices_split, 16u);
    Warnings w;
    const Mesh b = read_mesh(d.file("c.ply"), w);
    EXPECT_EQ(b.om.n_vertices(), 24u);
    EXPECT_TRUE(b.attrs.corner_uvs && b.attrs.vertex_normals && b.attrs.vertex_colors);
    // PLY normals come back per vertex (of the split vertices); compare values per corner.
    expect_same_corners(m, b, true);
    // And back to OBJ: the seams are still exact.
    write_mesh(b, d.file("c.obj"));
    const Mesh c = read_mesh(d.file("c.obj"), w);
    expect_same_corners(m, c, true);
  }
}

TEST(RoundTrip, PlyReadsTextureUAndCornerTexcoordLists) {
  test::TempDir d;
  test::write_text(d.file("a.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "property float texture_u\nproperty float texture_v\nelement face 1\n"
                   "property list uchar int vertex_indices\nend_header\n0 0 0 0.25 0.5\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n");
  Warnings w;
  Mesh a = read_mesh(d.file("a.ply"), w);
  ASSERT_TRUE(a.attrs.corner_uvs);
  bool found = false;
  for (auto h : a.om.fh_range(OpenMesh::FaceHandle(0)))
    if (a.om.to_vertex_handle(h).idx() == 0) found = a.om.texcoord2D(h) == Vec2d(0.25, 0.5);
  EXPECT_TRUE(found);
  test::write_text(d.file("b.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
                   "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 6 0.5 0.5 1 0.5 0.5 1\n");
  Mesh b = read_mesh(d.file("b.ply"), w);
  ASSERT_TRUE(b.attrs.corner_uvs);
  for (auto h : b.om.fh_range(OpenMesh::FaceHandle(0)))
    if (b.om.to_vertex_handle(h).idx() == 1) { EXPECT_EQ(b.om.texcoord2D(h), Vec2d(1, 0.5)); }
}

TEST(RoundTrip, DracoWithinQuantizationBound) {
  test::TempDir d;
  Mesh m = shapes::uv_sphere(24, 12, 2.0);
  m.attrs.corner_uvs = true;
  request_attributes(m);
  for (auto h : m.om.halfedges())
    if (!m.om.is_boundary(h)) {
      const Vec3d p = m.om.point(m.om.to_vertex_handle(h));
      m.om.set_texcoord2D(h, Vec2d(0.5 + 0.25 * p[0], 0.5 + 0.25 * p[1]));
    }
  for (int bits : {10, 14}) {
    WriteOptions o;
    o.draco_position_bits = bits;
    o.draco_texcoord_bits = bits;
    const WriteReport r = write_mesh(m, d.file("s.drc"), o);
    EXPECT_GT(r.faces_triangulated, 0u);  // the sphere's quads became triangles
    // Closed-form bound: Draco quantizes each axis over the largest extent (4 for the sphere of radius 2) into
    // 2^bits - 1 steps; rounding errs by at most half a step per axis (plus float32 rounding).
    const double step = 4.0 / ((1 << bits) - 1);
    const double bound = 0.5 * step * std::sqrt(3.0) + 1e-6;
    EXPECT_LE(r.max_position_error, bound);
    EXPECT_GT(r.max_position_error, 0.05 * step);  // quantization did happen
    Warnings w;
    Mesh b = read_mesh(d.file("s.drc"), w);
    EXPECT_TRUE(b.attrs.corner_uvs);
    EXPECT_EQ(b.om.n_vertices(), m.om.n_vertices());
    // Independently of the report: every decoded vertex lies within the bound of an original one.
    double worst = 0;
    for (auto v : b.om.vertices()) {
      double best = 1e300;
      for (auto u : m.om.vertices()) best = std::min(best, (b.om.point(v) - m.om.point(u)).norm());
      worst = std::max(worst, best);
    }
    EXPECT_LE(worst, bound);
    EXPECT_NEAR(worst, r.max_position_error, 1e-9 + 0.5 * step);
  }
}

TEST(RoundTrip, OffAndStlRefuseToDropAttributesUnlessAsked) {
  test::TempDir d;
  const Mesh m = rich_cube();
  EXPECT_THROW(write_mesh(m, d.file("c.off")), MeshError);
  EXPECT_THROW(write_mesh(m, d.file("c.stl")), MeshError);
  EXPECT_FALSE(test::file_exists(d.file("c.off")));
  WriteOptions o;
  o.drop_attributes = true;
  write_mesh(m, d.file("c.off"), o);
  const WriteReport r = write_mesh(m, d.file("c.stl"), o);
  EXPECT_EQ(r.faces_written, 12u);
  Warnings w;
  const Mesh off = read_mesh(d.file("c.off"), w);
  ASSERT_EQ(off.om.n_vertices(), 8u);
  for (auto v : off.om.vertices()) EXPECT_EQ(off.om.point(v), m.om.point(v));  // 17 significant digits
  const Mesh stl = read_mesh(d.file("c.stl"), w);
  EXPECT_EQ(stl.om.n_faces(), 12u);
  EXPECT_EQ(stl.om.n_vertices(), 8u);  // corners welded by exact (float) position
}

TEST(RoundTrip, FailedWriteLeavesNoFileAndKeepsOldOne) {
  test::TempDir d;
  test::write_text(d.file("keep.off"), "old");
  Mesh m = rich_cube();
  EXPECT_THROW(write_mesh(m, d.file("keep.off")), MeshError);  // refused: would drop attributes
  EXPECT_EQ(test::read_text(d.file("keep.off")), "old");
  EXPECT_THROW(write_mesh(m, d.file("nofolder/x.obj")), MeshError);
}

// A point cloud (CGAL's points_3/*.ply) to Draco or glTF: refused before writing, saying why, and nothing written
// (glTF used to get a scene without meshes, which the Khronos validator rejects, and the points were lost); PLY keeps
// its points.
TEST(RoundTrip, PointCloudToDracoOrGltfIsRefusedByName) {
  test::TempDir d;
  Mesh m;
  for (int i = 0; i < 5; ++i) m.om.add_vertex(Vec3d(i, i * i, 0.5));
  for (const char* name : {"c.drc", "c.glb", "c.gltf"}) {
    try {
      write_mesh(m, d.file(name));
      ADD_FAILURE() << name << " written";
    } catch (const MeshError& e) {
      EXPECT_NE(std::string(e.what()).find("no faces"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(test::file_exists(d.file(name))) << name;
  }
  EXPECT_FALSE(test::file_exists(d.file("c.bin")));
  write_mesh(m, d.file("c.ply"));
  Warnings w;
  const Mesh back = read_mesh(d.file("c.ply"), w);
  ASSERT_EQ(back.om.n_vertices(), 5u);
  EXPECT_EQ(back.om.point(OpenMesh::VertexHandle(3)), Vec3d(3, 9, 0.5));
}

}  // namespace
}  // namespace texmap
