#include "gltf_builder.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace texmap::test {

GltfBuilder::GltfBuilder() {
  j_ = {{"asset", {{"version", "2.0"}, {"generator", "texmap tests"}}},
        {"accessors", nlohmann::json::array()},
        {"bufferViews", nlohmann::json::array()},
        {"meshes", nlohmann::json::array()},
        {"nodes", nlohmann::json::array()}};
}

int GltfBuilder::view(const void* data, size_t bytes, int target) {
  while (bin_.size() % 4) bin_.push_back('\0');
  nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
  if (target) v["target"] = target;
  bin_.append(static_cast<const char*>(data), bytes);
  j_["bufferViews"].push_back(v);
  return static_cast<int>(j_["bufferViews"].size()) - 1;
}

int GltfBuilder::floats(const std::vector<float>& v, const char* type, bool bounds) {
  const int comps = std::string(type) == "SCALAR" ? 1 : type[3] - '0';
  nlohmann::json a = {{"bufferView", view(v.data(), v.size() * 4, 34962)}, {"componentType", 5126},
                      {"count", v.size() / static_cast<size_t>(comps)}, {"type", type}};
  if (bounds) {
    std::vector<float> lo(comps, 1e30f), hi(comps, -1e30f);
    for (size_t i = 0; i < v.size(); ++i) lo[i % comps] = std::min(lo[i % comps], v[i]), hi[i % comps] = std::max(hi[i % comps], v[i]);
    a["min"] = lo, a["max"] = hi;
  }
  j_["accessors"].push_back(a);
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GltfBuilder::indices16(const std::vector<uint16_t>& v) {
  j_["accessors"].push_back({{"bufferView", view(v.data(), v.size() * 2, 34963)}, {"componentType", 5123}, {"count", v.size()}, {"type", "SCALAR"}});
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GltfBuilder::indices32(const std::vector<uint32_t>& v) {
  j_["accessors"].push_back({{"bufferView", view(v.data(), v.size() * 4, 34963)}, {"componentType", 5125}, {"count", v.size()}, {"type", "SCALAR"}});
  return static_cast<int>(j_["accessors"].size()) - 1;
}

int GltfBuilder::mesh(const std::string& name, const nlohmann::json& attributes, int indices, int material) {
  nlohmann::json p = {{"attributes", attributes}};
  if (indices >= 0) p["indices"] = indices;
  if (material >= 0) p["material"] = material;
  j_["meshes"].push_back({{"name", name}, {"primitives", nlohmann::json::array({p})}});
  return static_cast<int>(j_["meshes"].size()) - 1;
}

int GltfBuilder::material(const std::string& name) {
  if (!j_.contains("materials")) j_["materials"] = nlohmann::json::array();
  j_["materials"].push_back({{"name", name}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.2, 0.1, 1.0}}}}});
  return static_cast<int>(j_["materials"].size()) - 1;
}

int GltfBuilder::node(const nlohmann::json& node) {
  j_["nodes"].push_back(node);
  return static_cast<int>(j_["nodes"].size()) - 1;
}

void GltfBuilder::scene(const std::vector<int>& roots) {
  j_["scene"] = 0;
  j_["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
}

void GltfBuilder::write(const std::string& path) const {
  nlohmann::json j = j_;
  std::string b = bin_;
  while (b.size() % 4) b.push_back('\0');
  const bool glb = std::filesystem::path(path).extension() == ".glb";
  if (glb) {
    j["buffers"] = nlohmann::json::array({{{"byteLength", b.size()}}});
    std::string text = j.dump();
    while (text.size() % 4) text.push_back(' ');
    std::ofstream f(path, std::ios::binary);
    auto put = [&](uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
    put(0x46546C67), put(2), put(static_cast<uint32_t>(12 + 8 + text.size() + 8 + b.size()));
    put(static_cast<uint32_t>(text.size())), put(0x4E4F534A);
    f << text;
    put(static_cast<uint32_t>(b.size())), put(0x004E4942);
    f << b;
  } else {
    const std::string bin_name = std::filesystem::path(path).stem().string() + ".bin";
    j["buffers"] = nlohmann::json::array({{{"byteLength", b.size()}, {"uri", bin_name}}});
    std::ofstream(path) << j.dump(2);
    std::ofstream((std::filesystem::path(path).parent_path() / bin_name).string(), std::ios::binary) << b;
  }
}

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

uint32_t le32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

// The JSON and the first buffer's bytes.
std::pair<nlohmann::json, std::string> load(const std::string& path) {
  const std::string bytes = slurp(path);
  if (bytes.size() >= 4 && le32(bytes, 0) == 0x46546C67) {
    const uint32_t jn = le32(bytes, 12);
    nlohmann::json j = nlohmann::json::parse(bytes.substr(20, jn));
    std::string bin;
    if (bytes.size() > 20 + jn + 8) bin = bytes.substr(20 + jn + 8, le32(bytes, 20 + jn));
    return {j, bin};
  }
  nlohmann::json j = nlohmann::json::parse(bytes);
  std::string bin;
  if (j.contains("buffers") && j["buffers"][0].contains("uri"))
    bin = slurp((std::filesystem::path(path).parent_path() / j["buffers"][0]["uri"].get<std::string>()).string());
  return {j, bin};
}

}  // namespace

nlohmann::json gltf_json(const std::string& path) { return load(path).first; }

std::string raw_view(const std::string& path, int view) {
  const auto [j, bin] = load(path);
  const auto& v = j["bufferViews"][static_cast<size_t>(view)];
  return bin.substr(v.value("byteOffset", size_t(0)), v["byteLength"].get<size_t>());
}

std::vector<float> raw_floats(const std::string& path, int accessor) {
  const auto [j, bin] = load(path);
  const auto& a = j["accessors"][static_cast<size_t>(accessor)];
  if (a["componentType"] != 5126) throw std::runtime_error("raw_floats: not a float accessor");
  const std::string type = a["type"];
  const int comps = type == "SCALAR" ? 1 : type[3] - '0';
  const auto& v = j["bufferViews"][a["bufferView"].get<size_t>()];
  if (v.value("byteStride", 0) != 0 && v.value("byteStride", 0) != comps * 4) throw std::runtime_error("raw_floats: strided");
  const size_t at = v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
  std::vector<float> out(a["count"].get<size_t>() * static_cast<size_t>(comps));
  std::memcpy(out.data(), bin.data() + at, out.size() * 4);
  return out;
}

}  // namespace texmap::test
