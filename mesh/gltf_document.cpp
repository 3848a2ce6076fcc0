#include "gltf_document.h"

#include "diagnostics.h"
#include "file_bytes.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace texmap::gltf {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;
// Accessors without a buffer view are all zeros (then sparse values): their count has no bytes to bound it.
constexpr size_t kMaxViewlessCount = size_t(1) << 26;

uint32_t le32(const char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

int base64_value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;
  if (c == '/' || c == '_') return 63;
  return -1;
}

}  // namespace

bool decode_data_uri(const std::string& uri, std::string& out) {
  const size_t comma = uri.find(',');
  if (comma == std::string::npos || comma < 7 || uri.compare(comma - 7, 7, ";base64") != 0) return false;
  out.clear();
  out.reserve((uri.size() - comma) * 3 / 4);
  uint32_t acc = 0;
  int bits = 0;
  for (size_t i = comma + 1; i < uri.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(uri[i]);
    if (c == '=') break;
    const int v = base64_value(c);
    if (v < 0) return false;
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xFF));
    }
  }
  return true;
}

namespace {

int component_bytes(long type) {
  switch (type) {
    case 5120: case 5121: return 1;  // BYTE, UNSIGNED_BYTE
    case 5122: case 5123: return 2;  // SHORT, UNSIGNED_SHORT
    case 5125: case 5126: return 4;  // UNSIGNED_INT, FLOAT
    default: return 0;
  }
}

double component_value(const char* p, long type, bool normalized) {
  switch (type) {
    case 5120: { int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(v / 127.0, -1.0) : v; }
    case 5121: { uint8_t v; std::memcpy(&v, p, 1); return normalized ? v / 255.0 : v; }
    case 5122: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
    case 5123: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
    case 5125: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    default: { float v; std::memcpy(&v, p, 4); return v; }
  }
}

}  // namespace

