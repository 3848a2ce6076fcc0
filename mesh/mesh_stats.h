// What `texmap info` reports about a mesh: counts, extent, topology and, where UVs exist, their basic health.
#pragma once

#include "mesh.h"

#include <map>

namespace texmap {

struct MeshStats {
  size_t vertices = 0, faces = 0, edges = 0, corners = 0;
  std::map<size_t, size_t> faces_by_size;  // valence -> count
  Vec3d bbox_min{0, 0, 0}, bbox_max{0, 0, 0};
  size_t components = 0;
  size_t closed_components = 0;
  size_t boundary_loops = 0;
  long long euler_characteristic = 0;  // V - E + F over the mesh
  long long genus = 0;                 // sum over components of (2 - chi_c - b_c) / 2
  size_t isolated_vertices = 0;
  size_t nonmanifold_vertices = 0;     // boundary vertices with more than one boundary gap
  bool manifold = true;
  // UVs (only when mesh.attrs.corner_uvs)
  Vec2d uv_min{0, 0}, uv_max{0, 0};
  size_t seam_edges = 0;       // interior edges whose two sides carry different UVs at an end
  size_t flipped_uv_faces = 0; // UV orientation opposite to the face's winding (negative signed UV area)
  size_t zero_uv_faces = 0;    // zero UV area
};

MeshStats compute_stats(const Mesh& mesh);

// Signed area of face f in UV space (positive when its UVs wind the same way as its vertices).
double uv_signed_area(const PolyMesh& om, OpenMesh::FaceHandle f);

}  // namespace texmap
