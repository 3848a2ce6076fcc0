// Writing a glTF scene: the input's JSON with rewritten primitives, and one buffer holding every buffer view
// still referenced (gltf_primitive.h).
#include "gltf_primitive.h"

#include "diagnostics.h"
#include "normals.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <unordered_map>

namespace texmap::gltf {
namespace {

constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// Extensions known not to reference accessors or buffer views beyond the places compaction looks at (primitives,
// skins, animations, images, KHR_draco_mesh_compression). With any other extension in use, nothing is dropped.
bool compaction_safe(const json& j) {
  if (!j.contains("extensionsUsed") || !j["extensionsUsed"].is_array()) return true;
  for (const auto& e : j["extensionsUsed"]) {
    if (!e.is_string()) return false;
    const std::string s = e.get<std::string>();
    if (s.rfind("KHR_materials_", 0) == 0) continue;
    if (s == "KHR_draco_mesh_compression" || s == "KHR_texture_transform" || s == "KHR_lights_punctual" ||
        s == "KHR_texture_basisu" || s == "EXT_texture_webp" || s == "KHR_mesh_quantization")
      continue;
    return false;
  }
  return true;
}

// A texmap mesh as glTF vertex arrays: one glTF vertex per distinct (vertex, UV, normal) of its corners.
struct VertexArrays {
  std::vector<float> pos, nrm, uv;  // uv in glTF's convention (v down)
  std::vector<int64_t> src;         // per vertex: the input primitive's glTF vertex it came from (when given)
  std::vector<uint8_t> col;
  int col_comps = 0;
  std::vector<uint32_t> idx;
  size_t vertices = 0, extra_triangles = 0;
};

VertexArrays vertex_arrays(const Mesh& mesh, const std::vector<int>& faces, const std::vector<int64_t>& corner_src) {
  const PolyMesh& om = mesh.om;
  const AttributeSet& a = mesh.attrs;
  VertexArrays va;
  const bool has_uv = a.corner_uvs, has_n = a.corner_normals || a.vertex_normals;
  va.col_comps = a.vertex_colors ? (a.color_alpha ? 4 : 3) : 0;
  struct Key {
    int v;
    float t[2], n[3];
    int64_t src;  // the input's glTF vertex (kept apart: its other attributes, e.g. skin weights, may differ)
    bool operator==(const Key& o) const {
      return v == o.v && src == o.src && std::memcmp(t, o.t, sizeof t) == 0 && std::memcmp(n, o.n, sizeof n) == 0;
    }
  };
  // The glTF vertices made for each mesh vertex, as a chain (first_of[v], then next[i]): a vertex has a handful of
  // distinct corners, so walking its chain is faster than hashing every corner (measured: 28% of a 2M-triangle
  // OBJ -> GLB conversion went to an unordered_map here).
  constexpr uint32_t kNone = ~0u;
  std::vector<uint32_t> first_of(om.n_vertices(), kNone), next;
  std::vector<Key> keys;
  keys.reserve(om.n_vertices() * 2), next.reserve(om.n_vertices() * 2);
  std::vector<OpenMesh::HalfedgeHandle> hs;
  const size_t n_faces = faces.empty() ? om.n_faces() : faces.size();
  for (size_t i = 0; i < n_faces; ++i) {
    const OpenMesh::FaceHandle f(faces.empty() ? static_cast<int>(i) : faces[i]);
    hs.clear();
    for (auto h : om.fh_range(f)) hs.push_back(h);
    va.extra_triangles += hs.size() - 3;
    // The face's normal, for corners whose normal is zero (glTF's NORMAL must be unit length).
    Vec3d fn = newell_normal(om, f);
    if (fn.norm() > 0) fn /= fn.norm();
    else fn = Vec3d(0, 0, 1);
    std::vector<uint32_t> corner(hs.size());
    for (size_t c = 0; c < hs.size(); ++c) {
      const auto h = hs[c];
      const auto v = om.to_vertex_handle(h);
      Key k{v.idx(), {0, 0}, {0, 0, 0}, corner_src.empty() ? -1 : corner_src[static_cast<size_t>(h.idx())]};
      if (has_uv) {
        const Vec2d t = om.texcoord2D(h);
        k.t[0] = static_cast<float>(t[0]), k.t[1] = static_cast<float>(1.0 - t[1]);
      }
      if (has_n) {
        Vec3d n = a.corner_normals ? om.normal(h) : om.normal(v);
        const double len = n.norm();
        n = len > 0 && std::isfinite(len) ? n / len : fn;
        for (int d = 0; d < 3; ++d) k.n[d] = static_cast<float>(n[d]);
      }
      uint32_t found = first_of[static_cast<size_t>(k.v)];
      while (found != kNone && !(keys[found] == k)) found = next[found];
      if (found == kNone) {
        found = static_cast<uint32_t>(va.vertices);
        keys.push_back(k);
        next.push_back(first_of[static_cast<size_t>(k.v)]);
        first_of[static_cast<size_t>(k.v)] = found;
        ++va.vertices;
        va.src.push_back(k.src);
        const Vec3d p = om.point(v);
        for (int d = 0; d < 3; ++d) va.pos.push_back(static_cast<float>(p[d]));
        if (has_uv) va.uv.push_back(k.t[0]), va.uv.push_back(k.t[1]);
        if (has_n) va.nrm.insert(va.nrm.end(), k.n, k.n + 3);
        if (va.col_comps) {
          const Vec4uc cc = om.color(v);
          for (int d = 0; d < va.col_comps; ++d) va.col.push_back(cc[d]);
        }
      }
      corner[c] = found;
    }
    for (size_t c = 1; c + 1 < hs.size(); ++c) va.idx.insert(va.idx.end(), {corner[0], corner[c], corner[c + 1]});
  }
  return va;
}

void minmax(const std::vector<float>& v, int comps, json& acc) {
  json lo = json::array(), hi = json::array();
  for (int c = 0; c < comps; ++c) {
    float a = HUGE_VALF, b = -HUGE_VALF;
    for (size_t i = c; i < v.size(); i += comps) a = std::min(a, v[i]), b = std::max(b, v[i]);
    lo.push_back(a), hi.push_back(b);
  }
  acc["min"] = lo, acc["max"] = hi;
}

struct Output {
  std::vector<json> views, accessors;  // new ones; refs to them are stored as -(k + 1) until the final remap
  std::vector<std::string> view_bytes;
  long add_view(std::string bytes, int target) {
    json v = {{"buffer", 0}, {"byteLength", bytes.size()}};
    if (target) v["target"] = target;
    views.push_back(v);
    view_bytes.push_back(std::move(bytes));
    return -static_cast<long>(views.size());
  }
  // An accessor of `n` elements given as bytes, `element` bytes each (padded to 4 for vertex attributes).
  long add_elements(const std::string& elements, size_t element, size_t n, const json& like) {
    const size_t stride = (element + 3) / 4 * 4;
    std::string bytes(n * stride, '\0');
    for (size_t i = 0; i < n; ++i) std::memcpy(&bytes[i * stride], elements.data() + i * element, element);
    const long view = add_view(std::move(bytes), kArrayBuffer);
    if (stride != element) views.back()["byteStride"] = stride;
    json a = {{"bufferView", view}, {"componentType", like["componentType"]}, {"count", n}, {"type", like["type"]}};
    if (like.value("normalized", false)) a["normalized"] = true;
    return add_accessor(std::move(a));
  }
  long add_accessor(json a) {
    accessors.push_back(std::move(a));
    return -static_cast<long>(accessors.size());
  }
  template <class T>
  long add_plain(const std::vector<T>& data, int comps, int component_type, const char* type, int target, bool normalized,
                 bool bounds) {
    // Vertex attributes start on 4-byte boundaries (glTF 3.6.2.4): elements of 3 bytes (RGB colours) are padded
    // to a stride of 4.
    const size_t element = static_cast<size_t>(comps) * sizeof(T);
    const size_t stride = target == kArrayBuffer ? (element + 3) / 4 * 4 : element;
    std::string bytes;
    if (stride == element) {
      bytes.assign(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(T));
    } else {
      const size_t n = data.size() / static_cast<size_t>(comps);
      bytes.assign(n * stride, '\0');
      for (size_t i = 0; i < n; ++i) std::memcpy(&bytes[i * stride], &data[i * static_cast<size_t>(comps)], element);
    }
    const long view = add_view(std::move(bytes), target);
    if (stride != element) views.back()["byteStride"] = stride;
    json a = {{"bufferView", view}, {"componentType", component_type},
              {"count", data.size() / static_cast<size_t>(comps)}, {"type", type}};
    if (normalized) a["normalized"] = true;
    if constexpr (std::is_same_v<T, float>)
      if (bounds) minmax(data, comps, a);
    return add_accessor(std::move(a));
  }
};

// The primitive compressed with KHR_draco_mesh_compression: accessors without buffer views (counts and POSITION's
// bounds from the decoded data, as a decoder will see it) and the extension naming the Draco attribute ids.
void write_draco(const VertexArrays& va, const std::string& path, const std::string& what, const WriteOptions& opt,
                 Output& out, json& prim_attrs, json& prim, WriteReport& report) {
  draco::Mesh dm;
  dm.set_num_points(static_cast<uint32_t>(va.vertices));
  auto add = [&](draco::GeometryAttribute::Type type, int comps, draco::DataType dt, bool normalized, const void* data,
                 size_t elem_bytes) {
    draco::GeometryAttribute ga;
    ga.Init(type, nullptr, static_cast<uint8_t>(comps), dt, normalized, static_cast<int64_t>(elem_bytes), 0);
    const int id = dm.AddAttribute(ga, true, static_cast<uint32_t>(va.vertices));
    for (uint32_t i = 0; i < va.vertices; ++i)
      dm.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(i), static_cast<const char*>(data) + i * elem_bytes);
    return id;
  };
  const int pid = add(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32, false, va.pos.data(), 12);
  const int nid = va.nrm.empty() ? -1 : add(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32, false, va.nrm.data(), 12);
  const int tid = va.uv.empty() ? -1 : add(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32, false, va.uv.data(), 8);
  const int cid = va.col_comps ? add(draco::GeometryAttribute::COLOR, va.col_comps, draco::DT_UINT8, true, va.col.data(),
                                     static_cast<size_t>(va.col_comps)) : -1;
  for (size_t t = 0; t < va.idx.size(); t += 3)
    dm.AddFace({draco::PointIndex(va.idx[t]), draco::PointIndex(va.idx[t + 1]), draco::PointIndex(va.idx[t + 2])});
  draco::Encoder enc;
  configure_draco_encoder(enc, opt);
  draco::EncoderBuffer buf;
  const draco::Status st = enc.EncodeMeshToBuffer(dm, &buf);
  if (!st.ok()) throw MeshError(path, what + ": Draco encoding failed: " + st.error_msg_string());
  draco::DecoderBuffer db;
  db.Init(buf.data(), buf.size());
  draco::Decoder dec;
  auto decoded = dec.DecodeMeshFromBuffer(&db);
  if (!decoded.ok()) throw MeshError(path, what + ": Draco could not decode what it encoded: " + decoded.status().error_msg_string());
  const draco::Mesh& back = *decoded.value();
  const size_t points = back.num_points();
  json ext = {{"bufferView", out.add_view(std::string(buf.data(), buf.size()), 0)}, {"attributes", json::object()}};
  auto accessor = [&](int id, const char* semantic, int comps, const char* type, int ctype, bool normalized) {
    const draco::PointAttribute* pa = back.GetAttributeByUniqueId(dm.attribute(id)->unique_id());
    if (!pa) throw MeshError(path, what + ": Draco dropped the " + std::string(semantic) + " attribute");
    json a = {{"componentType", ctype}, {"count", points}, {"type", type}};
    if (normalized) a["normalized"] = true;
    if (id == pid) {
      std::vector<float> p(points * 3);
      for (draco::PointIndex i(0); i < static_cast<uint32_t>(points); ++i) pa->ConvertValue<float>(pa->mapped_index(i), 3, &p[3 * i.value()]);
      minmax(p, 3, a);
      double err = 0;  // quantization moves every position by at most half a step of the box / 2^bits
      if (opt.draco_position_bits > 0) {
        json lo = a["min"], hi = a["max"];
        for (int d = 0; d < 3; ++d) err = std::max(err, (hi[d].get<double>() - lo[d].get<double>()) / (std::ldexp(1.0, opt.draco_position_bits) - 1) / 2);
      }
      report.max_position_error = std::max(report.max_position_error, err * std::sqrt(3.0));
    }
    (void)comps;
    prim_attrs[semantic] = out.add_accessor(std::move(a));
    ext["attributes"][semantic] = pa->unique_id();
  };
  accessor(pid, "POSITION", 3, "VEC3", kFloat, false);
  if (nid >= 0) accessor(nid, "NORMAL", 3, "VEC3", kFloat, false);
  if (tid >= 0) accessor(tid, "TEXCOORD_0", 2, "VEC2", kFloat, false);
  if (cid >= 0) accessor(cid, "COLOR_0", va.col_comps, va.col_comps == 4 ? "VEC4" : "VEC3", kUnsignedByte, true);
  prim["indices"] = out.add_accessor({{"componentType", kUnsignedInt}, {"count", static_cast<size_t>(back.num_faces()) * 3}, {"type", "SCALAR"}});
  prim["extensions"]["KHR_draco_mesh_compression"] = ext;
}

// Accessor references of the places compaction knows, through `f(json& ref)`.
template <class F>
void for_each_accessor_ref(json& j, F f) {
  if (j.contains("meshes"))
    for (auto& m : j["meshes"])
      if (m.contains("primitives"))
        for (auto& p : m["primitives"]) {
          if (p.contains("attributes"))
            for (auto& [k, v] : p["attributes"].items()) f(v);
          if (p.contains("indices")) f(p["indices"]);
          if (p.contains("targets") && p["targets"].is_array())
            for (auto& t : p["targets"])
              if (t.is_object())
                for (auto& [k, v] : t.items()) f(v);
        }
  if (j.contains("skins"))
    for (auto& s : j["skins"])
      if (s.contains("inverseBindMatrices")) f(s["inverseBindMatrices"]);
  if (j.contains("animations"))
    for (auto& a : j["animations"])
      if (a.contains("samplers"))
        for (auto& s : a["samplers"]) {
          if (s.contains("input")) f(s["input"]);
          if (s.contains("output")) f(s["output"]);
        }
}

std::string percent_encode_path(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == ' ' || c == '%' || c == '#' || c == '?' || c < 0x20) {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", c);
      out += b;
    } else {
      out.push_back(static_cast<char>(c));
    }
  }
  return out;
}

