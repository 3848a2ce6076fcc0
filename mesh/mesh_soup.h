// What a reader produces before validation: flat arrays in the file's own indexing.
// build_mesh() validates them (indices, finiteness, degenerate and non-manifold faces) and builds a Mesh.
#pragma once

#include "bulk_vector.h"
#include "diagnostics.h"
#include "mesh.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace texmap {

struct MeshSoup {
  std::string file;  // for messages

  std::vector<Vec3d> positions;
  std::vector<long> position_line;    // source line per position (text formats), else empty
  std::vector<Vec4uc> colors;         // per position, or empty
  bool color_alpha = false;
  std::vector<Vec3d> vertex_normals;  // per position, or empty
  std::vector<Vec2d> vertex_uvs;      // per position, or empty

  // Per-corner attribute pools (OBJ `vt`/`vn`, Draco): corners index into them.
  std::vector<Vec2d> uv_pool;
  std::vector<Vec3d> normal_pool;

  std::vector<uint32_t> face_offsets{0};  // face f has corners [face_offsets[f], face_offsets[f+1])
  // Index into positions (already resolved from negative indices). A BulkVector: resize() does not zero it (the
  // parallel OBJ reader fills its 48 MB on a 2M-triangle file itself); a reader that resizes it writes every element.
  BulkVector<int64_t> corner_vertex;
  // Index into uv_pool / normal_pool, -1 for none; empty if no face has any. BulkVectors too (the parallel OBJ reader
  // writes every element, -1 included, so they are not filled serially first).
  BulkVector<int64_t> corner_uv;
  BulkVector<int64_t> corner_normal;
  std::vector<long> face_line;            // source line per face (text formats), else empty
  int index_base = 0;                     // how the file numbers vertices in messages (OBJ: 1)
  SharpnessTags sharpness;                // OBJ crease / corner tags (indices into positions)
  FaceGroups groups;                      // OBJ o / g / usemtl / s per face, mtllib (face: one entry per face, or empty)

  // For text readers that keep no per-element lines (OBJ): finds the line of element `index` of kind 'v' or 'f'
  // by rescanning the file, only when a message needs it.
  std::function<long(char kind, size_t index)> locate_line;

  size_t num_faces() const { return face_offsets.size() - 1; }
  bool has_lines() const { return !face_line.empty() || static_cast<bool>(locate_line); }
  long line_of_face(size_t f) const {
    if (!face_line.empty()) return face_line[f];
    return locate_line ? locate_line('f', f) : -1;
  }
  long line_of_vertex(size_t v) const {
    if (!position_line.empty()) return position_line[v];
    return locate_line ? locate_line('v', v) : -1;
  }
};

// Validates the soup and builds the mesh. Errors throw MeshError naming the file and line or element;
// problems that can be repaired without losing data are warnings.
struct BuildOptions {
  // A face that repeats a vertex (not consecutively: a bow-tie) is an error by default; with this it gets its own
  // copy of the repeated vertex, as a face on a non-manifold edge does, and Mesh::source_vertex records the file's
  // topology (a subdivision cage: OpenSubdiv accepts such faces, as its regression shape catmark_nonman_edges has).
  bool copy_repeated_vertices = false;
};
Mesh build_mesh(MeshSoup&& soup, Warnings& warnings, const BuildOptions& options = {});

}  // namespace texmap
