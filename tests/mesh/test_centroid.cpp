// mesh_centroid against closed forms: the volume centroid of a closed mesh (a tetrahedron's is the mean of its four
// corners; a box's its centre), the area centroid once a face is missing, with quads, far from the origin, and with an
// isolated vertex (no faces, so no boundary: the mesh stays closed).
#include "mesh/centroid.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <array>

namespace texmap {
namespace {

PolyMesh tetrahedron(const std::array<Vec3d, 4>& p, bool drop_last_face) {
  PolyMesh om;
  std::array<PolyMesh::VertexHandle, 4> v;
  for (int i = 0; i < 4; ++i) v[i] = om.add_vertex(p[i]);
  // Outward for the corners below (p[3] above the triangle p0 p1 p2, which winds counter-clockwise seen from below).
  om.add_face(v[0], v[2], v[1]);
  om.add_face(v[0], v[1], v[3]);
  om.add_face(v[1], v[2], v[3]);
  if (!drop_last_face) om.add_face(v[2], v[0], v[3]);
  return om;
}

void expect_near(const Vec3d& a, const Vec3d& b, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << k;
}

TEST(Centroid, ClosedTetrahedronHasTheMeanOfItsCornersOpenOneItsAreaCentroid) {
  const Vec3d o(1000.25, -2000.5, 3000.75);  // far from the origin
  const std::array<Vec3d, 4> p = {o + Vec3d(0, 0, 0), o + Vec3d(3, 0, 0), o + Vec3d(0.5, 2, 0), o + Vec3d(1, 0.7, 4)};
  const Centroid closed = mesh_centroid(tetrahedron(p, false));
  EXPECT_TRUE(closed.volume);
  expect_near(closed.point, (p[0] + p[1] + p[2] + p[3]) / 4.0, 1e-9);

  // One face missing: the three faces left, each at its own centroid weighted by its area.
  const Centroid open = mesh_centroid(tetrahedron(p, true));
  EXPECT_FALSE(open.volume);
  const int faces[3][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}};
  Vec3d sum(0, 0, 0);
  double area = 0;
  for (const auto& f : faces) {
    const double a = 0.5 * cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]).norm();
    sum += a * (p[f[0]] + p[f[1]] + p[f[2]]) / 3.0, area += a;
  }
  expect_near(open.point, sum / area, 1e-9);
  // The two differ here by far more than the tolerance: the test tells one from the other.
  EXPECT_GT((open.point - closed.point).norm(), 0.1);
}

TEST(Centroid, QuadBoxClosedWithAnIsolatedVertexOpenWithoutItsTop) {
  const Vec3d c(-7.5, 12.25, 3.5);
  Mesh box = shapes::cube(0.5);
  for (auto v : box.om.vertices()) box.om.set_point(v, box.om.point(v) + c);
  box.om.add_vertex(c + Vec3d(40, -30, 20));  // no face: not a boundary
  const Centroid closed = mesh_centroid(box.om);
  EXPECT_TRUE(closed.volume);
  expect_near(closed.point, c, 1e-12);

  // Without its top (+z) face: five unit faces, the bottom at z = -1/2, the four sides centred at z = 0.
  PolyMesh open;
  for (auto v : box.om.vertices()) open.add_vertex(box.om.point(v));
  for (auto f : box.om.faces()) {
    std::vector<PolyMesh::VertexHandle> vs;
    Vec3d mid(0, 0, 0);
    for (auto v : box.om.fv_range(f)) vs.push_back(PolyMesh::VertexHandle(v.idx())), mid += box.om.point(v);
    if (mid[2] / static_cast<double>(vs.size()) > c[2] + 0.25) continue;  // the top face
    open.add_face(vs);
  }
  ASSERT_EQ(open.n_faces(), 5u);
  const Centroid o = mesh_centroid(open);
  EXPECT_FALSE(o.volume);
  expect_near(o.point, c + Vec3d(0, 0, -0.5 / 5), 1e-12);
}

}  // namespace
}  // namespace texmap
