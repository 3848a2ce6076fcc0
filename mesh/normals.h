// Vertex normals computed from the geometry, and the face normal of a polygon.
#pragma once

#include "mesh.h"

#include <vector>

namespace texmap {

enum class NormalWeighting { Angle, Area, Face };

// Newell's normal of face f: its direction is the face's orientation, its length twice the (projected) area.
// Zero for a face with no area.
Vec3d newell_normal(const PolyMesh& om, OpenMesh::FaceHandle f);

// Unit vertex normals: each face's unit normal weighted by the corner angle (Thürmer & Wüthrich 1998), by the face
// area, or (Face) unit face normals averaged unweighted. A vertex whose weights cancel or sum to zero gets (0,0,0).
std::vector<Vec3d> vertex_normals(const PolyMesh& om, NormalWeighting w);

}  // namespace texmap
