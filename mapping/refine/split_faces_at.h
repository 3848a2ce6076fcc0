// Splitting a few faces of a mesh at points inside them, in the mesh itself: what the projection does with a face
// around the surface's axis (a closed scan's pole falls inside a face), where rebuilding the whole mesh from a
// soup for two triangles tripled the projection's time and memory.
#pragma once

#include "mapping/refine/polygon_soup.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace texmap {

// Each listed face (ascending, each once) becomes the fan of triangles around a new vertex at its point (OpenMesh's
// 1-to-n split): one piece keeps the face's index, the others follow the mesh's last face. The piece on the face's edge
// (a, b) lists its corners a, b, then the new vertex. `g` is the mesh's soup
// before the split (from_mesh): the new vertex gets the means of the face's corners' attributes there (normals
// renormalized, colours rounded), each new corner its vertex's value in the face, so the pieces carry what the face
// carried. Face groups and hole tags follow the pieces; corner derivatives and copied-vertex origins are dropped (the
// topology changed). The point lies inside the face, so neighbours keep their edges. Returns the new vertices'
// indices, in the order of `at`.
std::vector<int> split_faces_at(Mesh& mesh, const Polygons& g, const std::vector<std::pair<uint32_t, Vec3d>>& at);

}  // namespace texmap
