#pragma once

#include "mesh.h"

#include <cstdint>

namespace texmap {

struct Centroid {
  Vec3d point{0, 0, 0};
  bool volume = false;  // true: the volume centroid of a closed mesh; false: the area centroid of the surface
};

// Volume centroid when every component is closed (and the enclosed volume is not zero), area centroid otherwise.
// Sums are taken relative to the bounding-box centre, so a mesh far from the origin keeps its precision.
Centroid mesh_centroid(const PolyMesh& om);

// The same, bit for bit, from the mesh's faces as flat corner lists (face f: corners offs[f] .. offs[f + 1] - 1,
// in the order its halfedge loop visits them from halfedge_handle(f), corner k at vertex cv[k]) and the mesh's
// halfedge count (closed: the faces' corners are all its halfedges). What a projection reads: its flat copy of the
// faces is 4x less memory to walk than the halfedges (2M triangles: 15 -> 6 ms).
Centroid faces_centroid(const Vec3d* points, size_t nv, const uint32_t* offs, size_t nf, const int* cv, size_t n_halfedges);

}  // namespace texmap
