// OpenSubdiv's shape-format tags (t interpolateboundary, t creasemethod, t smoothtriangles, t facevaryinginterpolate-
// boundary) are read, kept through OBJ, and honoured by `texmap patch` exactly as OpenSubdiv defines them: the limit
// positions of the cage's vertices in the output equal Far's own evaluation (FarPatchEvaluator: adaptive refinement
// and a PatchTable, a second method) for the same Sdc options, and differ from the untagged surface.
#include "mapping/patch/bezier_patches.h"
#include "tests/support/far_reference.h"
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <tuple>

namespace texmap {
namespace {

// A 4 x 4 grid of quads with a crease chain of varying sharpness (1, 2, 3: Chaikin's rule averages along the chain),
// plus a fan of triangles on one side (smoothtriangles changes them).
std::string cage_obj(const std::string& tags) {
  std::string s;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) s += "v " + std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(0.2 * ((i * j) % 3)) + "\n";
  auto id = [](int i, int j) { return j * 5 + i + 1; };
  // Quads first, the triangles last: Far's evaluator numbers faces as ptex faces, which equal base faces only up to
  // the first non-quad.
  std::string tris;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      if (i == 3 && j < 2) {  // split into two triangles
        tris += "f " + std::to_string(id(i, j)) + " " + std::to_string(id(i + 1, j)) + " " + std::to_string(id(i + 1, j + 1)) + "\n";
        tris += "f " + std::to_string(id(i, j)) + " " + std::to_string(id(i + 1, j + 1)) + " " + std::to_string(id(i, j + 1)) + "\n";
        continue;
      }
      s += "f " + std::to_string(id(i, j)) + " " + std::to_string(id(i + 1, j)) + " " + std::to_string(id(i + 1, j + 1)) + " " +
           std::to_string(id(i, j + 1)) + "\n";
    }
  s += tris;
  // 0-based vertex indices: the row j = 2 from i = 0 to 3.
  s += "t crease 4/3/0 10 11 12 13 1 2 3\n";
  return s + tags;
}

// Limit positions of the cage's vertices, as texmap patch writes them (output vertex v < nv is the limit of cage
// vertex v).
std::vector<Vec3d> patch_vertices(const std::string& cage, const std::string& options, size_t nv) {
  test::TempDir d;
  test::write_text(d.file("cage.obj"), cage);
  const auto r = test::run(TEXMAP_BINARY, "patch " + d.file("cage.obj") + " -o " + d.file("out.ply") + " --scheme catmark --rate 2 " + options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Warnings w;
  const Mesh m = read_mesh(d.file("out.ply"), w);
  std::vector<Vec3d> p;
  for (size_t v = 0; v < nv; ++v) p.push_back(m.om.point(OpenMesh::VertexHandle(static_cast<int>(v))));
  return p;
}

// Far's exact limit position of every cage vertex: uniform refinement to level 4 (past the creases' sharpness 3, and
// past the first level that turns triangles into quads) and PrimvarRefiner::Limit there, read at the refined corners
// that sit on a base quad's corners. OpenSubdiv's own answer, computed without Bfr or the tessellator.
std::vector<Vec3d> far_vertices(const std::string& cage_text, const SubdivOptions& opt) {
  test::TempDir d;
  test::write_text(d.file("cage.obj"), cage_text);
  Warnings w;
  Mesh cage = read_mesh(d.file("cage.obj"), w);
  SubdivOptions o = opt;
  o.scheme = SubdivOptions::Scheme::Catmark;
  o.crease_edges = cage.sharpness.crease_edges;
  o.crease_sharpness = cage.sharpness.crease_sharpness;
  const UniformRefinement u = far_uniform(cage, o, 4, true);
  std::vector<Vec3d> p(cage.om.n_vertices(), Vec3d(NAN, NAN, NAN));  // NaN: on no quad (not compared)
  for (size_t q = 0; q + 1 < u.offs.size(); ++q) {
    const auto f = OpenMesh::FaceHandle(u.base_face[q]);
    if (cage.om.valence(f) != 4) continue;
    std::vector<int> fv;
    for (auto v : cage.om.fv_range(f)) fv.push_back(v.idx());
    for (int c = u.offs[q]; c < u.offs[q + 1]; ++c) {
      const Vec2d st = u.corner_st[c];
      const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 0; k < 4; ++k)
        if (st[0] == corner[k][0] && st[1] == corner[k][1]) p[fv[k]] = u.points[u.cv[c]];
    }
  }
  return p;
}

