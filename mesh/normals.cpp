#include "normals.h"

#include <algorithm>
#include <cmath>

namespace texmap {

Vec3d newell_normal(const PolyMesh& om, OpenMesh::FaceHandle f) {
  FanNormal n;
  for (auto v : om.fv_range(f)) n.add(om.point(v));
  return n.normal();
}

std::vector<Vec3d> vertex_normals(const PolyMesh& om, NormalWeighting w) {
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
        // atan2(|e0 x e1|, e0.e1) is accurate for small and obtuse angles alike.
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

}  // namespace texmap
