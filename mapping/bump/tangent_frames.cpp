#include "tangent_frames.h"

#include "mesh/numeric.h"

#include <algorithm>
#include <cmath>

namespace texmap {
namespace {

// The sign of a face's UV area (its orientation in UV): +1, -1, or 0 for none.
double uv_orientation(const PolyMesh& om, OpenMesh::FaceHandle f) {
  double a = 0;
  Vec2d first(0, 0), prev(0, 0);
  bool start = true;
  for (auto h : om.fh_range(f)) {
    const Vec2d t = om.texcoord2D(h);
    if (start) first = t, start = false;
    else a += prev[0] * t[1] - t[0] * prev[1];
    prev = t;
  }
  a += prev[0] * first[1] - first[0] * prev[1];
  return a > 0 ? 1.0 : a < 0 ? -1.0 : 0.0;
}

Vec3d project_unit(const Vec3d& v, const Vec3d& n) {
  const Vec3d p = v - dot(v, n) * n;
  const double l = p.norm();
  return l > 0 ? p / l : Vec3d(0, 0, 0);
}

}  // namespace

std::vector<CornerTangent> corner_tangents(const Mesh& mesh, const FaceDerivatives& fd, const std::vector<CornerFrame>& frames) {
  const PolyMesh& om = mesh.om;
  std::vector<double> orient(om.n_faces(), 0);
  for (auto f : om.faces()) orient[static_cast<size_t>(f.idx())] = uv_orientation(om, f);
  std::vector<CornerTangent> out(om.n_halfedges());
  for (auto v : om.vertices()) {
    const Vec3d p = om.point(v);
    for (auto h : om.vih_range(v)) {
      if (om.is_boundary(h)) continue;
      const CornerFrame& cf = frames[static_cast<size_t>(h.idx())];
      const int f = om.face_handle(h).idx();
      CornerTangent ct;
      ct.sign = orient[static_cast<size_t>(f)] < 0 ? -1.0 : 1.0;
      const Vec3d& n = cf.N;
      if (!(n.sqrnorm() > 0)) {
        out[static_cast<size_t>(h.idx())] = ct;
        continue;
      }
      const Vec2d uv = om.texcoord2D(h);
      Vec3d sum(0, 0, 0);
      for (auto g : om.vih_range(v)) {
        if (om.is_boundary(g) || om.texcoord2D(g) != uv) continue;
        const int fg = om.face_handle(g).idx();
        if (!fd.valid[static_cast<size_t>(fg)] || orient[static_cast<size_t>(fg)] != orient[static_cast<size_t>(f)]) continue;
        if (frames[static_cast<size_t>(g.idx())].N != n) continue;  // another normal: another tangent space
        const Vec3d t = project_unit(fd.Ou[static_cast<size_t>(fg)], n);
        const Vec3d e0 = project_unit(om.point(om.from_vertex_handle(g)) - p, n);
        const Vec3d e1 = project_unit(om.point(om.to_vertex_handle(om.next_halfedge_handle(g))) - p, n);
        const double angle = angle_between(e0, e1);  // (0 for a degenerate corner: no weight)
        sum += angle * t;
      }
      const double l = sum.norm();
      if (l > 0) ct.T = sum / l, ct.valid = true;
      out[static_cast<size_t>(h.idx())] = ct;
    }
  }
  return out;
}

}  // namespace texmap
