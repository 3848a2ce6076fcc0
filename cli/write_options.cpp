#include "write_options.h"

#include "cli_common.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace texmap::cli {

void add_write_options(CLI::App& sub, WriteOptions& w, bool& in_place) {
  name_fields(sub, {{"WriteOptions::draco_position_bits", "--draco-position-bits"}, {"WriteOptions::draco_texcoord_bits", "--draco-texcoord-bits"},
                    {"WriteOptions::draco_normal_bits", "--draco-normal-bits"}, {"WriteOptions::draco_speed", "--draco-speed"},
                    {"WriteOptions::drop_attributes", "--drop-attributes"}});
  sub.add_flag("--in-place", in_place, "Allow the output to be the input file (it is replaced only when complete)");
  sub.add_flag("--drop-attributes", w.drop_attributes,
               "Allow OFF/STL output to drop UVs, normals and colours (refused otherwise)");
  sub.add_flag("--ply-ascii", w.ply_ascii, "Write ASCII PLY (default: binary little-endian)");
  sub.add_option("--draco-position-bits", w.draco_position_bits, "Draco position quantization, bits (0 = float32)")
      ->capture_default_str()->check(CLI::Range(0, 30));
  sub.add_option("--draco-texcoord-bits", w.draco_texcoord_bits, "Draco UV quantization, bits (0 = float32)")
      ->capture_default_str()->check(CLI::Range(0, 30));
  sub.add_option("--draco-normal-bits", w.draco_normal_bits, "Draco normal quantization, bits (0 = float32)")
      ->capture_default_str()->check(CLI::Range(0, 30));
  sub.add_flag("--copy-materials", w.copy_materials,
               "OBJ output: copy the input's material libraries (mtllib) beside the output and name them there (default: "
               "refer to them where they are, relative to the output)");
  sub.add_flag("--draco", w.gltf_draco,
               "glTF/GLB output: compress every primitive with Draco (KHR_draco_mesh_compression, the --draco-* bits); "
               "otherwise plain accessors");
  sub.add_option("--draco-speed", w.draco_speed, "Draco encoder speed, 0 = smallest file .. 10 = fastest")
      ->capture_default_str()->check(CLI::Range(0, 10));
}

void print_write_report(const WriteReport& r, const std::string& path) {
  std::string msg = "wrote " + path + ": " + std::to_string(r.vertices_written) + " vertices, " +
                    std::to_string(r.faces_written) + " faces";
  if (r.vertices_split) msg += ", " + std::to_string(r.vertices_split) + " vertices split at UV/normal seams";
  if (r.faces_triangulated) msg += ", " + std::to_string(r.faces_triangulated) + " extra triangles from polygons";
  print_info(msg);
  if (r.format == "drc") {
    char b[200];
    std::snprintf(b, sizeof b, "Draco quantization error: position %.3g, UV %.3g, normal %.3g degrees",
                  r.max_position_error, r.max_uv_error, r.max_normal_error_deg);
    print_info(b);
  }
  for (const auto& n : r.notes) print_info("note: " + n);
}

nlohmann::json write_report_json(const WriteReport& r) {
  nlohmann::json j = {{"format", r.format},
                      {"vertices_written", r.vertices_written},
                      {"faces_written", r.faces_written},
                      {"vertices_split", r.vertices_split},
                      {"faces_triangulated", r.faces_triangulated},
                      {"notes", r.notes}};
  if (r.format == "drc")
    j["draco_error"] = {{"position", r.max_position_error}, {"uv", r.max_uv_error}, {"normal_degrees", r.max_normal_error_deg}};
  return j;
}

}  // namespace texmap::cli
