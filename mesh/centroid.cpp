#include "centroid.h"

#include <cmath>
#include <limits>

namespace texmap {

Centroid mesh_centroid(const PolyMesh& om) {
  Centroid c;
  if (om.n_vertices() == 0) return c;
  Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (auto v : om.vertices()) lo.minimize(om.point(v)), hi.maximize(om.point(v));
  const Vec3d o = 0.5 * (lo + hi);
  bool closed = om.n_faces() > 0;
  for (auto h : om.halfedges())
    if (om.is_boundary(h)) {
      closed = false;
      break;
    }
  // Fan triangles of each face, relative to o.
  double vol6 = 0, area2 = 0;
  Vec3d vsum(0, 0, 0), asum(0, 0, 0);
  for (auto f : om.faces()) {
    auto h0 = om.halfedge_handle(f);
    const Vec3d a = om.point(om.to_vertex_handle(h0)) - o;
    auto h = om.next_halfedge_handle(h0);
    Vec3d b = om.point(om.to_vertex_handle(h)) - o;
    for (h = om.next_halfedge_handle(h); h != h0; h = om.next_halfedge_handle(h)) {
      const Vec3d cpt = om.point(om.to_vertex_handle(h)) - o;
      const double v6 = dot(a, cross(b, cpt));  // six times the signed volume of tetrahedron (o, a, b, c)
      vol6 += v6;
      vsum += v6 * (a + b + cpt);                 // centroid of the tetrahedron is (a + b + c) / 4 (o = 0)
      const double ar2 = cross(b - a, cpt - a).norm();
      area2 += ar2;
      asum += ar2 * (a + b + cpt);                // centroid of the triangle is (a + b + c) / 3
      b = cpt;
    }
  }
  const double size = (hi - lo).norm();
  if (closed && std::abs(vol6) > 1e-12 * size * size * size) {
    c.point = o + vsum / (4 * vol6);
    c.volume = true;
  } else if (area2 > 0) {
    c.point = o + asum / (3 * area2);
  } else {
    Vec3d s(0, 0, 0);
    for (auto v : om.vertices()) s += om.point(v) - o;
    c.point = o + s / static_cast<double>(om.n_vertices());
  }
  return c;
}

}  // namespace texmap
