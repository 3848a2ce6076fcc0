// Topology and UV statistics against closed forms: genus of sphere and torus, boundary loops of a cylinder,
// seams and flipped faces of hand-made UV layouts.
#include "mesh/mesh_stats.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

TEST(Stats, GenusComponentsBoundaries) {
  const MeshStats sphere = compute_stats(shapes::uv_sphere(16, 8));
  EXPECT_EQ(sphere.genus, 0);
  EXPECT_EQ(sphere.euler_characteristic, 2);
  EXPECT_EQ(sphere.closed_components, 1u);
  EXPECT_EQ(sphere.vertices, 16u * 7 + 2);
  EXPECT_EQ(sphere.faces_by_size.at(3), 32u);
  EXPECT_EQ(sphere.faces_by_size.at(4), 16u * 6);

  const MeshStats torus = compute_stats(shapes::torus(12, 8));
  EXPECT_EQ(torus.genus, 1);
  EXPECT_EQ(torus.euler_characteristic, 0);

  const MeshStats cyl = compute_stats(shapes::cylinder(10, 3));
  EXPECT_EQ(cyl.boundary_loops, 2u);
  EXPECT_EQ(cyl.closed_components, 0u);
  EXPECT_EQ(cyl.genus, 0);
  EXPECT_NEAR(cyl.bbox_max[2], 2.0, 0);
}

TEST(Stats, SeamsAndFlippedUVFaces) {
  Mesh g = shapes::grid(3, 2);
  MeshStats s = compute_stats(g);
  EXPECT_EQ(s.seam_edges, 0u);
  EXPECT_EQ(s.flipped_uv_faces, 0u);
  EXPECT_EQ(s.uv_max, Vec2d(1, 1));
  // Mirror face 0's UVs in u about its own centre: it becomes flipped, and its 2 interior edges become seams.
  const auto f0 = OpenMesh::FaceHandle(0);
  for (auto h : g.om.fh_range(f0)) {
    Vec2d t = g.om.texcoord2D(h);
    g.om.set_texcoord2D(h, Vec2d(1.0 / 3.0 - t[0], t[1]));
  }
  s = compute_stats(g);
  EXPECT_EQ(s.flipped_uv_faces, 1u);
  EXPECT_EQ(s.seam_edges, 2u);
  // A face collapsed to a point in UV has zero area.
  for (auto h : g.om.fh_range(OpenMesh::FaceHandle(5))) g.om.set_texcoord2D(h, Vec2d(0.5, 0.5));
  s = compute_stats(g);
  EXPECT_EQ(s.zero_uv_faces, 1u);
}

}  // namespace
}  // namespace texmap
