#include "surface_derivatives.h"

#include "mesh/normals.h"

#include <cmath>

namespace texmap {

FaceDerivatives face_derivatives(const PolyMesh& om) {
  FaceDerivatives fd;
  const size_t nf = om.n_faces();
  fd.Ou.assign(nf, Vec3d(0, 0, 0));
  fd.Ov.assign(nf, Vec3d(0, 0, 0));
  fd.valid.assign(nf, 0);
  std::vector<Vec3d> P;
  std::vector<Vec2d> T;
  for (auto f : om.faces()) {
    P.clear(), T.clear();
    for (auto h : om.fh_range(f)) {
      P.push_back(om.point(om.to_vertex_handle(h)));
      T.push_back(om.texcoord2D(h));
    }
    // Least squares about the centroid: minimize sum |dP_i - Ou du_i - Ov dv_i|^2.
    Vec3d pc(0, 0, 0);
    Vec2d tc(0, 0);
    for (size_t i = 0; i < P.size(); ++i) pc += P[i], tc += T[i];
    pc /= static_cast<double>(P.size());
    tc /= static_cast<double>(T.size());
    double a = 0, b = 0, c = 0;
    Vec3d ru(0, 0, 0), rv(0, 0, 0);
    for (size_t i = 0; i < P.size(); ++i) {
      const Vec2d d = T[i] - tc;
      const Vec3d dp = P[i] - pc;
      a += d[0] * d[0], b += d[0] * d[1], c += d[1] * d[1];
      ru += d[0] * dp, rv += d[1] * dp;
    }
    const double det = a * c - b * b;
    // Zero UV area (or a degenerate UV polygon): relative to the UV extent, not an absolute threshold.
    if (!(std::abs(det) > 1e-24 * (a + c) * (a + c)) || !std::isfinite(det)) {
      ++fd.invalid;
      continue;
    }
    fd.Ou[f.idx()] = (c * ru - b * rv) / det;
    fd.Ov[f.idx()] = (a * rv - b * ru) / det;
    fd.valid[f.idx()] = 1;
  }
  return fd;
}

std::vector<CornerFrame> corner_frames(const Mesh& mesh, const FaceDerivatives& fd) {
  const PolyMesh& om = mesh.om;
  std::vector<Vec3d> vn;
  if (!mesh.attrs.corner_normals && !mesh.attrs.vertex_normals) vn = vertex_normals(om, NormalWeighting::Angle);
  std::vector<CornerFrame> out(om.n_halfedges());
  for (auto v : om.vertices()) {
    // Corners of v (incoming halfedges with a face), with the angle at each.
    for (auto h : om.vih_range(v)) {
      if (om.is_boundary(h)) continue;
      CornerFrame cf;
      Vec3d n = mesh.attrs.corner_normals ? om.normal(h) : mesh.attrs.vertex_normals ? om.normal(v) : vn[v.idx()];
      const double nl = n.norm();
      cf.N = nl > 0 ? n / nl : Vec3d(0, 0, 0);
      double wsum = 0;
      Vec3d ou(0, 0, 0), ovv(0, 0, 0);
      const Vec2d uv = om.texcoord2D(h);
      for (auto g : om.vih_range(v)) {
        if (om.is_boundary(g) || om.texcoord2D(g) != uv) continue;  // only the faces on this side of a seam
        const int f = om.face_handle(g).idx();
        if (!fd.valid[f]) continue;
        const Vec3d p = om.point(v);
        const Vec3d e0 = om.point(om.from_vertex_handle(g)) - p;
        const Vec3d e1 = om.point(om.to_vertex_handle(om.next_halfedge_handle(g))) - p;
        const double w = std::atan2(cross(e0, e1).norm(), dot(e0, e1));
        ou += w * fd.Ou[f], ovv += w * fd.Ov[f];
        wsum += w;
      }
      if (wsum > 0 && cf.N.sqrnorm() > 0) {
        ou /= wsum, ovv /= wsum;
        // Into the normal's tangent plane, so O_u x O_v points along N.
        cf.Ou = ou - dot(ou, cf.N) * cf.N;
        cf.Ov = ovv - dot(ovv, cf.N) * cf.N;
        cf.valid = cf.Ou.sqrnorm() > 0 && cf.Ov.sqrnorm() > 0;
      }
      out[h.idx()] = cf;
    }
  }
  return out;
}

}  // namespace texmap