// Every accessor and buffer view reference the assembler will remap must name one that exists: the reader checks
// the primitives it models; skins, animations, images and unused accessors are checked here, before any change.
void check_references(const Document& d, json& j) {
  const size_t n_acc = d.count("accessors"), n_view = d.count("bufferViews");
  for_each_accessor_ref(j, [&](json& r) {
    if (!r.is_number_integer() || r.get<long long>() < 0 || static_cast<unsigned long long>(r.get<long long>()) >= n_acc)
      d.fail("a reference to accessor " + r.dump() + ", which does not exist (there are " + std::to_string(n_acc) + ")");
  });
  auto view = [&](const json& o, const std::string& what) {
    if (!o.is_object() || !o.contains("bufferView")) return;
    const json& r = o["bufferView"];
    if (!r.is_number_integer() || r.get<long long>() < 0 || static_cast<unsigned long long>(r.get<long long>()) >= n_view)
      d.fail(what + " refers to buffer view " + r.dump() + ", which does not exist (there are " + std::to_string(n_view) + ")");
  };
  for (size_t a = 0; a < n_acc; ++a) {
    const json& acc = j["accessors"][a];
    view(acc, "accessor " + std::to_string(a));
    if (acc.is_object() && acc.contains("sparse") && acc["sparse"].is_object())
      for (const char* part : {"indices", "values"})
        if (acc["sparse"].contains(part)) view(acc["sparse"][part], "accessor " + std::to_string(a) + " sparse " + part);
  }
  for (size_t i = 0; i < d.count("images"); ++i) view(j["images"][i], "image " + std::to_string(i));
  if (j.contains("meshes"))
    for (const auto& m : j["meshes"])
      for (const auto& p : m["primitives"])
        if (p.contains("extensions") && p["extensions"].is_object() && p["extensions"].contains("KHR_draco_mesh_compression"))
          view(p["extensions"]["KHR_draco_mesh_compression"], "KHR_draco_mesh_compression");
}

}  // namespace

