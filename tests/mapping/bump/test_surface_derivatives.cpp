// O_u and O_v per face and per corner: the closed form of an affine parameterization (a grid of size sx x sy with
// UV = (x/sx, y/sy): O_u = (sx, 0, 0), O_v = (0, sy, 0) on every face and corner), faces with no UV area counted as
// made, and the parallel computation the same bit for bit on 1 and 8 threads (a sphere with a seam, some faces
// without UV area).
#include "mapping/bump/surface_derivatives.h"
#include "mapping/project/project_mesh.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

namespace texmap {
namespace {

bool same_bits(const Vec3d& a, const Vec3d& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

TEST(SurfaceDerivatives, AffineGridGivesItsScales) {
  const double sx = 3.0, sy = 0.5;
  const Mesh g = shapes::grid(40, 30, sx, sy);
  const FaceDerivatives fd = face_derivatives(g.om);
  EXPECT_EQ(fd.invalid, 0u);
  for (size_t f = 0; f < g.om.n_faces(); ++f) {
    ASSERT_TRUE(fd.valid[f]);
    EXPECT_LT((fd.Ou[f] - Vec3d(sx, 0, 0)).norm(), 1e-12 * sx) << f;
    EXPECT_LT((fd.Ov[f] - Vec3d(0, sy, 0)).norm(), 1e-12 * sx) << f;
  }
  const std::vector<CornerFrame> cf = corner_frames(g, fd);
  for (auto h : g.om.halfedges()) {
    if (g.om.is_boundary(h)) continue;
    const CornerFrame& c = cf[static_cast<size_t>(h.idx())];
    ASSERT_TRUE(c.valid);
    EXPECT_LT((c.N - Vec3d(0, 0, 1)).norm(), 1e-12);
    EXPECT_LT((c.Ou - Vec3d(sx, 0, 0)).norm(), 1e-12 * sx);
    EXPECT_LT((c.Ov - Vec3d(0, sy, 0)).norm(), 1e-12 * sx);
  }
}

TEST(SurfaceDerivatives, SameBitsOnAnyThreadCountAndDegenerateFacesCounted) {
  Mesh m = shapes::uv_sphere(256, 128, 2.0, Vec3d(10, -4, 3), true);  // 65k faces: many blocks
  ProjectOptions o;
  o.onto = "sphere";
  project_mesh(m, o);
  // Every 97th face gets all its corners' UVs equal: no UV area.
  size_t made = 0;
  for (size_t f = 0; f < m.om.n_faces(); f += 97, ++made) {
    const OpenMesh::FaceHandle fh(static_cast<int>(f));
    const Vec2d uv = m.om.texcoord2D(*m.om.fh_begin(fh));
    for (auto h : m.om.fh_range(fh)) m.om.set_texcoord2D(h, uv);
  }
  FaceDerivatives one;
  std::vector<CornerFrame> one_cf;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = face_derivatives(m.om);
    one_cf = corner_frames(m, one);
  }
  EXPECT_EQ(one.invalid, made);
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, 8);
  const FaceDerivatives many = face_derivatives(m.om);
  const std::vector<CornerFrame> many_cf = corner_frames(m, many);
  EXPECT_EQ(many.invalid, made);
  ASSERT_EQ(many.valid, one.valid);
  for (size_t f = 0; f < one.Ou.size(); ++f) ASSERT_TRUE(same_bits(one.Ou[f], many.Ou[f]) && same_bits(one.Ov[f], many.Ov[f])) << f;
  ASSERT_EQ(one_cf.size(), many_cf.size());
  size_t valid = 0;
  for (size_t h = 0; h < one_cf.size(); ++h) {
    ASSERT_EQ(one_cf[h].valid, many_cf[h].valid) << h;
    ASSERT_TRUE(same_bits(one_cf[h].N, many_cf[h].N) && same_bits(one_cf[h].Ou, many_cf[h].Ou) && same_bits(one_cf[h].Ov, many_cf[h].Ov)) << h;
    valid += one_cf[h].valid;
  }
  EXPECT_GT(valid, one_cf.size() / 3);  // most corners have a frame: the comparison above is not vacuous
}

}  // namespace
}  // namespace texmap