double largest_difference(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::isfinite(a[i][0]) && std::isfinite(b[i][0])) {
      d = std::max(d, (a[i] - b[i]).norm());
    }
  return d;
}

TEST(SubdivTags, InterpolateBoundaryTagIsHonoured) {
  const size_t nv = 25;
  SubdivOptions edge_only;
  edge_only.boundary = SubdivOptions::Boundary::EdgeOnly;
  const auto tagged = patch_vertices(cage_obj("t interpolateboundary 1/0/0 2\n"), "", nv);
  const auto far = far_vertices(cage_obj(""), edge_only);
  EXPECT_LT(largest_difference(tagged, far), 1e-9);
  // The same as the command-line option, and not the default surface.
  EXPECT_LT(largest_difference(tagged, patch_vertices(cage_obj(""), "--boundary edge-only", nv)), 1e-12);
  EXPECT_GT(largest_difference(tagged, patch_vertices(cage_obj(""), "", nv)), 1e-3);
  // The command line wins over the tag.
  EXPECT_LT(largest_difference(patch_vertices(cage_obj("t interpolateboundary 1/0/0 2\n"), "--boundary edge-and-corner", nv),
                               patch_vertices(cage_obj(""), "", nv)), 1e-12);
}

TEST(SubdivTags, ChaikinCreaseMethodTagIsHonoured) {
  const size_t nv = 25;
  SubdivOptions chaikin;
  chaikin.creasing = SubdivOptions::Creasing::Chaikin;
  const auto tagged = patch_vertices(cage_obj("t creasemethod 0/0/1 chaikin\n"), "", nv);
  EXPECT_LT(largest_difference(tagged, far_vertices(cage_obj(""), chaikin)), 1e-9);
  EXPECT_GT(largest_difference(tagged, patch_vertices(cage_obj(""), "", nv)), 1e-4);  // was byte-identical before
}

TEST(SubdivTags, SmoothTrianglesTagIsHonoured) {
  const size_t nv = 25;
  SubdivOptions smooth;
  smooth.triangles = SubdivOptions::Triangles::Smooth;
  const auto tagged = patch_vertices(cage_obj("t smoothtriangles 0/0/1 smooth\n"), "", nv);
  EXPECT_LT(largest_difference(tagged, far_vertices(cage_obj(""), smooth)), 1e-9);
  EXPECT_GT(largest_difference(tagged, patch_vertices(cage_obj(""), "", nv)), 1e-5);
}

TEST(SubdivTags, CreaseVertexListsReadAsPairsOrChainsByTheirCounts) {
  // OpenSubdiv's shape reader takes a crease tag's vertices in pairs (j += 2); RenderMan's crease is a chain. The
  // sharpness count decides where it can; one sharpness over an even count is read as OpenSubdiv reads it.
  test::TempDir d;
  using E = std::vector<std::pair<int, int>>;
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  for (const auto& [tag, edges, sharp, warned] :
       {std::tuple<std::string, E, std::vector<double>, bool>{"t crease 2/1/0 0 1 2", {{0, 1}}, {2}, false},
        {"t crease 4/2/0 0 1 2 3 1 2", {{0, 1}, {2, 3}}, {1, 2}, false},
        {"t crease 4/3/0 0 1 2 3 1 2 3", {{0, 1}, {1, 2}, {2, 3}}, {1, 2, 3}, false},
        {"t crease 4/1/0 0 1 2 3 5", {{0, 1}, {2, 3}}, {5, 5}, true},
        {"t crease 3/1/0 0 1 2 5", {{0, 1}, {1, 2}}, {5, 5}, true}}) {
    test::write_text(d.file("c.obj"), tri + tag + "\n");
    Warnings w;
    const Mesh m = read_mesh(d.file("c.obj"), w);
    EXPECT_EQ(m.sharpness.crease_edges, edges) << tag;
    EXPECT_EQ(m.sharpness.crease_sharpness, sharp) << tag;
    bool said = false;
    for (const auto& x : w.items) said = said || x.message.find("tag 'crease' with") != std::string::npos;
    EXPECT_EQ(said, warned) << tag;
  }
  test::write_text(d.file("bad.obj"), tri + "t crease 6/4/0 0 1 1 2 2 3 1 2 3 4\n");  // pairs need 3, a chain 5
  Warnings w;
  EXPECT_THROW(read_mesh(d.file("bad.obj"), w), MeshError);
}

