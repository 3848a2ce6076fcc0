// PLY headers as real exporters wrote them (found by running assimp's test models through the CLI): Blender 2.47
// wrote "Created by Blender3D 247 ..." without the "comment" keyword. Such a line is read as a comment with a
// warning naming it; the elements and properties are read as declared, and a header without end_header is refused.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

TEST(PlyHeader, ALineThatIsNoKeywordIsReadAsACommentWithAWarning) {
  test::TempDir d;
  const std::string p = d.file("wuson.ply");
  test::write_text(p,
                   "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org, source file: \nelement vertex 3\n"
                   "property float x\nproperty float y\nproperty float z\nproperty float s\nproperty float t\n"
                   "element face 1\nproperty list uchar uint vertex_indices\nend_header\n"
                   "0 0 0 0 0\n1 0 0 1 0\n0 2 0.5 0 1\n3 0 1 2\n");
  Warnings w;
  const Mesh m = read_mesh(p, w);
  ASSERT_EQ(m.om.n_vertices(), 3u);
  ASSERT_EQ(m.om.n_faces(), 1u);
  EXPECT_EQ(m.om.point(OpenMesh::VertexHandle(2)), Vec3d(0, 2, 0.5));
  bool named = false;
  for (const auto& item : w.items) named |= item.line == 3 && item.message.find("Created by Blender3D") != std::string::npos;
  EXPECT_TRUE(named);

  test::write_text(p, "ply\nformat ascii 1.0\nCreated by hand\nelement vertex 0\n");
  try {
    read_mesh(p, w);
    ADD_FAILURE() << "a header without end_header was read";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("end_header"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace texmap
