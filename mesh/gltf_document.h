// The glTF file layer behind gltf_scene.h: the container (GLB chunks or JSON text), the buffers (GLB binary chunk,
// data URIs, files beside the .gltf) and typed reads of accessors, with every index, offset, stride and count
// checked against what the file holds before a byte is read.
//
// Written on nlohmann::json rather than a typed glTF model (tinygltf): a scene is written back from the JSON it was
// read as, so members texmap does not model (extensions, extras, animations, unknown keys) survive unchanged; a
// typed model would drop or re-serialize them.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace texmap::gltf {

using json = nlohmann::json;

struct Document {
  std::string path;  // for messages, and the folder external buffers and images are relative to
  json j;
  std::vector<std::string> buffers;  // each buffer's bytes

  // Parses a .glb or .gltf file and loads every buffer. Throws MeshError naming the file and the element.
  static Document load(const std::string& path);
  static Document parse(const std::string& path, std::string_view bytes, bool allow_external);
  // The files a .gltf or .glb refers to (buffers and images by relative URI), resolved against its folder, without
  // loading them; {} if the file does not parse (reading it will then say why).
  static std::vector<std::string> resources(const std::string& path);

  // The element `index` of the top-level array `array` ("accessors", "nodes", ...), checked to exist.
  const json& element(const char* array, long index) const;
  size_t count(const char* array) const;  // 0 when the array is absent

  std::string_view view_bytes(long view) const;  // a buffer view's bytes, checked against its buffer
  // An accessor's elements as doubles (normalized integers scaled as glTF says), `components` per element:
  // the accessor's type must have exactly that many. Sparse accessors are applied.
  std::vector<double> read(long accessor, int components, const std::string& what) const;
  // An index accessor (unsigned byte, short or int, SCALAR), every value checked below `vertices`.
  std::vector<uint32_t> read_indices(long accessor, size_t vertices, const std::string& what) const;
  size_t accessor_count(long accessor) const;
  int accessor_components(long accessor) const;  // from its type (SCALAR 1 .. MAT4 16)

  [[noreturn]] void fail(const std::string& message) const;
};

// Checked reads of JSON members: an absent member gives `fallback`; a member of the wrong type is an error that
// names `what`.
long get_index(const Document& d, const json& o, const char* key, long fallback, const std::string& what);
double get_number(const Document& d, const json& o, const char* key, double fallback, const std::string& what);
std::string get_string(const json& o, const char* key);

// A base64 data URI's payload ("data:...;base64,..."); false when it is not one.
bool decode_data_uri(const std::string& uri, std::string& out);
std::string percent_decode(const std::string& uri);  // %XX escapes of a URI; a malformed escape stays as written
std::string glb_container(const std::string& json_text, const std::string& bin);  // GLB 2.0: JSON chunk + BIN chunk

}  // namespace texmap::gltf
