// The bulk halfedge builder against OpenMesh's own add_face, face by face: the same connectivity, element by
// element, on closed and open meshes, polygons, shuffled faces and rotated corner lists; refused exactly where the
// faces are not an oriented 2-manifold.
#include "mesh/bulk_connectivity.h"

#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <random>

namespace texmap {
namespace {

struct Faces {
  size_t nv = 0;
  BulkVector<int32_t> cv;
  std::vector<uint32_t> offs{0};
  void add(std::initializer_list<int64_t> f) {
    cv.insert(cv.end(), f.begin(), f.end());
    offs.push_back(static_cast<uint32_t>(cv.size()));
  }
};

Faces faces_of(const PolyMesh& om) {
  Faces F;
  F.nv = om.n_vertices();
  for (auto f : om.faces()) {
    for (auto v : om.fv_range(f)) F.cv.push_back(v.idx());
    F.offs.push_back(static_cast<uint32_t>(F.cv.size()));
  }
  return F;
}

// Faces in a shuffled order, each corner list started at a random corner; with probability `drop` a face is left out.
Faces shuffled(const Faces& in, std::mt19937& rng, double drop) {
  std::vector<size_t> order(in.offs.size() - 1);
  for (size_t f = 0; f < order.size(); ++f) order[f] = f;
  std::shuffle(order.begin(), order.end(), rng);
  std::uniform_real_distribution<double> u(0, 1);
  Faces out;
  out.nv = in.nv;
  for (size_t f : order) {
    if (u(rng) < drop) continue;
    const uint32_t b = in.offs[f], n = in.offs[f + 1] - b;
    const uint32_t r = static_cast<uint32_t>(rng() % n);
    for (uint32_t i = 0; i < n; ++i) out.cv.push_back(in.cv[b + (r + i) % n]);
    out.offs.push_back(static_cast<uint32_t>(out.cv.size()));
  }
  return out;
}

// OpenMesh face by face; false when add_face refused a face.
bool one_by_one(const Faces& F, PolyMesh& om) {
  for (size_t v = 0; v < F.nv; ++v) om.add_vertex(Vec3d(0, 0, 0));
  std::vector<OpenMesh::VertexHandle> vh;
  for (size_t f = 0; f + 1 < F.offs.size(); ++f) {
    vh.clear();
    for (uint32_t k = F.offs[f]; k < F.offs[f + 1]; ++k) vh.emplace_back(static_cast<int>(F.cv[k]));
    if (!om.add_face(vh).is_valid()) return false;
  }
  return true;
}

bool manifold(const PolyMesh& om) {
  for (auto v : om.vertices())
    if (!om.is_manifold(v)) return false;
  return true;
}

// Every element's links, compared; the corner halfedges point to the corners' vertices in their faces.
void expect_same(const PolyMesh& a, const PolyMesh& b, const Faces& F, const BulkVector<int>& corner_he) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_edges(), b.n_edges());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  size_t differ = 0;
  for (auto h : a.halfedges()) {
    const OpenMesh::HalfedgeHandle hb(h.idx());
    differ += a.to_vertex_handle(h) != b.to_vertex_handle(hb) || a.next_halfedge_handle(h) != b.next_halfedge_handle(hb) ||
              a.prev_halfedge_handle(h) != b.prev_halfedge_handle(hb) || a.face_handle(h) != b.face_handle(hb);
  }
  for (auto v : a.vertices()) differ += a.halfedge_handle(v) != b.halfedge_handle(OpenMesh::VertexHandle(v.idx()));
  for (auto f : a.faces()) differ += a.halfedge_handle(f) != b.halfedge_handle(OpenMesh::FaceHandle(f.idx()));
  EXPECT_EQ(differ, 0u);
  ASSERT_EQ(corner_he.size(), F.cv.size());
  for (size_t f = 0; f + 1 < F.offs.size(); ++f)
    for (uint32_t k = F.offs[f]; k < F.offs[f + 1]; ++k) {
      const OpenMesh::HalfedgeHandle h(corner_he[k]);
      ASSERT_EQ(b.to_vertex_handle(h).idx(), F.cv[k]);
      ASSERT_EQ(b.face_handle(h).idx(), static_cast<int>(f));
    }
}

