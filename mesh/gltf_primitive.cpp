#include "gltf_primitive.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace texmap::gltf {
namespace {

struct PositionKey {
  uint64_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint64_t b : k.bits) h = (h ^ b) * 1099511628211ull, h ^= h >> 29;
    return static_cast<size_t>(h);
  }
};

PositionKey key_of(const double* p) {
  PositionKey k;
  for (int i = 0; i < 3; ++i) {
    const double v = p[i] == 0 ? 0.0 : p[i];  // -0 and +0 are one position
    std::memcpy(&k.bits[i], &v, 8);
  }
  return k;
}

unsigned char to_byte(double v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// One soup vertex per distinct position (bitwise; -0 = +0), numbered by first appearance: the soup vertex of each
// glTF vertex, and in `first` the glTF vertex each soup vertex first appeared as.
std::vector<uint32_t> weld_positions(const std::vector<double>& pos, std::vector<uint32_t>& first) {
  const size_t n = pos.size() / 3;
  std::unordered_map<PositionKey, uint32_t, PositionHash> weld;
  weld.reserve(n);
  std::vector<uint32_t> vertex_of(n);
  first.clear();
  for (size_t i = 0; i < n; ++i) {
    const auto [it, fresh] = weld.emplace(key_of(&pos[3 * i]), static_cast<uint32_t>(first.size()));
    if (fresh) first.push_back(static_cast<uint32_t>(i));
    vertex_of[i] = it->second;
  }
  return vertex_of;
}

// The primitive's triangles as glTF vertex indices (strips and fans unrolled, the winding kept).
std::vector<std::array<uint32_t, 3>> triangles_of(const Document& d, const json& prim, size_t n, const std::string& what) {
  std::vector<uint32_t> idx;
  const long indices = get_index(d, prim, "indices", -1, what);
  if (indices >= 0) {
    idx = d.read_indices(indices, n, what + " indices");
  } else {
    idx.resize(n);
    for (size_t i = 0; i < n; ++i) idx[i] = static_cast<uint32_t>(i);
  }
  const long mode = get_index(d, prim, "mode", 4, what);
  std::vector<std::array<uint32_t, 3>> tris;
  if (mode == 4) {
    for (size_t k = 0; k + 2 < idx.size(); k += 3) tris.push_back({idx[k], idx[k + 1], idx[k + 2]});
  } else if (mode == 5) {  // strip: every other triangle reversed to keep the winding
    for (size_t k = 0; k + 2 < idx.size(); ++k)
      tris.push_back(k % 2 == 0 ? std::array<uint32_t, 3>{idx[k], idx[k + 1], idx[k + 2]}
                                : std::array<uint32_t, 3>{idx[k + 1], idx[k], idx[k + 2]});
  } else {  // fan
    for (size_t k = 1; k + 1 < idx.size(); ++k) tris.push_back({idx[0], idx[k], idx[k + 1]});
  }
  return tris;
}

}  // namespace

std::vector<int64_t> corner_sources(const Document& d, const GltfPrimitive& g, const Mesh& mesh) {
  if (g.draco) return {};
  const json& prim = d.j["meshes"][static_cast<size_t>(g.mesh)]["primitives"][static_cast<size_t>(g.primitive)];
  const std::vector<double> pos = d.read(prim["attributes"]["POSITION"].get<long>(), 3, g.label() + " POSITION");
  const size_t n = pos.size() / 3;
  std::vector<uint32_t> first;
  const std::vector<uint32_t> vertex_of = weld_positions(pos, first);  // as primitive_soup welds them
  const auto tris = triangles_of(d, prim, n, g.label());
  const PolyMesh& om = mesh.om;
  if (om.n_faces() != tris.size()) return {};  // faces were split or dropped: no corner has one source
  std::vector<int64_t> src(om.n_halfedges(), -1);
  for (auto f : om.faces()) {
    const auto& t = tris[static_cast<size_t>(f.idx())];
    int corners = 0;
    for (auto h : om.fh_range(f)) {
      const int v = om.to_vertex_handle(h).idx();
      const int sv = mesh.source_vertex.empty() ? v : mesh.source_vertex[static_cast<size_t>(v)];
      int64_t found = -1;
      for (uint32_t gv : t)
        if (static_cast<int>(vertex_of[gv]) == sv) found = gv;
      if (found < 0) return {};  // not the primitive's face any more
      src[static_cast<size_t>(h.idx())] = found;
      ++corners;
    }
    if (corners != 3) return {};
  }
  return src;
}

