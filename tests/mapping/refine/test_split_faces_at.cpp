// split_faces_at (split_faces_at.h) on a mesh carrying every attribute a file can: each face split at a point
// becomes the fan of triangles around it, every piece keeps what the face carried (a corner at an old vertex its value
// in the face, the corner at the new vertex the means; listed from the face's corner before the piece's edge), groups
// and hole tags follow the pieces, and the rest of the mesh is untouched. The expected values are recorded from the
// mesh before the split, face by face, here.
#include "mapping/refine/split_faces_at.h"
#include "mesh/mesh_soup.h"
#include "tests/support/soup_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace texmap {
namespace {

// A strip of two quads and a triangle, off-centre, with colours, vertex normals, corner normals, corner UVs that
// differ per corner (a seam), face groups and a hole tag on the second quad.
Mesh strip() {
  MeshSoup s;
  s.file = "strip";
  s.positions = {{10, 0, 1}, {11, 0, 1}, {12, 0, 1.5}, {10, 1, 1}, {11, 1, 1.2}, {12, 1, 1.5}, {11, 2, 1.1}};
  for (size_t i = 0; i < s.positions.size(); ++i) {
    s.colors.push_back(Vec4uc(static_cast<unsigned char>(10 + 30 * i), static_cast<unsigned char>(200 - 20 * i), 7, 255));
    s.vertex_normals.push_back(Vec3d(0.1 * i, 0.05, 1).normalized());
  }
  const std::vector<std::vector<int>> faces = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 6}};
  for (const auto& f : faces) {
    for (int v : f) {
      s.corner_vertex.push_back(v);
      s.corner_uv.push_back(static_cast<int64_t>(s.uv_pool.size()));
      s.uv_pool.push_back(Vec2d(0.01 * static_cast<double>(s.uv_pool.size()), 0.5 + 0.02 * v));
      s.corner_normal.push_back(static_cast<int64_t>(s.normal_pool.size()));
      s.normal_pool.push_back(Vec3d(0.02 * static_cast<double>(s.normal_pool.size()), -0.03 * v, 1).normalized());
    }
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  }
  s.groups.names[FaceGroups::Material] = {"wood", "stone"};
  s.groups.face = {{-1, -1, 0, -1}, {-1, -1, 1, -1}, {-1, -1, 0, -1}};
  Warnings w;
  Mesh m = build_mesh(std::move(s), w);
  m.sharpness.hole_faces = {1};
  return m;
}

struct CornerValues {
  Vec3d normal;
  Vec2d uv;
};

// Per face and vertex, the corner's values.
std::map<std::pair<int, int>, CornerValues> corners_of(const Mesh& m) {
  std::map<std::pair<int, int>, CornerValues> out;
  for (auto f : m.om.faces())
    for (auto h : m.om.fh_range(f)) out[{f.idx(), m.om.to_vertex_handle(h).idx()}] = {m.om.normal(h), m.om.texcoord2D(h)};
  return out;
}

double area(const PolyMesh& om, OpenMesh::FaceHandle f) {
  std::vector<Vec3d> p;
  for (auto v : om.fv_range(f)) p.push_back(om.point(v));
  Vec3d n(0, 0, 0);
  for (size_t i = 1; i + 1 < p.size(); ++i) n += cross(p[i] - p[0], p[i + 1] - p[0]);
  return 0.5 * n.norm();
}

