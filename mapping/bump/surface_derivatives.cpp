#include "surface_derivatives.h"

#include "mesh/normals.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>

namespace texmap {

FaceDerivatives face_derivatives(const PolyMesh& om) {
  // Per face in parallel: each face writes only its own entries (and counts its own invalidity), so the result is
  // the serial loop's, bit for bit, on any number of threads.
  FaceDerivatives fd;
  const size_t nf = om.n_faces();
  fd.Ou.assign(nf, Vec3d(0, 0, 0));
  fd.Ov.assign(nf, Vec3d(0, 0, 0));
  fd.valid.assign(nf, 0);
  std::atomic<size_t> invalid{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 4096), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<Vec3d> P;
    std::vector<Vec2d> T;
    size_t local_invalid = 0;
    for (size_t fi = r.begin(); fi < r.end(); ++fi) {
      const OpenMesh::FaceHandle f(static_cast<int>(fi));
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
        ++local_invalid;
        continue;
      }
      fd.Ou[fi] = (c * ru - b * rv) / det;
      fd.Ov[fi] = (a * rv - b * ru) / det;
      fd.valid[fi] = 1;
    }
    invalid += local_invalid;
  });
  fd.invalid = invalid.load();
  return fd;
}

std::vector<CornerFrame> corner_frames(const Mesh& mesh, const FaceDerivatives& fd) {
  const PolyMesh& om = mesh.om;
  std::vector<Vec3d> vn;
  if (!mesh.attrs.corner_normals && !mesh.attrs.vertex_normals) vn = vertex_normals(om, NormalWeighting::Angle);
  std::vector<CornerFrame> out(om.n_halfedges());
  // Per vertex in parallel: a vertex writes the frames of its own incoming halfedges only (each halfedge points to
  // one vertex), so the frames are the serial loop's on any number of threads. Each corner's angle is computed once
  // per vertex and reused for every corner of the vertex that shares its UV (it was recomputed for each: valence^2
  // atan2 a vertex, a fifth of `texmap bump` on a 2M-triangle mesh); the sums run in the same order as before.
  struct Corner {
    OpenMesh::HalfedgeHandle h;
    Vec2d uv;
    int face;
    double angle;  // at the vertex (0 where the face has no O_u, O_v: not used)
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, om.n_vertices(), 1024), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<Corner> around;
    for (size_t vi = r.begin(); vi < r.end(); ++vi) {
      const OpenMesh::VertexHandle v(static_cast<int>(vi));
      // Corners of v (incoming halfedges with a face), with the angle at each.
      around.clear();
      for (auto g : om.vih_range(v)) {
        if (om.is_boundary(g)) continue;
        const int f = om.face_handle(g).idx();
        around.push_back({g, om.texcoord2D(g), f, fd.valid[f] ? corner_angle(om, g) : 0.0});
      }
      for (const Corner& c : around) {
        CornerFrame cf;
        Vec3d n = mesh.attrs.corner_normals ? om.normal(c.h) : mesh.attrs.vertex_normals ? om.normal(v) : vn[v.idx()];
        const double nl = n.norm();
        cf.N = nl > 0 ? n / nl : Vec3d(0, 0, 0);
        double wsum = 0;
        Vec3d ou(0, 0, 0), ovv(0, 0, 0);
        for (const Corner& g : around) {
          if (g.uv != c.uv) continue;  // only the faces on this side of a seam
          if (!fd.valid[g.face]) continue;
          ou += g.angle * fd.Ou[g.face], ovv += g.angle * fd.Ov[g.face];
          wsum += g.angle;
        }
        if (wsum > 0 && cf.N.sqrnorm() > 0) {
          ou /= wsum, ovv /= wsum;
          // Into the normal's tangent plane, so O_u x O_v points along N.
          cf.Ou = ou - dot(ou, cf.N) * cf.N;
          cf.Ov = ovv - dot(ovv, cf.N) * cf.N;
          cf.valid = cf.Ou.sqrnorm() > 0 && cf.Ov.sqrnorm() > 0;
        }
        out[c.h.idx()] = cf;
      }
    }
  });
  return out;
}

}  // namespace texmap