MeshSoup primitive_soup(const Document& d, const GltfPrimitive& g, Warnings& warnings) {
  const json& prim = d.j["meshes"][static_cast<size_t>(g.mesh)]["primitives"][static_cast<size_t>(g.primitive)];
  const std::string what = g.label();
  const std::string name = d.path + " (" + what + ")";
  if (g.draco) {
    const json& ext = prim["extensions"]["KHR_draco_mesh_compression"];
    if (!ext.is_object()) d.fail(what + ": KHR_draco_mesh_compression is not an object");
    const long view = get_index(d, ext, "bufferView", -1, what + " KHR_draco_mesh_compression");
    if (view < 0) d.fail(what + ": KHR_draco_mesh_compression has no bufferView");
    MeshSoup s = decode_drc_limited(name, d.view_bytes(view), warnings);
    s.file = name;
    for (Vec2d& t : s.uv_pool) t[1] = 1.0 - t[1];  // Draco holds the accessors' values: glTF's v, down from the top
    return s;
  }
  const json& attrs = prim["attributes"];
  const std::vector<double> pos = d.read(attrs["POSITION"].get<long>(), 3, what + " POSITION");
  const size_t n = pos.size() / 3;
  std::vector<double> uv, nrm, col;
  int col_comps = 0;
  if (attrs.contains("TEXCOORD_0")) uv = d.read(attrs["TEXCOORD_0"].get<long>(), 2, what + " TEXCOORD_0");
  if (attrs.contains("NORMAL")) nrm = d.read(attrs["NORMAL"].get<long>(), 3, what + " NORMAL");
  if (attrs.contains("COLOR_0")) {
    const long a = attrs["COLOR_0"].get<long>();
    col_comps = d.accessor_components(a);
    if (col_comps != 3 && col_comps != 4) d.fail(what + " COLOR_0 (accessor " + std::to_string(a) + ") is neither VEC3 nor VEC4");
    col = d.read(a, col_comps, what + " COLOR_0");
  }
  for (const auto* v : {&uv, &nrm})
    if (!v->empty() && v->size() / (v == &uv ? 2 : 3) != n)
      d.fail(what + ": its attributes have different counts (POSITION has " + std::to_string(n) + ")");
  if (!col.empty() && col.size() / static_cast<size_t>(col_comps) != n)
    d.fail(what + ": COLOR_0 has a different count from POSITION's " + std::to_string(n));

  const std::vector<std::array<uint32_t, 3>> tris = triangles_of(d, prim, n, what);

  MeshSoup s;
  s.file = name;
  std::vector<uint32_t> color_source;  // the first glTF vertex of each soup vertex: its position and colour
  const std::vector<uint32_t> vertex_of = weld_positions(pos, color_source);
  for (uint32_t i : color_source) s.positions.push_back(Vec3d(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]));
  size_t color_conflicts = 0;
  if (!col.empty())
    for (size_t i = 0; i < n; ++i) {
      const uint32_t j = color_source[vertex_of[i]];
      for (int c = 0; c < col_comps; ++c)
        if (to_byte(col[i * col_comps + c]) != to_byte(col[j * col_comps + c])) {
          ++color_conflicts;
          break;
        }
    }
  if (!col.empty()) {
    s.color_alpha = col_comps == 4;
    s.colors.resize(s.positions.size());
    for (size_t v = 0; v < s.positions.size(); ++v) {
      const size_t i = color_source[v];
      s.colors[v] = Vec4uc(to_byte(col[i * col_comps]), to_byte(col[i * col_comps + 1]), to_byte(col[i * col_comps + 2]),
                           col_comps == 4 ? to_byte(col[i * col_comps + 3]) : 255);
    }
    if (color_conflicts > 0)
      warnings.add(name, std::to_string(color_conflicts) + " vertices share a position with another of a different COLOR_0: "
                              "texmap keeps one colour per position (the first)");
  }
  if (!uv.empty()) {
    s.uv_pool.resize(n);
    for (size_t i = 0; i < n; ++i) s.uv_pool[i] = Vec2d(uv[2 * i], 1.0 - uv[2 * i + 1]);
  }
  if (!nrm.empty()) {
    s.normal_pool.resize(n);
    for (size_t i = 0; i < n; ++i) s.normal_pool[i] = Vec3d(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
  }
  s.corner_vertex.reserve(tris.size() * 3);
  for (const auto& t : tris) {
    for (uint32_t i : t) {
      s.corner_vertex.push_back(vertex_of[i]);
      if (!uv.empty()) s.corner_uv.push_back(i);
      if (!nrm.empty()) s.corner_normal.push_back(i);
    }
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  }
  return s;
}

