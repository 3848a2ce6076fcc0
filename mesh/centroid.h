#pragma once

#include "mesh.h"

namespace texmap {

struct Centroid {
  Vec3d point{0, 0, 0};
  bool volume = false;  // true: the volume centroid of a closed mesh; false: the area centroid of the surface
};

// Volume centroid when every component is closed (and the enclosed volume is not zero), area centroid otherwise.
// Sums are taken relative to the bounding-box centre, so a mesh far from the origin keeps its precision.
Centroid mesh_centroid(const PolyMesh& om);

}  // namespace texmap
