#include "normals.h"

#include "bulk_vector.h"
#include "parallel_each.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace texmap {

Vec3d newell_normal(const PolyMesh& om, OpenMesh::FaceHandle f) {
  FanNormal n;
  for (auto v : om.fv_range(f)) n.add(om.point(v));
  return n.normal();
}

std::vector<Vec3d> vertex_normals(const PolyMesh& om, NormalWeighting w) {
  // In parallel, with the serial definition's bits: each face's Newell normal first (per face), then each vertex
  // sums its corners' terms in increasing face order, the order a serial loop over the faces adds them in (a vertex
  // is a corner of a face at most once: build_mesh gives a repeated corner a copy of its vertex). The serial loop was
  // a quarter of a 2M-triangle `project --via normal` (6M atan2 on one thread).
  const size_t nf = om.n_faces(), nv = om.n_vertices();
  BulkVector<Vec3d> fn(nf);
  parallel_each(nf, [&](size_t f) { fn[f] = newell_normal(om, OpenMesh::FaceHandle(static_cast<int>(f))); });
  std::vector<Vec3d> vn(nv);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nv, 4096), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<std::pair<int, OpenMesh::HalfedgeHandle>> corners;  // (face, the halfedge pointing to the vertex)
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const OpenMesh::VertexHandle v(static_cast<int>(i));
      corners.clear();
      for (auto h : om.vih_range(v))
        if (om.face_handle(h).is_valid()) corners.emplace_back(om.face_handle(h).idx(), h);
      std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      Vec3d sum(0, 0, 0);
      for (const auto& [f, h] : corners) {
        const Vec3d& n = fn[static_cast<size_t>(f)];
        const double len = n.norm();
        if (!(len > 0)) continue;
        const Vec3d unit = n / len;
        double weight = 1;
        if (w == NormalWeighting::Area) {
          weight = 0.5 * len / om.valence(OpenMesh::FaceHandle(f));
        } else if (w == NormalWeighting::Angle) {
          weight = corner_angle(om, h);
        }
        sum += weight * unit;
      }
      const double len = sum.norm();
      vn[i] = len > 0 ? sum / len : Vec3d(0, 0, 0);
    }
  });
  return vn;
}

}  // namespace texmap