void append_transformed(MeshSoup& all, const MeshSoup& part, const std::array<double, 16>& m, bool any_uv,
                        bool any_normal, bool any_color) {
  const size_t v0 = all.positions.size(), t0 = all.uv_pool.size(), n0 = all.normal_pool.size();
  for (const Vec3d& p : part.positions)
    all.positions.push_back(Vec3d(m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
                                  m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]));
  // Normals through the cofactor matrix (the inverse transpose times the determinant): no division, and a mirror's
  // negative determinant flips them back to the outside, as the reversed winding below does for the faces.
  const double a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], g = m[2], h = m[6], k = m[10];
  const double cof[9] = {e * k - f * h, f * g - d * k, d * h - e * g,   // row 0 of the cofactor matrix
                         c * h - b * k, a * k - c * g, b * g - a * h,   // row 1
                         b * f - c * e, c * d - a * f, a * e - b * d};  // row 2
  const double det = a * cof[0] + b * cof[1] + c * cof[2];
  const bool mirror = det < 0;
  for (const Vec3d& nn : part.normal_pool) {
    Vec3d r(cof[0] * nn[0] + cof[1] * nn[1] + cof[2] * nn[2], cof[3] * nn[0] + cof[4] * nn[1] + cof[5] * nn[2],
            cof[6] * nn[0] + cof[7] * nn[1] + cof[8] * nn[2]);
    if (mirror) r = -r;
    const double len = r.norm();
    all.normal_pool.push_back(len > 0 ? r / len : r);
  }
  all.uv_pool.insert(all.uv_pool.end(), part.uv_pool.begin(), part.uv_pool.end());
  if (any_color) {
    if (all.colors.size() < v0) all.colors.resize(v0, Vec4uc(255, 255, 255, 255));
    if (part.colors.empty()) all.colors.resize(v0 + part.positions.size(), Vec4uc(255, 255, 255, 255));
    else all.colors.insert(all.colors.end(), part.colors.begin(), part.colors.end());
    all.color_alpha |= part.color_alpha;
  }
  for (size_t face = 0; face + 1 < part.face_offsets.size(); ++face) {
    const uint32_t begin = part.face_offsets[face], end = part.face_offsets[face + 1];
    for (uint32_t q = 0; q < end - begin; ++q) {
      const uint32_t cn = mirror ? end - 1 - q : begin + q;
      all.corner_vertex.push_back(part.corner_vertex[cn] + static_cast<int64_t>(v0));
      if (any_uv) all.corner_uv.push_back(part.corner_uv.empty() || part.corner_uv[cn] < 0 ? -1 : part.corner_uv[cn] + static_cast<int64_t>(t0));
      if (any_normal)
        all.corner_normal.push_back(part.corner_normal.empty() || part.corner_normal[cn] < 0 ? -1 : part.corner_normal[cn] + static_cast<int64_t>(n0));
    }
    all.face_offsets.push_back(static_cast<uint32_t>(all.corner_vertex.size()));
  }
}

}  // namespace texmap::gltf