// Returns whether the bulk builder accepted the faces; checks it against add_face either way.
bool check(const Faces& F) {
  PolyMesh ref, bulk;
  const bool ref_ok = one_by_one(F, ref);
  BulkVector<int> corner_he;
  const bool ok = build_connectivity(bulk, F.nv, F.cv, F.offs, corner_he);
  if (!ok) {
    EXPECT_EQ(bulk.n_vertices(), 0u);  // left as it was (the caller then builds face by face)
    EXPECT_EQ(bulk.n_edges(), 0u);
    EXPECT_EQ(bulk.n_faces(), 0u);
    EXPECT_TRUE(!ref_ok || !manifold(ref)) << "refused a manifold mesh add_face builds";
    return false;
  }
  EXPECT_TRUE(ref_ok);
  EXPECT_TRUE(manifold(ref));
  expect_same(ref, bulk, F, corner_he);
  return true;
}

TEST(BulkConnectivity, SameAsAddFace) {
  std::mt19937 rng(7);
  const Mesh shapes_list[] = {shapes::uv_sphere(24, 12), shapes::uv_sphere(9, 5, 1.0, Vec3d(0, 0, 0), true),
                              shapes::cube(), shapes::torus(12, 8), shapes::cylinder(10, 4), shapes::grid(9, 7)};
  for (const Mesh& m : shapes_list) {
    const Faces F = faces_of(m.om);
    EXPECT_TRUE(check(F));  // in the shape's own order
    int accepted = 0, refused = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const Faces s = shuffled(F, rng, trial < 10 ? 0.0 : 0.15);
      if (check(s)) ++accepted;
      else ++refused;
      if (trial < 10) {
        EXPECT_EQ(refused, 0) << "a whole shape, shuffled, is a manifold";
      }
    }
    EXPECT_GE(accepted, 10);
  }
}

// Large enough that the parallel edge numbering splits into blocks of 16384 corners (the shapes above fit in one).
TEST(BulkConnectivity, SameAsAddFaceWhenLarge) {
  std::mt19937 rng(11);
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, 4);  // blocks on four threads even on two cores
  const Mesh shapes_list[] = {shapes::uv_sphere(200, 120), shapes::grid(150, 130), shapes::torus(200, 90)};
  for (const Mesh& m : shapes_list) {
    const Faces F = faces_of(m.om);
    ASSERT_GT(F.cv.size(), 4u * 16384);
    EXPECT_TRUE(check(F));
    EXPECT_TRUE(check(shuffled(F, rng, 0.0)));
    check(shuffled(F, rng, 0.15));  // (15% of the faces dropped: holes, and vertices of two fans refused)
  }
}

TEST(BulkConnectivity, IsolatedVerticesStayIsolated) {
  Faces F;
  F.nv = 6;
  F.add({0, 1, 2});
  F.add({2, 1, 4});  // vertex 3 and 5 unused
  EXPECT_TRUE(check(F));
}

TEST(BulkConnectivity, RefusesWhatIsNotAManifold) {
  Faces bowtie;  // two triangles meeting at one vertex
  bowtie.nv = 5;
  bowtie.add({0, 1, 2});
  bowtie.add({0, 3, 4});
  EXPECT_FALSE(check(bowtie));
  Faces fin;  // three triangles on one edge
  fin.nv = 5;
  fin.add({0, 1, 2});
  fin.add({1, 0, 3});
  fin.add({0, 1, 4});
  EXPECT_FALSE(check(fin));
  Faces flipped;  // a neighbour wound the other way: the shared edge twice in one direction
  flipped.nv = 4;
  flipped.add({0, 1, 2});
  flipped.add({0, 1, 3});
  EXPECT_FALSE(check(flipped));
  Faces cones;  // two closed fans (double pyramid tips) sharing their apex 0
  cones.nv = 7;
  for (int c = 0; c < 2; ++c) {
    const int64_t b = 1 + 3 * c;
    cones.add({0, b, b + 1});
    cones.add({0, b + 1, b + 2});
    cones.add({0, b + 2, b});
    cones.add({b, b + 2, b + 1});
  }
  EXPECT_FALSE(check(cones));
}

