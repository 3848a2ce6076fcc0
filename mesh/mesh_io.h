// Reading and writing meshes by file extension: .obj .ply .off .stl .drc .gltf .glb (a glTF scene read as one mesh
// is every instance in world space; gltf_scene.h works on each primitive)
#pragma once

#include "formats.h"

namespace texmap {

enum class MeshFormat { OBJ, PLY, OFF, STL, DRC, GLTF };  // GLTF: .gltf and .glb

// The format named by the path's extension (case-insensitive); throws UsageError for an unknown one.
MeshFormat format_of(const std::string& path);
const char* format_name(MeshFormat f);

// Reads a file's soup (no validation or repair); throws MeshError for an unreadable file.
MeshSoup read_soup(const std::string& path, Warnings& warnings);

// Reads and validates a mesh. Throws MeshError for bad input; warnings are appended to `warnings`.
Mesh read_mesh(const std::string& path, Warnings& warnings, const BuildOptions& options = {});

// Writes atomically (temporary file + rename). Refuses (MeshError) to drop attributes the format cannot hold
// unless opt.drop_attributes; the caller refuses an output equal to the input (see same_file()).
WriteReport write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& opt = {});

// True when both paths name the same existing file (or the same path).
bool same_file(const std::string& a, const std::string& b);

}  // namespace texmap
