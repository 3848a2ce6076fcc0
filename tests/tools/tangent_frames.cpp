// texmap_tangent_frames [plane]: texmap's per-corner tangent frames, for the MikkTSpace comparison.
#include "mapping/bump/surface_derivatives.h"
#include "mapping/bump/tangent_frames.h"
#include "mapping/project/project_mesh.h"
#include "tests/support/shapes.h"
#include <cstdio>
using namespace texmap;
// Prints, per corner of the fan triangles of a 16 x 8 lat-long sphere with sphere UVs (or, with an argument, a plane
// strip whose right half is laid out mirrored): position, normal, UV, texmap's tangent (unit O_u of the corner frame)
// and bitangent sign, one line each; tests/bench/mikktspace_compare.sh compares them with npm's mikktspace.
int main(int argc, char** argv) {
  Mesh m = shapes::uv_sphere(16, 8, 1.0, Vec3d(0, 0, 0), true);
  ProjectOptions o; o.onto = "sphere"; o.center = Vec3d(0,0,0); project_mesh(m, o);
  if (argc > 1) {  // a plane with a mirrored half
    m = shapes::grid(4, 2, 2.0, 1.0);
    for (auto f : m.om.faces()) { bool right = true; for (auto h : m.om.fh_range(f)) right &= m.om.point(m.om.to_vertex_handle(h))[0] >= 1 - 1e-12;
      for (auto h : m.om.fh_range(f)) { Vec3d p = m.om.point(m.om.to_vertex_handle(h)); m.om.set_texcoord2D(h, Vec2d(right ? 1 - (p[0]-1)/2 : p[0]/2, p[1])); } }
  }
  const FaceDerivatives fd = face_derivatives(m.om);
  const auto frames = corner_frames(m, fd);
  const auto tangents = corner_tangents(m, fd, frames);
  // Unwelded fan triangles: position normal uv ourT sign per corner.
  for (auto f : m.om.faces()) {
    std::vector<OpenMesh::HalfedgeHandle> hs; for (auto h : m.om.fh_range(f)) hs.push_back(h);
    for (size_t k = 1; k + 1 < hs.size(); ++k) {
      OpenMesh::HalfedgeHandle hh[3] = {hs[0], hs[k], hs[k+1]};
      const double sign = tangents[hh[0].idx()].sign;
      for (int i = 0; i < 3; ++i) {
        const auto& cf = frames[hh[i].idx()];
        Vec3d p = m.om.point(m.om.to_vertex_handle(hh[i])); Vec2d uv = m.om.texcoord2D(hh[i]); Vec3d T = tangents[hh[i].idx()].T;
        // T made perpendicular to N as the decoder effectively uses it
        printf("%.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %g\n", p[0],p[1],p[2], cf.N[0],cf.N[1],cf.N[2], uv[0],uv[1], T[0],T[1],T[2], sign);
      }
    }
  }
}