Written assemble(const Document& d, const std::vector<GltfPrimitive>& prims, const std::vector<Rewrite>& rewrite,
                 const std::string& path, const WriteOptions& opt, WriteReport& report) {
  json j = d.j;
  check_references(d, j);
  Output out;
  std::set<std::string> dropped;
  bool any_draco = false;
  for (size_t i = 0; i < prims.size(); ++i) {
    const GltfPrimitive& g = prims[i];
    json& prim = j["meshes"][static_cast<size_t>(g.mesh)]["primitives"][static_cast<size_t>(g.primitive)];
    if (!rewrite[i]) {
      report.vertices_written += g.vertices, report.faces_written += g.triangles;
      any_draco |= g.draco;
      continue;
    }
    const Mesh& m = *rewrite[i].mesh;
    // Attributes texmap does not model (skin joints and weights, further UV sets and colours) are carried per vertex
    // from the input's vertex of each corner, when the mesh still has the primitive's faces (projected or bumped,
    // not refined). TANGENT is not: the new UVs or normals make the old tangents wrong.
    std::vector<std::string> extras;
    for (const std::string& a : g.attributes)
      if (a != "POSITION" && a != "NORMAL" && a != "TEXCOORD_0" && a != "COLOR_0" && a != "TANGENT") extras.push_back(a);
    const std::vector<int64_t> src = extras.empty() ? std::vector<int64_t>() : corner_sources(d, g, m);
    // Draco here carries the four attributes texmap models: a primitive whose others can be carried is written
    // plain rather than compressed without them.
    const bool draco_here = opt.gltf_draco && src.empty();
    if (opt.gltf_draco && !draco_here)
      report.notes.push_back(g.label() + ": written without Draco compression, which would drop its other attributes");
    const VertexArrays va = vertex_arrays(m, rewrite[i].faces, src);
    if (va.idx.empty()) throw MeshError(path, g.label() + ": the mesh has no faces to write");
    std::vector<std::pair<std::string, long>> carried;
    if (!src.empty()) {
      const json& old_attrs = d.j["meshes"][static_cast<size_t>(g.mesh)]["primitives"][static_cast<size_t>(g.primitive)]["attributes"];
      for (const std::string& a : extras) {
        const long acc = old_attrs[a].get<long>();
        const json& like = d.j["accessors"][static_cast<size_t>(acc)];
        const int comps = d.accessor_components(acc);
        const long ctype = get_index(d, like, "componentType", -1, "accessor " + std::to_string(acc));
        const std::vector<double> values = d.read(acc, comps, g.label() + " " + a);
        if (values.size() / static_cast<size_t>(comps) != g.vertices)
          throw MeshError(d.path, g.label() + ": attribute " + a + " (accessor " + std::to_string(acc) + ") has " +
                                      std::to_string(values.size() / static_cast<size_t>(comps)) + " elements, POSITION has " +
                                      std::to_string(g.vertices) + " (glTF asks the same count)");
        const size_t size = ctype == 5126 || ctype == 5125 ? 4 : (ctype == 5122 || ctype == 5123 ? 2 : 1);
        const size_t element = size * static_cast<size_t>(comps);
        std::string bytes(va.vertices * element, '\0');
        const bool normalized = like.value("normalized", false);
        for (size_t v = 0; v < va.vertices; ++v)
          for (int c = 0; c < comps; ++c) {
            const double x = values[static_cast<size_t>(va.src[v]) * static_cast<size_t>(comps) + static_cast<size_t>(c)];
            char* out_at = &bytes[v * element + static_cast<size_t>(c) * size];
            // Back to the stored type exactly (normalized integers were read as k / max).
            auto put = [&](auto t) { std::memcpy(out_at, &t, sizeof t); };
            const double scale = !normalized ? 1.0 : ctype == 5121 ? 255.0 : ctype == 5123 ? 65535.0 : ctype == 5120 ? 127.0 : 32767.0;
            const double k = std::round(x * scale);
            switch (ctype) {
              case 5120: put(static_cast<int8_t>(k)); break;
              case 5121: put(static_cast<uint8_t>(k)); break;
              case 5122: put(static_cast<int16_t>(k)); break;
              case 5123: put(static_cast<uint16_t>(k)); break;
              case 5125: put(static_cast<uint32_t>(k)); break;
              default: put(static_cast<float>(x)); break;
            }
          }
        carried.push_back({a, out.add_elements(bytes, element, va.vertices, like)});
      }
    }
    for (const std::string& a : g.attributes)
      if (a != "POSITION" && !(a == "NORMAL" && !va.nrm.empty()) && !(a == "TEXCOORD_0" && !va.uv.empty()) &&
          !(a == "COLOR_0" && va.col_comps) && std::none_of(carried.begin(), carried.end(), [&](const auto& c) { return c.first == a; }))
        dropped.insert(a);
    if (prim.contains("targets")) dropped.insert("morph targets");
    prim.erase("targets");
    prim["mode"] = 4;
    if (prim.contains("extensions") && prim["extensions"].is_object()) prim["extensions"].erase("KHR_draco_mesh_compression");
    json attrs = json::object();
    if (draco_here) {
      write_draco(va, path, g.label(), opt, out, attrs, prim, report);
      any_draco = true;
    } else {
      attrs["POSITION"] = out.add_plain(va.pos, 3, kFloat, "VEC3", kArrayBuffer, false, true);
      if (!va.nrm.empty()) attrs["NORMAL"] = out.add_plain(va.nrm, 3, kFloat, "VEC3", kArrayBuffer, false, false);
      if (!va.uv.empty()) attrs["TEXCOORD_0"] = out.add_plain(va.uv, 2, kFloat, "VEC2", kArrayBuffer, false, false);
      if (va.col_comps)
        attrs["COLOR_0"] = out.add_plain(va.col, va.col_comps, kUnsignedByte, va.col_comps == 4 ? "VEC4" : "VEC3", kArrayBuffer, true, false);
      prim["indices"] = out.add_plain(va.idx, 1, kUnsignedInt, "SCALAR", kElementArrayBuffer, false, false);
    }
    for (const auto& [name, ref] : carried) attrs[name] = ref;
    // A skin needs its mesh's joints: where they could not be carried (faces split), the nodes instancing the mesh
    // are written without their skin, static in their bind pose, and said.
    if (std::find(g.attributes.begin(), g.attributes.end(), "JOINTS_0") != g.attributes.end() && !attrs.contains("JOINTS_0") &&
        j.contains("nodes"))
      for (auto& node : j["nodes"])
        if (node.is_object() && node.value("mesh", -1) == g.mesh && node.contains("skin")) {
          node.erase("skin");
          report.notes.push_back(g.label() + ": its faces were split, so its skin weights could not be carried: node '" +
                                 node.value("name", std::string("?")) + "' is written without its skin");
        }
    if (prim.contains("extensions") && prim["extensions"].is_object() && prim["extensions"].empty()) prim.erase("extensions");
    prim["attributes"] = attrs;
    report.vertices_written += va.vertices;
    report.faces_written += va.idx.size() / 3;
    report.faces_triangulated += va.extra_triangles;
  }
  if (!dropped.empty()) {
    std::string list;
    for (const auto& s : dropped) list += (list.empty() ? "" : ", ") + s;
    report.notes.push_back("attributes texmap does not model were dropped from the primitives it rewrote: " + list +
                           (dropped.count("TANGENT") ? " (TANGENT: the new UVs or normals made it wrong; consumers compute "
                                                       "MikkTSpace tangents where a primitive has none, as glTF asks)" : ""));
  }

  // Which of the input's accessors and buffer views are still referenced (all of them when an extension might
  // reference one where compaction does not look).
  const bool safe = compaction_safe(j);
  const size_t n_acc = d.count("accessors"), n_view = d.count("bufferViews");
  std::vector<char> acc_used(n_acc, safe ? 0 : 1), view_used(n_view, safe ? 0 : 1);
  for_each_accessor_ref(j, [&](json& r) {
    if (r.is_number_integer() && r.get<long>() >= 0 && static_cast<size_t>(r.get<long>()) < n_acc) acc_used[r.get<size_t>()] = 1;
  });
  auto mark_view = [&](const json& o, const char* key) {
    if (o.is_object() && o.contains(key) && o[key].is_number_integer() && o[key].get<long>() >= 0 &&
        static_cast<size_t>(o[key].get<long>()) < n_view)
      view_used[o[key].get<size_t>()] = 1;
  };
  for (size_t a = 0; a < n_acc; ++a)
    if (acc_used[a]) {
      const json& acc = d.j["accessors"][a];
      mark_view(acc, "bufferView");
      if (acc.contains("sparse") && acc["sparse"].is_object()) {
        if (acc["sparse"].contains("indices")) mark_view(acc["sparse"]["indices"], "bufferView");
        if (acc["sparse"].contains("values")) mark_view(acc["sparse"]["values"], "bufferView");
      }
    }
  if (j.contains("images"))
    for (const auto& im : j["images"]) mark_view(im, "bufferView");
  if (j.contains("meshes"))
    for (const auto& m : j["meshes"])
      for (const auto& p : m["primitives"])
        if (p.contains("extensions") && p["extensions"].contains("KHR_draco_mesh_compression"))
          mark_view(p["extensions"]["KHR_draco_mesh_compression"], "bufferView");

  Written w;
  std::vector<long> view_map(n_view, -1), acc_map(n_acc, -1);
  json views = json::array(), accessors = json::array();
  auto append = [&](std::string_view bytes) {
    while (w.bin.size() % 4) w.bin.push_back('\0');
    const size_t at = w.bin.size();
    w.bin.append(bytes.data(), bytes.size());
    return at;
  };
  for (size_t v = 0; v < n_view; ++v) {
    if (!view_used[v]) continue;
    json view = d.j["bufferViews"][v];
    view["buffer"] = 0;
    view["byteOffset"] = append(d.view_bytes(static_cast<long>(v)));
    view_map[v] = static_cast<long>(views.size());
    views.push_back(view);
  }
  const long first_new_view = static_cast<long>(views.size());
  for (size_t k = 0; k < out.views.size(); ++k) {
    json view = out.views[k];
    view["byteOffset"] = append(out.view_bytes[k]);
    views.push_back(view);
  }
  auto remap_view = [&](json& o) {
    if (!o.is_object() || !o.contains("bufferView") || !o["bufferView"].is_number_integer()) return;
    const long r = o["bufferView"].get<long>();
    o["bufferView"] = r < 0 ? first_new_view + (-r - 1) : view_map[static_cast<size_t>(r)];
  };
  for (size_t a = 0; a < n_acc; ++a) {
    if (!acc_used[a]) continue;
    json acc = d.j["accessors"][a];
    remap_view(acc);
    if (acc.contains("sparse") && acc["sparse"].is_object()) {
      if (acc["sparse"].contains("indices")) remap_view(acc["sparse"]["indices"]);
      if (acc["sparse"].contains("values")) remap_view(acc["sparse"]["values"]);
    }
    acc_map[a] = static_cast<long>(accessors.size());
    accessors.push_back(acc);
  }
  const long first_new_acc = static_cast<long>(accessors.size());
  for (json acc : out.accessors) {
    remap_view(acc);
    accessors.push_back(acc);
  }
  for_each_accessor_ref(j, [&](json& r) {
    if (!r.is_number_integer()) return;
    const long v = r.get<long>();
    r = v < 0 ? first_new_acc + (-v - 1) : acc_map[static_cast<size_t>(v)];
  });
  if (j.contains("images"))
    for (auto& im : j["images"]) remap_view(im);
  if (j.contains("meshes"))
    for (auto& m : j["meshes"])
      for (auto& p : m["primitives"])
        if (p.contains("extensions") && p["extensions"].contains("KHR_draco_mesh_compression"))
          remap_view(p["extensions"]["KHR_draco_mesh_compression"]);
  // A GLB carries its images in its binary chunk: an image embedded as a data URI (a .gltf's) moves there as a buffer
  // view with its media type (the validator's DATA_URI_GLB otherwise).
  if (gltf_buffer_path(path).empty() && j.contains("images"))
    for (auto& im : j["images"]) {
      const std::string uri = get_string(im, "uri");
      std::string bytes;
      if (uri.rfind("data:", 0) != 0 || uri.find(';') == std::string::npos || !decode_data_uri(uri, bytes)) continue;
      const std::string mime = uri.substr(5, uri.find(';') - 5);
      if (mime.empty()) continue;
      const size_t at = append(bytes);
      im.erase("uri");
      im["bufferView"] = views.size();
      im["mimeType"] = mime;
      views.push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", bytes.size()}});
    }
  if (accessors.empty()) j.erase("accessors");
  else j["accessors"] = accessors;
  while (w.bin.size() % 4) w.bin.push_back('\0');
  if (views.empty()) {
    j.erase("bufferViews"), j.erase("buffers");
  } else {
    j["bufferViews"] = views;
    json buffer = {{"byteLength", w.bin.size()}};
    const std::string bin_path = gltf_buffer_path(path);
    if (!bin_path.empty()) buffer["uri"] = percent_encode_path(std::filesystem::path(bin_path).filename().string());
    j["buffers"] = json::array({buffer});
  }

  // Image files stay where they are: their URIs, relative to the input's folder, become relative to the output's.
  namespace fs = std::filesystem;
  const fs::path in_dir = fs::absolute(fs::path(d.path)).parent_path().lexically_normal();
  const fs::path out_dir = fs::absolute(fs::path(path)).parent_path().lexically_normal();
  if (j.contains("images") && in_dir != out_dir)
    for (auto& im : j["images"]) {
      const std::string uri = get_string(im, "uri");
      if (uri.empty() || uri.rfind("data:", 0) == 0 || uri.find("://") != std::string::npos) continue;
      im["uri"] = percent_encode_path((in_dir / percent_decode(uri)).lexically_normal().lexically_relative(out_dir).generic_string());
    }

  // KHR_draco_mesh_compression is used (and required) exactly when a primitive still carries it.
  for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
    json names = j.contains(list) && j[list].is_array() ? j[list] : json::array();
    json kept = json::array();
    for (const auto& e : names)
      if (e != "KHR_draco_mesh_compression") kept.push_back(e);
    if (any_draco) kept.push_back("KHR_draco_mesh_compression");
    if (kept.empty()) j.erase(list);
    else j[list] = kept;
  }
  w.json_text = j.dump(gltf_buffer_path(path).empty() ? -1 : 2);
  return w;
}

}  // namespace texmap::gltf
