// Vertex normals: closed forms (a cube's corners, a flat sheet, a pyramid's apex) for every weighting, and the
// parallel computation held bit for bit to the serial definition (faces in index order, each corner's term added to
// its vertex) on an irregular, off-centre sheet of mixed triangles and quads, on 1, 2 and 8 threads.
#include "mesh/normals.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace texmap {
namespace {

// The serial definition, as vertex_normals computed it before it ran in parallel.
std::vector<Vec3d> serial_vertex_normals(const PolyMesh& om, NormalWeighting w) {
  std::vector<Vec3d> vn(om.n_vertices(), Vec3d(0, 0, 0));
  for (auto f : om.faces()) {
    const Vec3d fn = newell_normal(om, f);
    const double len = fn.norm();
    if (!(len > 0)) continue;
    const Vec3d unit = fn / len;
    for (auto h : om.fh_range(f)) {
      const auto v = om.to_vertex_handle(h);
      double weight = 1;
      if (w == NormalWeighting::Area) {
        weight = 0.5 * len / om.valence(f);
      } else if (w == NormalWeighting::Angle) {
        const Vec3d p = om.point(v);
        const Vec3d e0 = om.point(om.from_vertex_handle(h)) - p;
        const Vec3d e1 = om.point(om.to_vertex_handle(om.next_halfedge_handle(h))) - p;
        weight = std::atan2(cross(e0, e1).norm(), dot(e0, e1));
      }
      vn[v.idx()] += weight * unit;
    }
  }
  for (auto& n : vn) {
    const double len = n.norm();
    n = len > 0 ? n / len : Vec3d(0, 0, 0);
  }
  return vn;
}

// A bumpy sheet far from the origin: quads, and every third cell split into two triangles; face order shuffled so
// that faces around a vertex are not added in circulation order.
PolyMesh irregular_sheet(int nx, int ny, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  PolyMesh om;
  std::vector<OpenMesh::VertexHandle> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      v.push_back(om.add_vertex(Vec3d(1e4 + i + jitter(rng), -3e3 + j + jitter(rng), 0.4 * std::sin(0.7 * i) * std::cos(0.5 * j))));
  auto at = [&](int i, int j) { return v[static_cast<size_t>(j * (nx + 1) + i)]; };
  std::vector<std::vector<OpenMesh::VertexHandle>> faces;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if ((i + j) % 3 == 0) {
        faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      } else {
        faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  std::shuffle(faces.begin(), faces.end(), rng);
  for (const auto& f : faces) EXPECT_TRUE(om.add_face(f).is_valid());
  return om;
}

bool same_bits(const Vec3d& a, const Vec3d& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

TEST(VertexNormals, ParallelEqualsTheSerialDefinitionBitForBit) {
  const PolyMesh om = irregular_sheet(150, 120, 4);  // 18k vertices: several blocks of the parallel loop
  for (NormalWeighting w : {NormalWeighting::Angle, NormalWeighting::Area, NormalWeighting::Face}) {
    const std::vector<Vec3d> ref = serial_vertex_normals(om, w);
    for (int threads : {1, 2, 8}) {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
      const std::vector<Vec3d> got = vertex_normals(om, w);
      ASSERT_EQ(got.size(), ref.size());
      for (size_t i = 0; i < ref.size(); ++i)
        ASSERT_TRUE(same_bits(got[i], ref[i])) << "vertex " << i << " weighting " << static_cast<int>(w) << " threads " << threads;
    }
  }
}

TEST(VertexNormals, ClosedForms) {
  // A unit cube of quads: every corner meets three faces at right angles (equal areas), so every weighting gives the
  // corner's diagonal direction.
  PolyMesh cube;
  std::vector<OpenMesh::VertexHandle> v;
  for (int k = 0; k < 8; ++k) v.push_back(cube.add_vertex(Vec3d(k & 1, (k >> 1) & 1, (k >> 2) & 1) + Vec3d(5, -7, 11)));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) ASSERT_TRUE(cube.add_face({v[q[0]], v[q[1]], v[q[2]], v[q[3]]}).is_valid());
  for (NormalWeighting w : {NormalWeighting::Angle, NormalWeighting::Area, NormalWeighting::Face}) {
    const std::vector<Vec3d> n = vertex_normals(cube, w);
    for (int k = 0; k < 8; ++k) {
      const Vec3d expect = Vec3d((k & 1) ? 1 : -1, ((k >> 1) & 1) ? 1 : -1, ((k >> 2) & 1) ? 1 : -1) / std::sqrt(3.0);
      EXPECT_LT((n[k] - expect).norm(), 1e-15) << k;
    }
  }
  // A square pyramid of height h over [-1,1]^2, sides only: the apex meets four congruent faces, so its normal is the
  // axis; a base corner meets two side faces with normals (0, -h, 1)/sqrt(1+h^2) and (h, 0, 1)/sqrt(1+h^2) at equal
  // angles: their bisector.
  const double h = 0.75;
  PolyMesh pyr;
  const auto apex = pyr.add_vertex(Vec3d(0, 0, h));
  const auto b0 = pyr.add_vertex(Vec3d(-1, -1, 0)), b1 = pyr.add_vertex(Vec3d(1, -1, 0)), b2 = pyr.add_vertex(Vec3d(1, 1, 0)),
             b3 = pyr.add_vertex(Vec3d(-1, 1, 0));
  ASSERT_TRUE(pyr.add_face(b0, b1, apex).is_valid());
  ASSERT_TRUE(pyr.add_face(b1, b2, apex).is_valid());
  ASSERT_TRUE(pyr.add_face(b2, b3, apex).is_valid());
  ASSERT_TRUE(pyr.add_face(b3, b0, apex).is_valid());
  for (NormalWeighting w : {NormalWeighting::Angle, NormalWeighting::Area, NormalWeighting::Face}) {
    const std::vector<Vec3d> n = vertex_normals(pyr, w);
    EXPECT_LT((n[apex.idx()] - Vec3d(0, 0, 1)).norm(), 1e-15);
    const Vec3d expect = (Vec3d(0, -h, 1) + Vec3d(h, 0, 1)).normalized();
    EXPECT_LT((n[b1.idx()] - expect).norm(), 1e-15);
  }
  // A flat sheet (z = 0 after the bumps are removed): every vertex gets +z.
  PolyMesh flat = irregular_sheet(20, 15, 7);
  for (auto vh : flat.vertices()) {
    Vec3d p = flat.point(vh);
    p[2] = 0;
    flat.set_point(vh, p);
  }
  for (const Vec3d& n : vertex_normals(flat, NormalWeighting::Angle)) EXPECT_LT((n - Vec3d(0, 0, 1)).norm(), 1e-12);
}

}  // namespace
}  // namespace texmap
