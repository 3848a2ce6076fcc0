// glTF files for tests, written from nlohmann::json and raw bytes only (none of texmap's glTF code), and an
// independent reader of tightly packed float accessors, so tests compare texmap's output with bytes they wrote.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace texmap::test {

class GltfBuilder {
 public:
  GltfBuilder();
  // Appends a tightly packed accessor; returns its index. type: "SCALAR", "VEC2", "VEC3", "VEC4".
  int floats(const std::vector<float>& v, const char* type, bool bounds = false);
  int indices16(const std::vector<uint16_t>& v);
  int indices32(const std::vector<uint32_t>& v);
  // A mesh of one triangle primitive; returns its index.
  int mesh(const std::string& name, const nlohmann::json& attributes, int indices, int material = -1);
  int material(const std::string& name);
  int node(const nlohmann::json& node);  // e.g. {{"name", "A"}, {"mesh", 0}, {"translation", {1, 2, 3}}}
  void scene(const std::vector<int>& roots);
  nlohmann::json& json() { return j_; }
  std::string& bin() { return bin_; }
  // .gltf with FILE's stem + ".bin" beside it, or .glb (by extension).
  void write(const std::string& path) const;

 private:
  int view(const void* data, size_t bytes, int target);
  nlohmann::json j_;
  std::string bin_;
};

// A tightly packed float accessor of a glTF file (.gltf + .bin or .glb), read with no help from texmap: values
// as the file stores them, bit for bit.
std::vector<float> raw_floats(const std::string& path, int accessor);
nlohmann::json gltf_json(const std::string& path);
// The bytes of a buffer view of a glTF file (.gltf + .bin or .glb), read with no help from texmap.
std::string raw_view(const std::string& path, int view);

}  // namespace texmap::test