std::string percent_decode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out.push_back(static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

void Document::fail(const std::string& message) const { throw MeshError(path, message); }

long get_index(const Document& d, const json& o, const char* key, long fallback, const std::string& what) {
  const auto it = o.find(key);
  if (it == o.end()) return fallback;
  if (!it->is_number_integer() || it->get<long long>() < 0 || it->get<long long>() > std::numeric_limits<int32_t>::max())
    d.fail(what + ": '" + key + "' is not a non-negative integer");
  return static_cast<long>(it->get<long long>());
}

double get_number(const Document& d, const json& o, const char* key, double fallback, const std::string& what) {
  const auto it = o.find(key);
  if (it == o.end()) return fallback;
  if (!it->is_number()) d.fail(what + ": '" + key + "' is not a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) d.fail(what + ": '" + key + "' is not finite");
  return v;
}

std::string get_string(const json& o, const char* key) {
  const auto it = o.find(key);
  return it != o.end() && it->is_string() ? it->get<std::string>() : std::string();
}

Document Document::load(const std::string& path) {
  const FileBytes file(path);
  return parse(path, file.view(), true);
}

Document Document::parse(const std::string& path, std::string_view bytes, bool allow_external) {
  Document d;
  d.path = path;
  std::string_view json_text = bytes, bin;
  bool glb = false;
  if (bytes.size() >= 4 && le32(bytes.data()) == kGlbMagic) {
    glb = true;
    if (bytes.size() < 20) d.fail("GLB file shorter than its 12-byte header and one chunk header");
    const uint32_t version = le32(bytes.data() + 4), length = le32(bytes.data() + 8);
    if (version != 2) d.fail("GLB version " + std::to_string(version) + ", texmap reads glTF 2.0");
    if (length > bytes.size()) d.fail("GLB header declares " + std::to_string(length) + " bytes, the file has " + std::to_string(bytes.size()));
    size_t at = 12;
    bool first = true;
    json_text = {};
    while (at + 8 <= length) {
      const uint32_t chunk_length = le32(bytes.data() + at), type = le32(bytes.data() + at + 4);
      if (chunk_length > length - at - 8) d.fail("GLB chunk at byte " + std::to_string(at) + " runs past the end of the file");
      const std::string_view data = bytes.substr(at + 8, chunk_length);
      if (first && type != kChunkJson) d.fail("GLB's first chunk is not JSON");
      if (type == kChunkJson && first) json_text = data;
      else if (type == kChunkBin && bin.data() == nullptr) bin = data;
      first = false;
      at += 8 + static_cast<size_t>(chunk_length);
    }
    if (json_text.data() == nullptr) d.fail("GLB has no JSON chunk");
  }
  try {
    d.j = json::parse(json_text.begin(), json_text.end());
  } catch (const json::exception& e) {
    d.fail(std::string("not glTF: the JSON does not parse (") + e.what() + ")");
  }
  if (!d.j.is_object()) d.fail("not glTF: the JSON is not an object");
  const auto asset = d.j.find("asset");
  if (asset == d.j.end() || !asset->is_object() || get_string(*asset, "version").rfind("2.", 0) != 0)
    d.fail("not glTF 2.0: no asset.version \"2.x\"");
  for (const char* array : {"accessors", "bufferViews", "buffers", "meshes", "nodes", "scenes", "materials", "images",
                            "textures", "skins", "animations"}) {
    const auto it = d.j.find(array);
    if (it != d.j.end() && !it->is_array()) d.fail(std::string("'") + array + "' is not an array");
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  for (size_t b = 0; b < d.count("buffers"); ++b) {
    const json& buf = d.j["buffers"][b];
    const std::string what = "buffer " + std::to_string(b);
    if (!buf.is_object()) d.fail(what + " is not an object");
    const auto length = buf.find("byteLength");
    if (length == buf.end() || !length->is_number_integer() || length->get<long long>() < 0)
      d.fail(what + ": no byteLength");
    const size_t n = static_cast<size_t>(length->get<long long>());
    std::string bytes_of;
    const std::string uri = get_string(buf, "uri");
    if (uri.empty()) {
      if (!glb || b != 0 || bin.data() == nullptr) d.fail(what + " has no uri and is not a GLB's binary chunk");
      bytes_of.assign(bin.data(), bin.size());
    } else if (uri.rfind("data:", 0) == 0) {
      if (!decode_data_uri(uri, bytes_of)) d.fail(what + ": its data URI is not base64");
    } else {
      if (!allow_external) d.fail(what + " refers to a file ('" + uri + "'), which this reader does not open");
      const std::string file = (std::filesystem::path(dir) / percent_decode(uri)).string();
      try {
        const FileBytes ext(file);
        bytes_of.assign(ext.view());
      } catch (const MeshError& e) {
        d.fail(what + " ('" + uri + "'): " + e.diagnostic().message);
      }
    }
    if (bytes_of.size() < n)
      d.fail(what + " declares " + std::to_string(n) + " bytes, its data has " + std::to_string(bytes_of.size()));
    bytes_of.resize(n);
    d.buffers.push_back(std::move(bytes_of));
  }
  return d;
}

std::vector<std::string> Document::resources(const std::string& path) {
  std::vector<std::string> out;
  try {
    const FileBytes file(path);
    std::string_view bytes = file.view(), text = bytes;
    if (bytes.size() >= 20 && le32(bytes.data()) == kGlbMagic) {
      const uint32_t n = le32(bytes.data() + 12);
      if (n > bytes.size() - 20) return {};
      text = bytes.substr(20, n);
    }
    const json j = json::parse(text.begin(), text.end());
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    for (const char* array : {"buffers", "images"}) {
      if (!j.contains(array) || !j[array].is_array()) continue;
      for (const auto& e : j[array]) {
        const std::string uri = e.is_object() ? get_string(e, "uri") : "";
        if (uri.empty() || uri.rfind("data:", 0) == 0 || uri.find("://") != std::string::npos) continue;
        out.push_back((dir / percent_decode(uri)).string());
      }
    }
  } catch (const std::exception&) {
    return {};
  }
  return out;
}

size_t Document::count(const char* array) const {
  const auto it = j.find(array);
  return it == j.end() ? 0 : it->size();
}

const json& Document::element(const char* array, long index) const {
  if (index < 0 || static_cast<size_t>(index) >= count(array))
    fail(std::string(array) + " has no element " + std::to_string(index) + " (it has " + std::to_string(count(array)) + ")");
  const json& e = j[array][static_cast<size_t>(index)];
  if (!e.is_object()) fail(std::string(array) + " " + std::to_string(index) + " is not an object");
  return e;
}

std::string_view Document::view_bytes(long view) const {
  const json& v = element("bufferViews", view);
  const std::string what = "buffer view " + std::to_string(view);
  const long buffer = get_index(*this, v, "buffer", -1, what);
  if (buffer < 0 || static_cast<size_t>(buffer) >= buffers.size()) fail(what + ": no buffer " + std::to_string(buffer));
  const size_t offset = static_cast<size_t>(get_index(*this, v, "byteOffset", 0, what));
  const long length = get_index(*this, v, "byteLength", -1, what);
  if (length < 0) fail(what + ": no byteLength");
  const std::string& b = buffers[static_cast<size_t>(buffer)];
  if (offset > b.size() || static_cast<size_t>(length) > b.size() - offset)
    fail(what + ": bytes " + std::to_string(offset) + ".." + std::to_string(offset + static_cast<size_t>(length)) +
         " lie outside buffer " + std::to_string(buffer) + " (" + std::to_string(b.size()) + " bytes)");
  return std::string_view(b).substr(offset, static_cast<size_t>(length));
}

int Document::accessor_components(long accessor) const {
  const std::string type = get_string(element("accessors", accessor), "type");
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  fail("accessor " + std::to_string(accessor) + ": unknown type '" + type + "'");
}

size_t Document::accessor_count(long accessor) const {
  const long n = get_index(*this, element("accessors", accessor), "count", -1, "accessor " + std::to_string(accessor));
  if (n < 1) fail("accessor " + std::to_string(accessor) + ": no count (or 0)");
  return static_cast<size_t>(n);
}

std::vector<double> Document::read(long accessor, int components, const std::string& what) const {
  const json& a = element("accessors", accessor);
  const std::string name = what + " (accessor " + std::to_string(accessor) + ")";
  const int comps = accessor_components(accessor);
  if (comps != components)
    fail(name + " has " + std::to_string(comps) + " components per element, needs " + std::to_string(components));
  const long type = get_index(*this, a, "componentType", -1, name);
  const int size = component_bytes(type);
  if (size == 0) fail(name + ": unknown componentType " + std::to_string(type));
  const bool normalized = a.value("normalized", false);
  const size_t n = accessor_count(accessor);
  const size_t element_bytes = static_cast<size_t>(size) * static_cast<size_t>(comps);
  std::vector<double> out;
  const long view = get_index(*this, a, "bufferView", -1, name);
  if (view >= 0) {
    const std::string_view bytes = view_bytes(view);
    const size_t offset = static_cast<size_t>(get_index(*this, a, "byteOffset", 0, name));
    const long stride_given = get_index(*this, element("bufferViews", view), "byteStride", 0, name);
    const size_t stride = stride_given > 0 ? static_cast<size_t>(stride_given) : element_bytes;
    if (stride < element_bytes) fail(name + ": byteStride " + std::to_string(stride) + " is less than an element's " + std::to_string(element_bytes) + " bytes");
    // The last element, at offset + (n - 1) stride, must end inside the view (checked without overflow).
    if (offset > bytes.size() || bytes.size() - offset < element_bytes ||
        (n - 1) > (bytes.size() - offset - element_bytes) / stride)
      fail(name + ": " + std::to_string(n) + " elements from byte " + std::to_string(offset) + " need more than buffer view " +
           std::to_string(view) + "'s " + std::to_string(bytes.size()) + " bytes");
    out.resize(n * static_cast<size_t>(comps));
    for (size_t i = 0; i < n; ++i) {
      const char* p = bytes.data() + offset + i * stride;
      for (int c = 0; c < comps; ++c) out[i * comps + c] = component_value(p + c * size, type, normalized);
    }
  } else {
    if (n > kMaxViewlessCount) fail(name + ": " + std::to_string(n) + " elements and no buffer view");
    out.assign(n * static_cast<size_t>(comps), 0.0);
  }
  const auto sparse = a.find("sparse");
  if (sparse != a.end()) {
    if (!sparse->is_object()) fail(name + ": 'sparse' is not an object");
    const long k = get_index(*this, *sparse, "count", -1, name + " sparse");
    if (k < 1 || static_cast<size_t>(k) > n) fail(name + ": sparse count " + std::to_string(k) + " outside 1.." + std::to_string(n));
    const auto idx = sparse->find("indices"), val = sparse->find("values");
    if (idx == sparse->end() || val == sparse->end() || !idx->is_object() || !val->is_object()) fail(name + ": sparse without indices and values");
    const long itype = get_index(*this, *idx, "componentType", -1, name + " sparse indices");
    const int isize = component_bytes(itype);
    if (itype != 5121 && itype != 5123 && itype != 5125) fail(name + ": sparse indices are not unsigned integers");
    const std::string_view ib = view_bytes(get_index(*this, *idx, "bufferView", -1, name + " sparse indices"));
    const size_t ioff = static_cast<size_t>(get_index(*this, *idx, "byteOffset", 0, name + " sparse indices"));
    const std::string_view vb = view_bytes(get_index(*this, *val, "bufferView", -1, name + " sparse values"));
    const size_t voff = static_cast<size_t>(get_index(*this, *val, "byteOffset", 0, name + " sparse values"));
    const size_t kk = static_cast<size_t>(k);
    if (ioff > ib.size() || (ib.size() - ioff) / static_cast<size_t>(isize) < kk ||
        voff > vb.size() || (vb.size() - voff) / element_bytes < kk)
      fail(name + ": sparse data runs past its buffer views");
    for (size_t s = 0; s < kk; ++s) {
      const size_t i = static_cast<size_t>(component_value(ib.data() + ioff + s * static_cast<size_t>(isize), itype, false));
      if (i >= n) fail(name + ": sparse index " + std::to_string(i) + " is not below count " + std::to_string(n));
      for (int c = 0; c < comps; ++c) out[i * comps + c] = component_value(vb.data() + voff + s * element_bytes + c * size, type, normalized);
    }
  }
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i])) fail(name + ": element " + std::to_string(i / comps) + " is not finite");
  return out;
}

