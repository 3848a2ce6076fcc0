// Per-corner tangents by MikkTSpace's construction (Mikkelsen 2008, the convention normal-map bakers and glTF use):
// each face's dP/du direction projected onto the plane of the corner's normal and normalized, summed with the angle
// the face makes at the vertex (its edges projected onto that plane) over the faces that share the corner's vertex,
// UV, normal and UV orientation, then normalized; the bitangent sign is the UV orientation of the face (+1 when its
// UV area is positive). Checked against npm's mikktspace by tests/bench/mikktspace_compare.sh.
#pragma once

#include "mapping/bump/surface_derivatives.h"

namespace texmap {

struct CornerTangent {
  Vec3d T{0, 0, 0};   // unit, perpendicular to the corner's normal
  double sign = 1;    // bitangent B = sign (N x T)
  bool valid = false;
};

// Per corner (indexed by halfedge), with the normals of `frames` (corner_frames).
std::vector<CornerTangent> corner_tangents(const Mesh& mesh, const FaceDerivatives& fd, const std::vector<CornerFrame>& frames);

}  // namespace texmap
