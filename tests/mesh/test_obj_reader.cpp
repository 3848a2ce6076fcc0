// OBJ parsing: every index form, negative indices, polygons, seams, colours, and exact number round trips.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

Mesh read_text_obj(const std::string& text, Warnings* w = nullptr) {
  test::TempDir d;
  const std::string p = d.file("m.obj");
  test::write_text(p, text);
  Warnings local;
  return read_mesh(p, w ? *w : local);
}

// The UV on the corner of face f at vertex v.
Vec2d corner_uv(const PolyMesh& om, int f, int v) {
  for (auto h : om.fh_range(OpenMesh::FaceHandle(f)))
    if (om.to_vertex_handle(h).idx() == v) return om.texcoord2D(h);
  ADD_FAILURE() << "no corner " << f << "," << v;
  return Vec2d(-1, -1);
}

TEST(ObjReader, AllIndexFormsAndNegativeIndices) {
  Mesh m = read_text_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 1\n"
      "f 1/1/1 2/2/1 3/3/1 4/4/1\n"  // v/vt/vn, a quad
      "f 2//1 5//1 3//1\n");         // v//vn
  EXPECT_EQ(m.om.n_vertices(), 5u);
  EXPECT_EQ(m.om.n_faces(), 2u);
  EXPECT_EQ(m.om.valence(OpenMesh::FaceHandle(0)), 4u);
  EXPECT_TRUE(m.attrs.corner_uvs);
  EXPECT_TRUE(m.attrs.vertex_normals);  // every corner of each vertex has the same normal
  EXPECT_EQ(corner_uv(m.om, 0, 2), Vec2d(1, 1));

  Mesh n = read_text_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.25\nvt 0.75 1\nf -3/-2 -2/-1 -1/-1\n");
  EXPECT_EQ(n.om.n_faces(), 1u);
  EXPECT_EQ(corner_uv(n.om, 0, 0), Vec2d(0.5, 0.25));
  EXPECT_EQ(corner_uv(n.om, 0, 2), Vec2d(0.75, 1));

  Mesh plain = read_text_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_FALSE(plain.attrs.corner_uvs);
  EXPECT_FALSE(plain.attrs.vertex_normals);
}

TEST(ObjReader, SeamCornersKeepTheirOwnUVs) {
  // Two triangles share the edge 2-3 but carry different UVs there: a seam.
  Mesh m = read_text_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "vt 0 0\nvt 0.5 0\nvt 0 0.5\nvt 0.6 0\nvt 0.6 0.5\nvt 1 0.5\n"
      "f 1/1 2/2 3/3\nf 2/4 4/6 3/5\n");
  EXPECT_EQ(m.om.n_vertices(), 4u);
  EXPECT_EQ(corner_uv(m.om, 0, 1), Vec2d(0.5, 0));
  EXPECT_EQ(corner_uv(m.om, 1, 1), Vec2d(0.6, 0));
  EXPECT_EQ(corner_uv(m.om, 0, 2), Vec2d(0, 0.5));
  EXPECT_EQ(corner_uv(m.om, 1, 2), Vec2d(0.6, 0.5));
}

TEST(ObjReader, PerCornerNormalsWhenCornersDisagree) {
  Mesh m = read_text_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 1 0\nf 1//1 2//1 3//1\nf 2//2 4//2 3//2\n");
  EXPECT_TRUE(m.attrs.corner_normals);
  EXPECT_FALSE(m.attrs.vertex_normals);
}

TEST(ObjReader, VertexColoursAndWhitespaceVariants) {
  Mesh m = read_text_obj("# c\r\nv 0 0 0 1 0 0\r\nv\t1 0 0 0 1 0\r\nv 0 1 0 0 0 1\r\n\r\nf 1 2 3\r\n");
  ASSERT_TRUE(m.attrs.vertex_colors);
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(0)), Vec4uc(255, 0, 0, 255));
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(2)), Vec4uc(0, 0, 255, 255));
}

