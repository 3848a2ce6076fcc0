// Per-format readers and writers. Use mesh_io.h (read_mesh / write_mesh) unless you need one format.
#pragma once

#include "diagnostics.h"
#include "mesh.h"
#include "mesh_soup.h"

#include <string>
#include <string_view>
#include <vector>

namespace draco {
class Encoder;
}

namespace texmap {

struct WriteOptions {
  bool drop_attributes = false;  // allow OFF/STL to drop UVs, normals, colours
  bool ply_ascii = false;        // PLY: ASCII instead of binary little-endian
  int draco_position_bits = 16;  // Draco quantization bits (0 = no quantization: float32)
  int draco_texcoord_bits = 14;
  int draco_normal_bits = 12;
  int draco_color_bits = 8;
  int draco_speed = 5;           // 0 (smallest file) .. 10 (fastest)
  bool gltf_draco = false;       // glTF/GLB: compress every primitive (KHR_draco_mesh_compression), else plain accessors
  bool copy_materials = false;   // OBJ: copy the input's mtllib files beside the output (else referenced where they are)
};

struct WriteReport {
  std::string format;
  size_t vertices_written = 0;
  size_t faces_written = 0;
  size_t vertices_split = 0;        // PLY: extra vertices made so per-vertex UVs/normals keep seams exact
  size_t faces_triangulated = 0;    // STL, Draco: polygons split into triangles
  double max_position_error = 0;    // Draco: largest |p' - p| over corners (object units)
  double max_uv_error = 0;          // Draco: largest |uv' - uv|_inf over corners
  double max_normal_error_deg = 0;  // Draco: largest angle between n' and n
  std::vector<std::string> notes;   // what the format could not hold
};

MeshSoup read_obj_soup(const std::string& path, Warnings& warnings);
MeshSoup read_ply_soup(const std::string& path, Warnings& warnings);
MeshSoup read_off_soup(const std::string& path, Warnings& warnings);
MeshSoup read_stl_soup(const std::string& path, Warnings& warnings);
// Decodes in a child process under a memory and time limit (draco_format.cpp says why).
MeshSoup read_drc_soup(const std::string& path, Warnings& warnings);
// Draco bytes held in memory (a glTF primitive's KHR_draco_mesh_compression buffer view), decoded under the same
// limits; `path` names the data in messages (the file and the element).
MeshSoup decode_drc_limited(const std::string& path, std::string_view data, Warnings& warnings);
// The decode itself, in this process, without limits (the fuzz target calls it; `path` only names the file).
MeshSoup decode_drc_in_process(const std::string& path, std::string_view data, Warnings& warnings);

void write_obj(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report);
void write_ply(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report);
// OFF and STL: geometry only (STL through OpenMesh).
void write_off_stl(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report);
void write_drc(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report);
// Draco's encoder set up as the options say (quantization bits, speed): .drc files and glTF's compressed primitives.
void configure_draco_encoder(draco::Encoder& enc, const WriteOptions& opt);
// glTF 2.0 (.gltf with its .bin beside it, or .glb): the mesh as a scene of one node (gltf_scene.h for scenes).
MeshSoup read_gltf_soup(const std::string& path, Warnings& warnings);  // every instance, in world space
void write_gltf(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report);

}  // namespace texmap
