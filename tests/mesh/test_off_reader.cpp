// The OFF reader on files as CGAL's demo data writes them (found by running every mesh of Debian's libcgal-demo
// through the CLI): RGB colours without alpha, as 0..1 floats or 0..255 integers, and comments right after a number.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

Mesh read_text_off(const std::string& text) {
  test::TempDir d;
  const std::string p = d.file("m.off");
  test::write_text(p, text);
  Warnings w;
  return read_mesh(p, w);
}

std::string error_of(const std::string& text) {
  try {
    read_text_off(text);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

// The start of CGAL's data/meshes/mesh_with_colors.off: comments before the header, RGB floats, a comment glued to the
// last number ("0#red"), blank lines, and a face colour after the indices.
TEST(OffReader, RgbColoursAndCommentsGluedToNumbers) {
  const Mesh m = read_text_off(
      "#this is a comment\n# this is a second comment\nCOFF\n4 2 0\n\n"
      "-1 -1 0 0.9 0.0 0.0 #red\n0 -1 0 0.0 0.0 0.9        #blue\n1 -1 0 0.9 0 0#red\n\n1 0 0 0     0 0.9   #blue\n"
      "3 0 1 2     0.9 0 0       #red\n3 1 3 2 0.9 0 0#red\n");
  ASSERT_EQ(m.om.n_vertices(), 4u);
  ASSERT_EQ(m.om.n_faces(), 2u);
  const Vec3d p[4] = {{-1, -1, 0}, {0, -1, 0}, {1, -1, 0}, {1, 0, 0}};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(i)), p[i]) << i;
  EXPECT_TRUE(m.attrs.vertex_colors);
  EXPECT_FALSE(m.attrs.color_alpha);  // the file has none
  // 0.9 of 255 is 229.5: 230; alpha opaque.
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(0)), Vec4uc(230, 0, 0, 255));
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(1)), Vec4uc(0, 0, 230, 255));
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(2)), Vec4uc(230, 0, 0, 255));
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(3)), Vec4uc(0, 0, 230, 255));
}

TEST(OffReader, RgbaAndRgbIntegersAndAColourOnItsOwnLine) {
  // RGBA integers (CGAL's dino.off, cactus.off); RGB integers get an opaque alpha.
  Mesh m = read_text_off("COFF\n3 1 0\n0 0 0 192 192 192 255\n1 0 0 10 20 30 40\n0 1 0 1 2 3 4\n3 0 1 2\n");
  EXPECT_TRUE(m.attrs.color_alpha);
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(1)), Vec4uc(10, 20, 30, 40));
  EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(2)), Vec3d(0, 1, 0));
  m = read_text_off("COFF\n3 1 0\n0 0 0 192 192 192\n1 0 0 10 20 30\n0 1 0 1 2 3\n3 0 1 2\n");
  EXPECT_FALSE(m.attrs.color_alpha);
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(1)), Vec4uc(10, 20, 30, 255));
  EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(2)), Vec3d(0, 1, 0));
  // Free format: a colour on the line after its position is Geomview's RGBA.
  m = read_text_off("COFF\n3 1 0\n0 0 0\n1 0 0 0.5\n1 0 0\n0 1 0 0.5\n0 1 0\n0 0 1 0.5\n3 0 1 2\n");
  EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(1)), Vec3d(1, 0, 0));
  EXPECT_EQ(m.om.color(OpenMesh::VertexHandle(2)), Vec4uc(0, 0, 255, 128));
}

TEST(OffReader, AColourOfTwoValuesIsNamedByItsLine) {
  const std::string e = error_of("COFF\n3 1 0\n0 0 0 1 0 0\n1 0 0 1 0\n0 1 0 1 0 0\n3 0 1 2 0.5 0.5 0.5\n");
  EXPECT_NE(e.find("m.off:4"), std::string::npos) << e;
  EXPECT_NE(e.find("3 (RGB) or 4 (RGBA)"), std::string::npos) << e;
}

}  // namespace
}  // namespace texmap