std::vector<uint32_t> Document::read_indices(long accessor, size_t vertices, const std::string& what) const {
  const json& a = element("accessors", accessor);
  const long type = get_index(*this, a, "componentType", -1, what);
  if (type != 5121 && type != 5123 && type != 5125)
    fail(what + " (accessor " + std::to_string(accessor) + "): indices must be unsigned byte, short or int");
  const std::vector<double> v = read(accessor, 1, what);
  std::vector<uint32_t> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i] >= static_cast<double>(vertices))
      fail(what + " (accessor " + std::to_string(accessor) + "): index " + std::to_string(static_cast<uint64_t>(v[i])) +
           " at " + std::to_string(i) + " is not below the vertex count " + std::to_string(vertices));
    out[i] = static_cast<uint32_t>(v[i]);
  }
  return out;
}

std::string glb_container(const std::string& json_text, const std::string& bin) {
  std::string j = json_text;
  while (j.size() % 4) j.push_back(' ');
  std::string b = bin;
  while (b.size() % 4) b.push_back('\0');
  const uint32_t total = static_cast<uint32_t>(12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size()));
  std::string out;
  out.reserve(total);
  auto put = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  put(kGlbMagic), put(2), put(total);
  put(static_cast<uint32_t>(j.size())), put(kChunkJson);
  out += j;
  if (!b.empty()) {
    put(static_cast<uint32_t>(b.size())), put(kChunkBin);
    out += b;
  }
  return out;
}

}  // namespace texmap::gltf
