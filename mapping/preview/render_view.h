// A software rasterizer for looking at a mesh: perspective camera framed on the bounding box, z-buffer, two-sided
// diffuse shading under a headlight, a checker (or a map through the texture filters) on the surface, and
// supersampling for anti-aliasing. Back faces are tinted red so inside-out faces show.
#pragma once

#include "mapping/texture/texture.h"
#include "mesh/mesh.h"

#include <vector>

namespace texmap {

struct RenderOptions {
  int width = 800, height = 400;  // the picture: the views side by side (two 400 x 400 by default)
  std::vector<Vec3d> views{{1, -1.3, 0.8}, {-1, 1.3, 0.8}};  // directions from the mesh's centre to each camera; side by side
  Vec3d up{0, 0, 1};             // the world's up, drawn upright (glTF scenes and many scans: +Y)
  int supersample = 3;           // samples per pixel along each axis
  int checker_cells = 8;         // checker squares per unit of u and of v
  const Texture* texture = nullptr;  // a map instead of the checker
  bool vertex_colors = false;    // draw the mesh's vertex colours (when it has them) instead of the checker or map
  bool mesh_normals = false;     // shade with the mesh's own normals (per corner or vertex, interpolated; e.g. bumped)
                                 // instead of each face's flat normal
  Filter filter = Filter::EWA;
  double fov_deg = 35;
};

// RGB image, row 0 at the bottom (the Image convention). Meshes without UVs (and without colours, when asked for) are
// drawn plain grey.
Image render_views(const Mesh& mesh, const RenderOptions& opt);

}  // namespace texmap