TEST(SubdivTags, TagsSurviveAnObjRoundTripAndUnsupportedOnesAreCounted) {
  test::TempDir d;
  test::write_text(d.file("a.obj"), cage_obj("t interpolateboundary 1/0/0 2\nt facevaryinginterpolateboundary 1/0/0 4\n"
                                             "t creasemethod 0/0/1 chaikin\nt smoothtriangles 0/0/1 smooth\nt hole 1/0/0 5\n"
                                             "t hedit 1/2/1 3 0.5 -1 attr\nt hedit 1/2/1 4 0.5 -1 attr\n"));
  Warnings w;
  Mesh m = read_mesh(d.file("a.obj"), w);
  bool counted = false;
  for (const auto& x : w.items) counted = counted || x.message.find("2 't hedit' tag(s) not supported") != std::string::npos;
  EXPECT_TRUE(counted);
  write_mesh(m, d.file("b.obj"));
  Warnings w2;
  const Mesh b = read_mesh(d.file("b.obj"), w2);
  EXPECT_EQ(b.sharpness.vtx_boundary, 2);
  EXPECT_EQ(b.sharpness.fvar_boundary, 4);
  EXPECT_EQ(b.sharpness.crease_method, 1);
  EXPECT_EQ(b.sharpness.smooth_triangles, 1);
  EXPECT_EQ(b.sharpness.hole_faces, std::vector<int>{5});
  EXPECT_EQ(b.sharpness.crease_edges, m.sharpness.crease_edges);
  // The hole is left open, and said (test_subdiv_holes.cpp checks the surface against Far).
  const auto r = test::run(TEXMAP_BINARY, "patch " + d.file("a.obj") + " -o " + d.file("o.obj") + " --scheme catmark --rate 2 --report -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 face(s) without a surface (holes) left open"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// A flat bicubic patch over [x0, x0 + 1] x [y0, y0 + 1] at height z (control points on a uniform grid).
BezierPatch square(double x0, double y0) {
  BezierPatch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.cp[i][j] = Vec3d(x0 + j / 3.0, y0 + i / 3.0, 0);
  return p;
}

TEST(BezierWeld, PatchesThatOnlyTouchAtACornerStaySeparate) {
  // The Utah teapot's handle meets its body at a single corner: welding by position made that point one
  // non-manifold vertex. Welding along shared edges keeps the two patches apart there.
  const BezierPatches touching({square(0, 0), square(1, 1)});
  EXPECT_EQ(touching.num_vertices(), 8u);
  const BezierPatches sharing({square(0, 0), square(1, 0)});  // one edge in common: 6 vertices, 7 edges
  EXPECT_EQ(sharing.num_vertices(), 6u);
  EXPECT_EQ(sharing.num_edges(), 7u);
  // Through the command: the touching pair tessellates to two components, the sharing pair to one.
  test::TempDir d;
  for (const auto& [name, patches, components] :
       {std::tuple<std::string, std::vector<BezierPatch>, int>{"touch", {square(0, 0), square(1, 1)}, 2},
        std::tuple<std::string, std::vector<BezierPatch>, int>{"share", {square(0, 0), square(1, 0)}, 1}}) {
    write_bpt(patches, d.file(name + ".bpt"));
    auto r = test::run(TEXMAP_BINARY, "patch " + d.file(name + ".bpt") + " -o " + d.file(name + ".obj") + " --rate 3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = test::run(TEXMAP_BINARY, "info " + d.file(name + ".obj") + " --json -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"components\": " + std::to_string(components)), std::string::npos) << name << r.out.substr(0, 400);
    EXPECT_EQ(r.err.find("non-manifold"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace texmap
