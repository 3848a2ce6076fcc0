// O_u and O_v, the derivatives of position with respect to u and v (seed: "Bump Mapping"), from a mesh's positions
// and corner UVs: per face by least squares over its corners (exact for a planar face with affine UVs: the inverse
// of the face's UV Jacobian), and per corner as the angle-weighted mean over the faces around the corner's vertex
// that share its UV (so seams keep each side's own derivatives), projected into the corner normal's tangent plane.
#pragma once

#include "mesh/mesh.h"

#include <vector>

namespace texmap {

struct FaceDerivatives {
  std::vector<Vec3d> Ou, Ov;     // per face
  std::vector<char> valid;       // 0 for a face with no UV area (no O_u, O_v)
  size_t invalid = 0;
};

FaceDerivatives face_derivatives(const PolyMesh& om);

struct CornerFrame {
  Vec3d N{0, 0, 0};   // unit normal of the corner
  Vec3d Ou{0, 0, 0}, Ov{0, 0, 0};
  bool valid = false; // false: no face around it had UV area
};

// Per corner (indexed by halfedge). Normals: the mesh's corner or vertex normals when it has them, else
// angle-weighted vertex normals.
std::vector<CornerFrame> corner_frames(const Mesh& mesh, const FaceDerivatives& fd);

}  // namespace texmap