// Points handed to the builder become the mesh's, their memory moved in (no copy); refused faces give them back as
// they were, and so does a count that is not the vertices'.
TEST(BulkConnectivity, MovesThePointsInOrGivesThemBack) {
  const Mesh sphere = shapes::uv_sphere(24, 12);
  const Faces F = faces_of(sphere.om);
  auto points_with_room = [&] {
    std::vector<Vec3d> p;
    p.reserve(F.nv + kRoomVertices);
    for (auto v : sphere.om.vertices()) p.push_back(sphere.om.point(v));
    return p;
  };
  {
    std::vector<Vec3d> p = points_with_room();
    const Vec3d* const memory = p.data();
    PolyMesh om, plain;
    BulkVector<int> he, plain_he;
    ASSERT_TRUE(build_connectivity(om, F.nv, F.cv, F.offs, he, &p));
    ASSERT_TRUE(build_connectivity(plain, F.nv, F.cv, F.offs, plain_he));
    EXPECT_TRUE(p.empty());
    EXPECT_EQ(om.points(), memory);
    ASSERT_EQ(om.n_vertices(), sphere.om.n_vertices());
    for (auto v : om.vertices()) EXPECT_EQ(om.point(v), sphere.om.point(v));
    EXPECT_EQ(he, plain_he);  // the same connectivity as without them
    EXPECT_GE(om.property(om.points_pph()).data_vector().capacity(), F.nv + kRoomVertices);  // room kept
  }
  Faces flipped = F;  // one face wound the other way: refused
  std::reverse(flipped.cv.begin() + flipped.offs[3], flipped.cv.begin() + flipped.offs[4]);
  for (const Faces* faces : {static_cast<const Faces*>(&flipped), &F}) {
    std::vector<Vec3d> p = points_with_room();
    const std::vector<Vec3d> before = p;
    const Vec3d* const memory = p.data();
    if (faces == &F) p.pop_back();  // one short of the vertices
    PolyMesh om;
    BulkVector<int> he;
    EXPECT_FALSE(build_connectivity(om, faces->nv, faces->cv, faces->offs, he, &p));
    EXPECT_EQ(om.n_vertices(), 0u);
    EXPECT_EQ(p.data(), memory);
    ASSERT_EQ(p.size(), faces == &F ? F.nv - 1 : F.nv);
    for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], before[i]);
  }
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// lean_polymesh (mesh.h): no Mesh carries OpenMesh's item-data properties, found the way OpenMesh names them, nor does
// a copy of one or a mesh read from a file; its points still work, and a mesh grown after the removal keeps every
// other property the size of its elements (OpenMesh's resize skips the emptied slots).
template <class M>
int item_data_properties(const M& om) {
  OpenMesh::VPropHandleT<PolyMesh::VertexData> v;
  OpenMesh::HPropHandleT<PolyMesh::HalfedgeData> h;
  OpenMesh::EPropHandleT<PolyMesh::EdgeData> e;
  OpenMesh::FPropHandleT<PolyMesh::FaceData> f;
  return om.get_property_handle(v, "<vprop>") + om.get_property_handle(h, "<hprop>") + om.get_property_handle(e, "<eprop>") +
         om.get_property_handle(f, "<fprop>");
}

TEST(LeanPolyMesh, NoItemDataInAMeshItsCopiesOrAReadMeshGrowing) {
  EXPECT_EQ(item_data_properties(PolyMesh()), 4);  // (what OpenMesh adds: the oracle finds them)
  Mesh m;
  EXPECT_EQ(item_data_properties(m.om), 0);
  Mesh sphere = shapes::uv_sphere(24, 12, 1.0, Vec3d(1, 2, 3), true);
  EXPECT_EQ(item_data_properties(sphere.om), 0);
  test::TempDir d;
  write_mesh(sphere, d.file("s.obj"));
  Warnings w;
  const Mesh read = read_mesh(d.file("s.obj"), w);
  EXPECT_EQ(item_data_properties(read.om), 0);
  EXPECT_EQ(read.om.n_faces(), sphere.om.n_faces());
  Mesh copy = sphere;
  EXPECT_EQ(item_data_properties(copy.om), 0);
  copy.om.request_halfedge_texcoords2D();
  const auto v = copy.om.add_vertex(Vec3d(5, 5, 5));
  const auto a = copy.om.add_vertex(Vec3d(6, 5, 5)), b = copy.om.add_vertex(Vec3d(5, 6, 5));
  ASSERT_TRUE(copy.om.add_face(v, a, b).is_valid());
  EXPECT_EQ(copy.om.property(copy.om.halfedge_texcoords2D_pph()).n_elements(), copy.om.n_halfedges());
  EXPECT_EQ(copy.om.point(b), Vec3d(5, 6, 5));
  EXPECT_EQ(copy.om.n_faces(), sphere.om.n_faces() + 1);
}

}  // namespace
}  // namespace texmap
