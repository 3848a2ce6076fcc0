// from_mesh (polygon_soup.h) against a serial walk of each face's halfedge loop (tests/support/soup_compare.h): all triangles (its
// one-pass path), triangles with one quad (the valence path, after the one-pass walk gave up part way), all quads,
// open and closed, with corner UVs; and faces_centroid on those corner lists against mesh_centroid on the mesh, bit
// for bit (mesh_centroid is held to closed forms in tests/mesh/test_centroid.cpp).
#include "mapping/refine/polygon_soup.h"
#include "mesh/centroid.h"
#include "tests/support/shapes.h"
#include "tests/support/soup_compare.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

void expect_same_corners(const Mesh& m) {
  const Polygons g = from_mesh(m);
  const PolyMesh& om = m.om;
  ASSERT_EQ(g.P, om.points());
  expect_corners_walk_the_faces(m, g);
  const Centroid a = mesh_centroid(om);
  const Centroid b = faces_centroid(g.P, g.nv, g.offs.data(), g.faces(), g.cv.data(), om.n_halfedges());
  EXPECT_EQ(a.volume, b.volume);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.point[i], b.point[i]) << i;  // bit for bit: the same sums in the same order
}

Mesh with_corner_uvs(Mesh m) {
  m.om.request_halfedge_texcoords2D();
  for (auto h : m.om.halfedges()) m.om.set_texcoord2D(h, Vec2d(0.25 * h.idx(), -0.5 * h.idx()));
  m.attrs.corner_uvs = true;
  return m;
}

TEST(PolygonSoup, FromMeshWalksEveryFaceLoopInOrder) {
  const Mesh tri = with_corner_uvs(shapes::uv_sphere(24, 12, 2.0, Vec3d(100.5, -3, 7), true));
  expect_same_corners(tri);
  EXPECT_TRUE(mesh_centroid(tri.om).volume);
  // The same sphere with quads between its pole caps: triangles at the poles, quads elsewhere, so the one-pass walk
  // meets a quad after some triangles.
  const Mesh mixed = with_corner_uvs(shapes::uv_sphere(24, 12, 2.0, Vec3d(100.5, -3, 7), false));
  ASSERT_EQ(mixed.om.valence(OpenMesh::FaceHandle(0)), 3u);
  size_t quads = 0;
  for (auto f : mixed.om.faces()) quads += mixed.om.valence(f) == 4;
  ASSERT_GT(quads, 0u);
  expect_same_corners(mixed);
  expect_same_corners(shapes::cube(0.75));
  // Open: a grid, then the triangle sphere without one face (its loop lengths no longer sum to the halfedges).
  expect_same_corners(shapes::grid(7, 5, 2.0, 1.0));
  Mesh open = shapes::uv_sphere(16, 8, 1.0, Vec3d(0, 0, 0), true);
  open.om.request_face_status();
  open.om.request_edge_status();
  open.om.request_vertex_status();
  open.om.delete_face(OpenMesh::FaceHandle(5), false);
  open.om.garbage_collection();
  expect_same_corners(open);
  EXPECT_FALSE(mesh_centroid(open.om).volume);
}

TEST(PolygonSoup, FromMeshIntoASoupLeavesNothingOfItsOldContents) {
  // Read into a soup that held another mesh (larger, with normals, poles and origins set): the same as a fresh read.
  const Mesh big = with_corner_uvs(shapes::uv_sphere(24, 12, 2.0, Vec3d(100.5, -3, 7), false));
  const Mesh small = with_corner_uvs(shapes::cube(0.75));
  Polygons g = from_mesh(big);
  g.N.assign(g.nv, Vec3d(0, 0, 1)), g.CN.assign(g.cv.size(), Vec3d(1, 0, 0)), g.on_axis.assign(g.nv, 1);
  g.origin.assign(g.faces(), 3), g.splits[7] = 9;
  const Polygons fresh = from_mesh(small);
  from_mesh(small, g);
  expect_same_soup(g, fresh);
  expect_same_corners(small);
}

}  // namespace
}  // namespace texmap
