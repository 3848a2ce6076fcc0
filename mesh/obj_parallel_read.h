// OBJ parsing in parallel, for the large files that hold only geometry: positions (v x y z), texture coordinates,
// normals, faces, comments and blank lines (what a scan or an exported mesh is). The text is cut into chunks at line
// ends; a first parallel pass counts each chunk's statements (so every chunk knows where its elements go and how
// far back a negative index may reach), a second parses each chunk into its place in the soup. The result is the
// serial reader's, element for element (tests/mesh/test_obj_parallel_read.cpp holds them to each other).
//
// Anything else in the file (groups, materials, tags, colours, w, unknown statements) or any error makes it return
// false, and the serial reader then reads the file from the start: its messages, with their line numbers, and its
// warnings stay the only ones.
#pragma once

#include "mesh_soup.h"

#include <string_view>

namespace texmap {

// Files smaller than this are read serially (the threads would cost more than they save).
constexpr size_t kObjParallelMinBytes = size_t(4) << 20;

// Fills `out` (positions, uv_pool, normal_pool, face_offsets, corner_vertex, corner_uv, corner_normal, index_base)
// and returns true, or returns false with `out` untouched. chunk_bytes: the size of the chunks (tests use tiny ones).
bool parse_obj_geometry_parallel(std::string_view data, size_t chunk_bytes, MeshSoup& out);

}  // namespace texmap
