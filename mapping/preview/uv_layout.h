// The UV layout as a picture: faces drawn over [0,1]^2 (v up), filled by their L2 stretch (a colour scale with a
// legend), flipped faces filled red, seam edges in cyan, other edges dark. Made for looking, not for measuring:
// the numbers are in the JSON reports.
#pragma once

#include "mapping/texture/image.h"
#include "mesh/mesh.h"

namespace texmap {

struct UVLayoutOptions {
  int size = 512;  // pixels of the [0,1]^2 square; a legend 150 pixels wide is added on the right
};

// Throws MeshError when the mesh has no UVs.
Image render_uv_layout(const Mesh& mesh, const UVLayoutOptions& opt = {});

// The colours the layout uses (for tests and the legend).
Vec3d stretch_colour(double l2_stretch);
extern const float kFlippedRGB[3];
extern const float kSeamRGB[3];

}  // namespace texmap
