// The polygon soup that per-corner mapping and refinement work on: positions (the input mesh's own array until
// refinement makes new ones), faces as corner lists, per-vertex and per-corner attributes carried along, and the
// conforming split of marked edges (red-green on fan triangles) that --max-uv-error and displacement share.
#pragma once

#include "mesh/bulk_vector.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace texmap {

struct Polygons {
  const Vec3d* P = nullptr;       // positions: the input's own array, or P_own after a split
  size_t nv = 0;
  std::vector<Vec3d> P_own;
  std::vector<Vec3d> N;           // per-vertex sample normals (when not per corner), or empty
  BulkVector<uint32_t> offs{0};   // face f: corners [offs[f], offs[f+1])
  BulkVector<int> cv;             // corner -> vertex
  std::vector<Vec3d> CN;          // per-corner sample normals, or empty
  // Attributes carried to the output (interpolated for new vertices and corners)
  std::vector<Vec4uc> color;      // per vertex, or empty
  std::vector<Vec3d> attr_vn;     // per-vertex normals of the input, or empty
  std::vector<Vec3d> attr_cn;     // per-corner normals of the input, or empty
  std::vector<Vec2d> old_uv;      // per-corner UVs of the input, or empty
  std::vector<char> on_axis;      // per vertex: 1 for a vertex placed on the surface's axis (a pole), or empty
  std::vector<uint32_t> origin;   // per face: the input mesh's face it was cut from; empty = face f is input face f
  // Every edge that gained a vertex (split, cut) since the input: edge key -> the new vertex, over all rounds; what
  // carries crease tags onto the pieces of their edges.
  std::unordered_map<uint64_t, int> splits;
  size_t faces() const { return offs.size() - 1; }
  uint32_t origin_of(size_t f) const { return origin.empty() ? static_cast<uint32_t>(f) : origin[f]; }
};

// The mesh's faces in order; face f's corners are its halfedge loop from halfedge_handle(f), in `next` order (corner
// k's halfedge points to its vertex and holds its attributes): a walk of that loop meets face f's corners as
// offs[f], offs[f] + 1, ... (what the projection's direct UV writer relies on instead of keeping each corner's
// halfedge: 24 MB of a 2M-triangle mesh at the projection's peak).
Polygons from_mesh(const Mesh& mesh);
// The same into `g`, reusing the memory of its face and corner arrays: the soup read again after a split of a few
// faces.
void from_mesh(const Mesh& mesh, Polygons& g);
// The same after faces `changed` of the mesh `g` was read from were replaced in place, and faces from `first_new` on
// and vertices after g.nv appended (split_faces_at): only those are read; the whole soup again when a changed face
// has another corner count. Leaves `g` as from_mesh would.
void reread_faces(const Mesh& mesh, Polygons& g, const std::vector<uint32_t>& changed, size_t first_new);
Vec3d poly_normal(const Polygons& g, size_t f);  // Newell-style, about the first corner
Vec3d poly_center(const Polygons& g, size_t f);
Vec3d unit_or_zero(const Vec3d& v);

struct EdgeKey {
  static uint64_t of(int a, int b) {
    const uint32_t lo = static_cast<uint32_t>(std::min(a, b)), hi = static_cast<uint32_t>(std::max(a, b));
    return (static_cast<uint64_t>(lo) << 32) | hi;
  }
};

// Splits every marked edge (key -> filled with the new vertex) at its midpoint; faces with a marked edge are
// fan-triangulated and each triangle split by the red-green patterns, so no T-junction arises. Per-vertex values are
// averaged at the new vertices, per-corner values (normals, UVs) averaged along each face's own edge.
// longest_edge_closure: also split the longest edge of every triangle that has a marked edge (Rivara), which keeps
// triangles from degenerating into slivers over many rounds; measured necessary for displacement (without it an
// error was chased along a fan of ever thinner triangles), while --max-uv-error converges faster without it (its
// pole fans would otherwise keep bisecting their spokes).
Polygons split(const Polygons& g, std::unordered_map<uint64_t, int>& marks, bool longest_edge_closure = false);

// The subdivision tags of the soup's mesh: a crease edge becomes the chain of its pieces (g.splits) with the same
// sharpness; every face cut from a hole face is a hole; corners and options are kept (vertex indices of the input
// survive every split).
SharpnessTags carry_tags(const SharpnessTags& in, const Polygons& g);

// Cuts faces along chords: every edge in `cuts` (key -> position t along it from its lower-index vertex, and filled
// with the new vertex) gains a vertex there (attributes interpolated at t), in every face that has the edge (no
// T-junction). A face whose own list (own[f]: the edges its chord crosses) names exactly two of its edges is split
// along the chord between their new vertices into two polygons, both on the face's plane; any other face keeps its
// shape with the new vertices among its corners. Returns how many faces were split through `split_faces`.
Polygons cut_faces(const Polygons& g, std::unordered_map<uint64_t, std::pair<double, int>>& cuts,
                   const std::vector<std::vector<uint64_t>>& own, size_t& split_faces);

// Every polygon with more than 3 corners becomes its fan of triangles (corner attributes kept).
Polygons fan_triangulate(const Polygons& g);

// Builds a mesh from the soup with `uv` as corner UVs (validated through build_mesh, whose warnings are added to
// `warnings`), keeping the input's colours, normals, face groups and subdivision tags: creases become the chains
// of their edges' pieces (g.splits), a hole face's pieces are holes, corners and options stay.
Mesh to_mesh(const Mesh& in, const Polygons& g, const std::vector<Vec2d>& uv, Warnings& warnings);

}  // namespace texmap
