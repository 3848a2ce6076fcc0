// Hypertexture: amplitude 0 gives back the base sphere within the distance criterion; with noise the surface is
// closed and free of self-intersections; a base of two separate spheres gives two components.
#include "mapping/hypertexture/hypertexture.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace texmap {
namespace {

TEST(Hypertexture, AmplitudeZeroIsTheBaseSphere) {
  HyperOptions o;
  o.amplitude = 0;
  o.radius = 1;
  o.size = 0.1;
  o.distance = 0.005;
  HyperReport r;
  const Mesh m = hypertexture(o, r);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.self_intersecting);
  EXPECT_EQ(r.components, 1u);
  double worst_v = 0, worst_c = 0;
  for (auto v : m.om.vertices()) worst_v = std::max(worst_v, std::abs(m.om.point(v).norm() - 1));
  for (auto f : m.om.faces()) {
    Vec3d c(0, 0, 0);
    for (auto v : m.om.fv_range(f)) c += m.om.point(v);
    worst_c = std::max(worst_c, std::abs((c / 3).norm() - 1));
  }
  EXPECT_LT(worst_v, 1e-4);                 // vertices on the zero set (bisection to 1e-6 of the bounding radius)
  EXPECT_LT(worst_c, o.distance * 1.5);     // facets within the distance criterion (centroid as the test point)
}

TEST(Hypertexture, NoisySurfaceIsClosedAndSimple) {
  HyperOptions o;
  o.amplitude = 0.4;
  o.size = 0.08;
  o.distance = 0.01;
  o.seed = 9;
  HyperReport r;
  const Mesh m = hypertexture(o, r);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.self_intersecting);
  EXPECT_GT(r.faces, 1000u);
  // The noise moved the surface: not all vertices at radius 1.
  double spread = 0;
  for (auto v : m.om.vertices()) spread = std::max(spread, std::abs(m.om.point(v).norm() - 1));
  EXPECT_GT(spread, 0.02);
}

TEST(Hypertexture, TwoSeparateSpheresGiveTwoComponents) {
  Mesh a = shapes::uv_sphere(24, 12, 0.5, Vec3d(-1.2, 0, 0), true);
  const Mesh b = shapes::uv_sphere(24, 12, 0.5, Vec3d(1.2, 0, 0), true);
  std::vector<OpenMesh::VertexHandle> map;
  for (auto v : b.om.vertices()) map.push_back(a.om.add_vertex(b.om.point(v)));
  for (auto f : b.om.faces()) {
    std::vector<OpenMesh::VertexHandle> fv;
    for (auto v : b.om.fv_range(f)) fv.push_back(map[v.idx()]);
    a.om.add_face(fv);
  }
  HyperOptions o;
  o.base = HyperBase::Mesh;
  o.mesh = std::make_shared<const Mesh>(a);
  o.amplitude = 0.2;
  o.soft = 0.1;
  o.size = 0.08;
  o.distance = 0.01;
  HyperReport r;
  hypertexture(o, r);
  EXPECT_EQ(r.components, 2u);
  EXPECT_TRUE(r.closed);
}

}  // namespace
}  // namespace texmap