TEST(SplitFacesAt, EveryPieceCarriesWhatItsFaceCarried) {
  Mesh m = strip();
  ASSERT_TRUE(m.attrs.corner_uvs && m.attrs.corner_normals && m.attrs.vertex_normals && m.attrs.vertex_colors);
  ASSERT_EQ(m.om.n_faces(), 3u);
  const Mesh before = m;
  const auto was = corners_of(before);
  const Polygons g = from_mesh(m);
  // The second quad (a hole, "stone") at a point inside it, and the triangle at its centroid.
  const Vec3d q = 0.4 * m.om.point(OpenMesh::VertexHandle(1)) + 0.2 * m.om.point(OpenMesh::VertexHandle(2)) +
                  0.2 * m.om.point(OpenMesh::VertexHandle(5)) + 0.2 * m.om.point(OpenMesh::VertexHandle(4));
  const Vec3d t = (m.om.point(OpenMesh::VertexHandle(3)) + m.om.point(OpenMesh::VertexHandle(4)) +
                   m.om.point(OpenMesh::VertexHandle(6))) / 3.0;
  const std::vector<int> made = split_faces_at(m, g, {{1, q}, {2, t}});
  ASSERT_EQ(made, (std::vector<int>{7, 8}));
  EXPECT_EQ(m.om.n_vertices(), 9u);
  EXPECT_EQ(m.om.n_faces(), 3u + 3u + 2u);  // the quad became 4 triangles, the triangle 3
  EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(7)), q);
  EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(8)), t);

  // Face 0 untouched: the same corners with the same values.
  for (auto h : m.om.fh_range(OpenMesh::FaceHandle(0))) {
    const auto& v = was.at({0, m.om.to_vertex_handle(h).idx()});
    EXPECT_EQ(m.om.normal(h), v.normal);
    EXPECT_EQ(m.om.texcoord2D(h), v.uv);
  }
  EXPECT_EQ(m.om.valence(OpenMesh::FaceHandle(0)), 4u);

  // Which face each piece came from: the piece that kept the face's index, the others in order after the last face.
  const std::vector<int> origin = {0, 1, 2, 1, 1, 1, 2, 2};
  const std::vector<int> centre = {-1, 7, 8, 7, 7, 7, 8, 8};
  std::map<int, double> piece_area;
  for (auto f : m.om.faces()) {
    const int o = origin[static_cast<size_t>(f.idx())], c = centre[static_cast<size_t>(f.idx())];
    EXPECT_EQ(m.groups.face[static_cast<size_t>(f.idx())], before.groups.face[static_cast<size_t>(o)]) << f.idx();
    piece_area[o] += area(m.om, f);
    if (c < 0) continue;
    ASSERT_EQ(m.om.valence(f), 3u) << f.idx();
    // Listed a, b, new vertex, with (a, b) an edge of the face in its own order (the order the unwrap starts from).
    std::vector<int> loop, face;
    for (auto v : m.om.fv_range(f)) loop.push_back(v.idx());
    for (auto v : before.om.fv_range(OpenMesh::FaceHandle(o))) face.push_back(v.idx());
    EXPECT_EQ(loop[2], c) << f.idx();
    const auto a_at = std::find(face.begin(), face.end(), loop[0]);
    ASSERT_NE(a_at, face.end()) << f.idx();
    EXPECT_EQ(loop[1], *(a_at + 1 == face.end() ? face.begin() : a_at + 1)) << f.idx();
    bool has_centre = false;
    for (auto h : m.om.fh_range(f)) {
      const int v = m.om.to_vertex_handle(h).idx();
      if (v == c) {
        has_centre = true;
        // The means of the face's corners.
        Vec3d n(0, 0, 0);
        Vec2d uv(0, 0);
        int count = 0;
        for (const auto& [key, val] : was)
          if (key.first == o) n += val.normal, uv += val.uv, ++count;
        EXPECT_LT((m.om.normal(h) - n.normalized()).norm(), 1e-15) << f.idx();
        EXPECT_LT((m.om.texcoord2D(h) - uv / count).norm(), 1e-15) << f.idx();
        continue;
      }
      const auto& val = was.at({o, v});  // an old vertex of the face: its value in the face
      EXPECT_EQ(m.om.normal(h), val.normal) << f.idx() << " " << v;
      EXPECT_EQ(m.om.texcoord2D(h), val.uv) << f.idx() << " " << v;
    }
    EXPECT_TRUE(has_centre) << f.idx();
  }
  // The triangle's pieces tile it (split at a point of its plane; the quad is not planar, so its pieces' area is not
  // its fan's).
  EXPECT_NEAR(piece_area[2], area(before.om, OpenMesh::FaceHandle(2)), 1e-12);

  // New vertices: colours and normals the means of the face's vertices'.
  auto expect_vertex_means = [&](int c, const std::vector<int>& vs) {
    Vec3d n(0, 0, 0);
    double col[4] = {0, 0, 0, 0};
    for (int v : vs) {
      n += before.om.normal(OpenMesh::VertexHandle(v));
      for (int i = 0; i < 4; ++i) col[i] += before.om.color(OpenMesh::VertexHandle(v))[i];
    }
    EXPECT_LT((m.om.normal(OpenMesh::VertexHandle(c)) - n.normalized()).norm(), 1e-15);
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(c))[i], static_cast<int>(std::lround(col[i] / vs.size()))) << i;
  };
  expect_vertex_means(7, {1, 2, 5, 4});
  expect_vertex_means(8, {3, 4, 6});
  // Old vertices keep theirs.
  for (int v = 0; v < 7; ++v) {
    EXPECT_EQ(m.om.normal(OpenMesh::VertexHandle(v)), before.om.normal(OpenMesh::VertexHandle(v)));
    EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(v)), before.om.color(OpenMesh::VertexHandle(v)));
  }
  // Every piece of the hole face is a hole, and nothing else is.
  std::vector<int> holes = m.sharpness.hole_faces;
  std::sort(holes.begin(), holes.end());
  EXPECT_EQ(holes, (std::vector<int>{1, 3, 4, 5}));
  // The connectivity is whole: every inner edge has a face on each side, the boundary is the strip's outline.
  size_t boundary = 0;
  for (auto h : m.om.halfedges()) boundary += m.om.is_boundary(h);
  EXPECT_EQ(boundary, 7u);
  for (auto e : m.om.edges()) EXPECT_FALSE(m.om.is_boundary(m.om.halfedge_handle(e, 0)) && m.om.is_boundary(m.om.halfedge_handle(e, 1)));
}

TEST(SplitFacesAt, RereadingTheSplitFacesGivesTheWholeSoup) {
  // The triangle split (its piece keeps 3 corners: only the split faces are read again), then a quad (its piece has
  // fewer corners than the quad: the whole soup read again); each time against a fresh read of the split mesh.
  for (uint32_t f : {2u, 1u}) {
    Mesh m = strip();
    Polygons g = from_mesh(m);
    g.N.assign(g.nv, Vec3d(0, 0, 1)), g.on_axis.assign(g.nv, 0);  // (what the projection sets; reset by the read)
    const size_t faces = m.om.n_faces();
    Vec3d c(0, 0, 0);
    for (auto v : m.om.fv_range(OpenMesh::FaceHandle(static_cast<int>(f)))) c += m.om.point(v);
    split_faces_at(m, g, {{f, c / m.om.valence(OpenMesh::FaceHandle(static_cast<int>(f)))}});
    reread_faces(m, g, {f}, faces);
    const Polygons fresh = from_mesh(m);
    ASSERT_GT(fresh.faces(), faces);
    expect_same_soup(g, fresh);
    expect_corners_walk_the_faces(m, g);
  }
}

}  // namespace
}  // namespace texmap
