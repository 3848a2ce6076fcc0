// Faces without a limit surface: OpenSubdiv's holes (t hole) and, with boundary interpolation none, the faces on
// the boundary. Far decides which faces those are (its own hole tag on the uniformly refined faces) and where the
// remaining surface lies (PrimvarRefiner::Limit); texmap's tessellation must leave exactly those faces out, keep
// every other point where Far puts it, and keep no point that only a hole had.
#include "tests/support/far_reference.h"
#include "mapping/patch/subdiv_patches.h"
#include "mapping/patch/tessellate_patches.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_soup.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace texmap {
namespace {

// A 5 x 5 grid of quads, bumpy and off-centre (no coordinate is a round number), one face a triangle pair.
Mesh grid_cage() {
  MeshSoup s;
  s.file = "grid";
  const int n = 5;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      s.positions.emplace_back(12.3 + 0.9 * i + 0.05 * j, -4.1 + 1.1 * j, 0.3 * std::sin(1.7 * i + 0.6 * j));
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (int v : {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}) s.corner_vertex.push_back(v);
  for (size_t f = 1; f <= static_cast<size_t>(n * n); ++f) s.face_offsets.push_back(static_cast<uint32_t>(4 * f));
  Warnings w;
  return build_mesh(std::move(s), w);
}

struct Compared {
  std::set<int> texmap_faces, far_faces;  // base faces with output facets
  size_t texmap_points = 0, far_points = 0;
  double largest_distance = 0;  // from each texmap point to Far's nearest limit point and back
};

// texmap at rate 4 against Far refined twice (a quad's rate-4 points are its level-2 points).
Compared compare(const SubdivOptions& opt) {
  const Mesh cage = grid_cage();
  SubdivPatches set(cage, opt, false);
  PatchAtlas atlas = layout_atlas(set.num_faces(), 1024, 2);
  TessellateOptions to;
  to.rate = 4;
  to.atlas = &atlas;
  const PatchTessellation t = tessellate_patches(set, to, "grid");
  const UniformRefinement u = far_uniform(cage, opt, 2, true);
  Compared c;
  for (int b : t.base_face) c.texmap_faces.insert(b);
  std::set<int> far_vertices;
  for (size_t q = 0; q + 1 < u.offs.size(); ++q) {
    if (u.hole[q]) continue;
    c.far_faces.insert(u.base_face[q]);
    for (int k = u.offs[q]; k < u.offs[q + 1]; ++k) far_vertices.insert(u.cv[k]);
  }
  c.texmap_points = t.mesh.om.n_vertices();
  c.far_points = far_vertices.size();
  for (auto v : t.mesh.om.vertices()) {
    double best = 1e300;
    for (int f : far_vertices) best = std::min(best, (t.mesh.om.point(v) - u.points[f]).norm());
    c.largest_distance = std::max(c.largest_distance, best);
  }
  for (int f : far_vertices) {
    double best = 1e300;
    for (auto v : t.mesh.om.vertices()) best = std::min(best, (t.mesh.om.point(v) - u.points[f]).norm());
    c.largest_distance = std::max(c.largest_distance, best);
  }
  EXPECT_EQ(t.report.faces_without_surface, 25 - c.far_faces.size());
  return c;
}

TEST(SubdivHoles, HoleFacesAreLeftOutAndTheRestIsFarsLimit) {
  SubdivOptions opt;
  opt.scheme = SubdivOptions::Scheme::Catmark;
  opt.hole_faces = {12, 0, 13};  // the centre, a corner of the grid, and the centre's neighbour
  const Compared c = compare(opt);
  EXPECT_EQ(c.far_faces.size(), 22u);
  EXPECT_EQ(c.texmap_faces, c.far_faces);
  EXPECT_EQ(c.texmap_points, c.far_points);  // no point that only a hole had
  EXPECT_LT(c.largest_distance, 1e-9);
  // Without the tags every face is there, and the surface of the others is unchanged by the holes (OpenSubdiv's
  // definition): the same check passes against the untagged refinement.
  const Compared all = compare(SubdivOptions{});
  EXPECT_EQ(all.texmap_faces.size(), 25u);
  EXPECT_GT(all.texmap_points, c.texmap_points);
}

TEST(SubdivHoles, BoundaryNoneLeavesOutTheBoundaryFaces) {
  SubdivOptions opt;
  opt.scheme = SubdivOptions::Scheme::Catmark;
  opt.boundary = SubdivOptions::Boundary::None;
  const Compared c = compare(opt);
  EXPECT_EQ(c.far_faces.size(), 9u);  // the 3 x 3 interior faces of the 5 x 5 grid
  EXPECT_EQ(c.texmap_faces, c.far_faces);
  EXPECT_EQ(c.texmap_points, c.far_points);
  EXPECT_LT(c.largest_distance, 1e-9);
}

TEST(SubdivHoles, TheCommandHonoursTheTagAndOpensTheHole) {
  // The OpenSubdiv shape format, as in its regression shape catmark_hole_test1: t hole on a middle face. The output
  // has a second boundary loop (the hole's rim) and no vertex of the hole's interior; the report counts it.
  test::TempDir d;
  std::string obj;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) obj += "v " + std::to_string(0.7 + i) + " " + std::to_string(j - 0.2) + " " + std::to_string(0.1 * ((i + j) % 2)) + "\n";
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      obj += "f " + std::to_string(j * 4 + i + 1) + " " + std::to_string(j * 4 + i + 2) + " " + std::to_string(j * 4 + i + 6) + " " +
             std::to_string(j * 4 + i + 5) + "\n";
  test::write_text(d.file("plain.obj"), obj);
  test::write_text(d.file("hole.obj"), obj + "t hole 1/0/0 4\n");
  for (const std::string name : {"plain", "hole"}) {
    const auto r = test::run(TEXMAP_BINARY, "patch " + d.file(name + ".obj") + " -o " + d.file(name + "_out.obj") + " --rate 4 --report " +
                                                d.file(name + ".json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  Warnings w;
  const Mesh plain = read_mesh(d.file("plain_out.obj"), w), hole = read_mesh(d.file("hole_out.obj"), w);
  // A rate-4 quad: 32 triangles and 9 interior points.
  EXPECT_EQ(plain.om.n_faces(), 9u * 32u);
  EXPECT_EQ(hole.om.n_faces(), 8u * 32u);
  EXPECT_EQ(plain.om.n_vertices() - hole.om.n_vertices(), 9u);
  auto loops = [](const PolyMesh& om) {
    size_t n = 0;
    std::set<int> seen;
    for (auto h : om.halfedges()) {
      if (!om.is_boundary(h) || seen.count(h.idx())) continue;
      ++n;
      for (auto g = h; seen.insert(g.idx()).second; g = om.next_halfedge_handle(g)) {
      }
    }
    return n;
  };
  EXPECT_EQ(loops(plain.om), 1u);
  EXPECT_EQ(loops(hole.om), 2u);
  const std::string report = test::read_text(d.file("hole.json"));
  EXPECT_NE(report.find("\"hole_faces\": 1"), std::string::npos) << report.substr(0, 300);
  EXPECT_NE(report.find("\"faces_without_surface\": 1"), std::string::npos);
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// The cage's topology as the file writes it reaches OpenSubdiv, not OpenMesh's repair of it: a face repeating a
// vertex (a bow-tie, as OpenSubdiv's regression shape catmark_nonman_edges has) and faces on a non-manifold edge
// (loop_val2_interior's) get vertex copies in the OpenMesh mesh, and Far's level 0 still has the file's vertices and
// each face's corners as written.
TEST(CageTopology, FarSeesTheFilesVerticesNotTheRepairsCopies) {
  test::TempDir d;
  // A 2 x 2 grid of quads (vertices 1..9), a bow-tie face 9 10 9 11 on its corner, and two triangles hinged on the
  // grid's edge 1-2 from both sides (three faces on one edge: non-manifold).
  std::string obj;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) obj += "v " + std::to_string(0.3 + i) + " " + std::to_string(j - 0.7) + " " + std::to_string(0.05 * i * j) + "\n";
  obj += "v 3.1 2.4 0.2\nv 2.5 3.2 -0.1\nv 0.9 -1.6 0.8\n";
  obj += "f 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\nf 5 6 9 8\nf 9 10 9 11\nf 2 1 12\n";
  test::write_text(d.file("cage.obj"), obj);
  Warnings w;
  EXPECT_THROW(read_mesh(d.file("cage.obj"), w), MeshError);  // other commands still refuse the bow-tie
  const Mesh cage = read_mesh(d.file("cage.obj"), w, BuildOptions{true});
  EXPECT_GT(cage.om.n_vertices(), 12u);  // OpenMesh needed copies
  EXPECT_EQ(cage.file_vertices(), 12u);
  SubdivOptions opt;
  opt.scheme = SubdivOptions::Scheme::Catmark;
  const SubdivPatches set(cage, opt, false);
  EXPECT_EQ(set.num_vertices(), 12u);
  // Each face's corners, as a cyclic sequence, are the file's.
  const std::vector<std::vector<int>> file_faces = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}, {8, 9, 8, 10}, {1, 0, 11}};
  ASSERT_EQ(set.num_faces(), file_faces.size());
  for (size_t f = 0; f < file_faces.size(); ++f) {
    std::vector<int> got;
    for (int k = 0; k < set.face_size(f); ++k) got.push_back(set.face_vertex(f, k));
    bool match = false;
    for (size_t r = 0; r < got.size() && !match; ++r) {
      std::vector<int> rot(got.begin() + r, got.end());
      rot.insert(rot.end(), got.begin(), got.begin() + r);
      match = rot == file_faces[f];
    }
    EXPECT_TRUE(match) << "face " << f;
  }
  // And the command tessellates it (before: "vertex 9 appears twice in the face").
  const auto r = test::run(TEXMAP_BINARY, "patch " + d.file("cage.obj") + " -o " + d.file("out.obj") + " --rate 3");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace texmap