// A comment after a statement's numbers ("v 1 2 3 # top", "f 1 2 3#quad") ends them: the file reads as the same file
// without the comments, small (the serial reader) and past the parallel reader's size (which hands such a file to
// the serial one). A '#' in a name is part of it.
TEST(ObjReader, CommentsAfterNumbersEndThem) {
  for (int n : {3, 420}) {  // 420 x 420 vertices with UVs: over 4 MB of text
    std::string plain, commented;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::string v = "v " + std::to_string(i * 0.25) + " " + std::to_string(j * 0.5) + " 0";
        plain += v + "\n";
        commented += v + ((i + j) % 2 ? " # vertex\n" : "#v\n");
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::string vt = "vt " + std::to_string(i / double(n)) + " " + std::to_string(j / double(n));
        plain += vt + "\n";
        commented += vt + " #uv\n";
      }
    plain += "usemtl m#1\n";
    commented += "usemtl m#1\n";
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        const int a = j * n + i + 1, b = a + 1, c = a + n + 1, d = a + n;
        auto corner = [](int k) { return std::to_string(k) + "/" + std::to_string(k); };
        const std::string f1 = "f " + corner(a) + " " + corner(b) + " " + corner(c), f2 = "f " + corner(a) + " " + corner(c) + " " + corner(d);
        plain += f1 + "\n" + f2 + "\n";
        commented += f1 + "#lower\n" + f2 + "\t# upper\n";
      }
    if (n > 3) {
      ASSERT_GT(commented.size(), size_t(4) << 20);
    }
    const Mesh a = read_text_obj(plain), b = read_text_obj(commented);
    ASSERT_EQ(a.om.n_vertices(), size_t(n) * n);
    ASSERT_EQ(b.om.n_vertices(), a.om.n_vertices());
    ASSERT_EQ(b.om.n_faces(), a.om.n_faces());
    ASSERT_TRUE(b.attrs.corner_uvs);
    for (auto v : a.om.vertices()) ASSERT_EQ(b.om.point(v), a.om.point(v)) << v.idx();
    for (auto f : a.om.faces()) {
      auto hb = b.om.fh_range(f).begin();
      for (auto h : a.om.fh_range(f)) {
        ASSERT_EQ(b.om.to_vertex_handle(*hb), a.om.to_vertex_handle(h)) << f.idx();
        ASSERT_EQ(b.om.texcoord2D(*hb), a.om.texcoord2D(h)) << f.idx();
        ++hb;
      }
    }
    ASSERT_EQ(b.groups.names[FaceGroups::Material].size(), 1u);
    EXPECT_EQ(b.groups.names[FaceGroups::Material][0], "m#1");
  }
}

TEST(ObjReader, RandomDoublesRoundTripExactly) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  std::string text;
  std::vector<double> xs;
  for (int i = 0; i < 300; ++i) {
    // Mixed scales: tiny, huge, ordinary.
    const double scale = std::pow(10.0, std::uniform_int_distribution<int>(-300, 300)(rng));
    const double x = u(rng) * scale, y = u(rng), z = u(rng) * 1e7 + 1e7;
    xs.insert(xs.end(), {x, y, z});
    char b[128];
    std::snprintf(b, sizeof b, "v %.17g %.17g %.17g\n", x, y, z);
    text += b;
  }
  text += "f 1 2 3\n";
  Mesh m = read_text_obj(text);
  test::TempDir d;
  write_mesh(m, d.file("o.obj"));
  Warnings w;
  Mesh back = read_mesh(d.file("o.obj"), w);
  ASSERT_EQ(back.om.n_vertices(), 300u);
  for (int i = 0; i < 300; ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(back.om.point(OpenMesh::VertexHandle(i))[k], xs[3 * i + k]) << i;
}

TEST(ObjReader, NonManifoldEdgeKeptWithWarning) {
  Warnings w;
  // Three triangles on one edge (1-2).
  Mesh m = read_text_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", &w);
  EXPECT_EQ(m.om.n_faces(), 3u);
  // The third face got its own copies of vertices 1 and 2 (used by the others); vertex 5, which only it uses, stays
  // itself, so the repair leaves no vertex isolated (issue 15: it used to copy all three and isolate vertex 5).
  EXPECT_EQ(m.om.n_vertices(), 7u);
  for (auto v : m.om.vertices()) EXPECT_FALSE(m.om.is_isolated(v)) << v.idx();
  ASSERT_FALSE(w.items.empty());
  EXPECT_NE(w.items[0].str().find("non-manifold"), std::string::npos);
}

// A closed octahedron (manifold: built in bulk) whose +x vertex sits on the midpoint of +y and +z: one face, the
// fourth line of faces, is a segment. The warning names it by its index and line, and every point is the file's.
// Again with a fin on the edge +x +y (three faces on it: built face by face), the same warning.
TEST(ObjReader, ZeroAreaFaceIsNamedAndPointsKeptInBulkAndFaceByFace) {
  for (bool fin : {false, true}) {
    std::vector<Vec3d> p = {{0, 0.5, 0.5}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    if (fin) p.push_back(Vec3d(2, 2, -1));
    // +x = 1, -x = 2, +y = 3, -y = 4, +z = 5, -z = 6; outward windings.
    std::string text;
    for (const Vec3d& q : p) text += "v " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + "\n";
    text += "f 1 6 3\nf 1 4 6\nf 2 3 6\nf 1 3 5\nf 2 6 4\nf 1 5 4\nf 2 5 3\nf 2 4 5\n";
    if (fin) text += "f 1 3 7\n";
    Warnings w;
    const Mesh m = read_text_obj(text, &w);
    ASSERT_EQ(m.om.n_faces(), fin ? 9u : 8u);
    ASSERT_GE(m.om.n_vertices(), p.size());
    for (size_t v = 0; v < p.size(); ++v) EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(static_cast<int>(v))), p[v]) << v;
    size_t found = 0, nonmanifold = 0;
    for (const Diagnostic& d : w.items) {
      nonmanifold += d.message.find("non-manifold") != std::string::npos;
      if (d.message.find("zero area") == std::string::npos) continue;
      ++found;
      EXPECT_NE(d.message.find("1 face(s) have zero area (first: face 3)"), std::string::npos) << d.str();
      EXPECT_EQ(d.line, static_cast<long>(p.size()) + 4);  // the vertex lines, then the fourth face
    }
    EXPECT_EQ(found, 1u) << fin;
    EXPECT_EQ(nonmanifold, fin ? 1u : 0u);
  }
}

}  // namespace
}  // namespace texmap
