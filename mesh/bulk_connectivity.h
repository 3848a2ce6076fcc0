// The halfedge connectivity of a whole face list at once, for reading large meshes.
//
// OpenMesh's add_face, called once per face, searches each corner's vertex for the edge it shares and relinks
// boundary patches: on a 2M-triangle OBJ that was most of the read. When the faces form an oriented 2-manifold
// (with or without boundary) the connectivity add_face would build is determined by the faces alone, so it can be
// written in a few passes over flat arrays instead: edges numbered in order of first use (halfedge 2e in the
// direction of the face that made it), each face's halfedge its last edge, a boundary vertex's halfedge its
// outgoing boundary halfedge, an interior vertex's the one of its last face (the face that closed its fan).
// The test BulkConnectivity.SameAsAddFace holds it to add_face on meshes with holes, shuffled faces and
// non-manifold parts. Anything else (an edge twice in one direction, a vertex whose faces are not one fan) is
// refused, and the caller adds the faces one by one with its repairs.
#pragma once

#include "bulk_vector.h"
#include "mesh.h"

#include <cstdint>
#include <vector>

namespace texmap {

// Builds the connectivity of `nv` vertices and the faces given by corner lists (face f: corners
// [offsets[f], offsets[f+1]) of `corner_vertex`, indices valid, no vertex twice in a face) into `om`, which must be
// empty; every property `om` has requested is sized to match. Returns false, leaving `om` empty, when the faces are
// not an oriented 2-manifold. On success, `corner_halfedge[k]` is the halfedge that points to corner k's vertex in
// its face (where OpenMesh keeps per-corner attributes).
// points (optional; nv of them): they become om's points, moved in (no copy) before its arrays are reserved, so the
// reserve finds its room in them (make them with room: kRoomVertices); on false they are given back.
bool build_connectivity(PolyMesh& om, size_t nv, const BulkVector<int32_t>& corner_vertex,
                        const std::vector<uint32_t>& offsets, BulkVector<int>& corner_halfedge,
                        std::vector<Vec3d>* points = nullptr);

}  // namespace texmap
