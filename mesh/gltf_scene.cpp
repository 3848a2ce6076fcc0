#include "gltf_scene.h"

#include "atomic_file.h"
#include "gltf_document.h"
#include "gltf_primitive.h"
#include "utf8.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <map>
#include <set>

namespace texmap {

using gltf::json;

namespace {

using Matrix = std::array<double, 16>;  // column-major

Matrix identity() {
  Matrix m{};
  m[0] = m[5] = m[10] = m[15] = 1;
  return m;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix c{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[col * 4 + k];
      c[col * 4 + row] = s;
    }
  return c;
}

// A node's local matrix: `matrix`, or translation * rotation * scale.
Matrix local_matrix(const gltf::Document& d, const json& node, const std::string& what) {
  auto numbers = [&](const char* key, size_t n) -> std::vector<double> {
    const auto it = node.find(key);
    if (it == node.end()) return {};
    if (!it->is_array() || it->size() != n) d.fail(what + ": '" + key + "' is not an array of " + std::to_string(n) + " numbers");
    std::vector<double> v;
    for (const auto& x : *it) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) d.fail(what + ": '" + key + "' holds a value that is not a finite number");
      v.push_back(x.get<double>());
    }
    return v;
  };
  const std::vector<double> m = numbers("matrix", 16);
  if (!m.empty()) {
    Matrix out;
    std::copy(m.begin(), m.end(), out.begin());
    return out;
  }
  std::vector<double> t = numbers("translation", 3), r = numbers("rotation", 4), s = numbers("scale", 3);
  if (t.empty()) t = {0, 0, 0};
  if (r.empty()) r = {0, 0, 0, 1};
  if (s.empty()) s = {1, 1, 1};
  const double qn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  if (qn == 0) d.fail(what + ": rotation is the zero quaternion");
  const double x = r[0] / qn, y = r[1] / qn, z = r[2] / qn, w = r[3] / qn;
  const double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),   // column 0
                       2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),   // column 1
                       2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)};  // column 2
  Matrix out{};
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) out[col * 4 + row] = R[col * 3 + row] * s[col];
  out[12] = t[0], out[13] = t[1], out[14] = t[2], out[15] = 1;
  return out;
}

std::string node_name(const json& node, size_t index) {
  const std::string n = gltf::get_string(node, "name");
  return n.empty() ? "node " + std::to_string(index) : n;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

std::string GltfPrimitive::label() const {
  return (mesh_name.empty() ? "mesh " + std::to_string(mesh) : "mesh '" + mesh_name + "'") + " primitive " + std::to_string(primitive);
}

bool GltfPrimitive::named(const std::string& name) const {
  return name == mesh_name || std::find(nodes.begin(), nodes.end(), name) != nodes.end();
}

bool is_gltf_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

std::string gltf_buffer_path(const std::string& path) {
  if (lower_extension(path) != ".gltf") return "";
  std::filesystem::path p(path);
  return p.replace_extension(".bin").string();
}

std::vector<std::string> gltf_resources(const std::string& path) { return gltf::Document::resources(path); }

struct GltfScene::Impl {
  gltf::Document doc;
  std::vector<GltfPrimitive> prims;
  std::vector<gltf::Rewrite> replaced;
  std::vector<int> node_mesh;
  std::vector<int> roots;
  size_t skipped = 0;
};

GltfScene::GltfScene() : impl_(std::make_unique<Impl>()) {}
GltfScene::~GltfScene() = default;
GltfScene::GltfScene(GltfScene&&) noexcept = default;
GltfScene& GltfScene::operator=(GltfScene&&) noexcept = default;

const std::vector<GltfPrimitive>& GltfScene::primitives() const { return impl_->prims; }

GltfScene GltfScene::read(const std::string& path, Warnings& warnings) {
  try {
    return read_checked(path, warnings);
  } catch (const gltf::json::exception& e) {  // a member of an unexpected type that a check above did not catch
    throw MeshError(path, std::string("malformed glTF: ") + e.what());
  } catch (const std::out_of_range& e) {  // likewise, an index into a string or array no check foresaw
    throw MeshError(path, std::string("malformed glTF: ") + e.what());
  }
}

GltfScene GltfScene::read_checked(const std::string& path, Warnings& warnings) {
  GltfScene s;
  Impl& im = *s.impl_;
  im.doc = gltf::Document::load(path);
  const gltf::Document& d = im.doc;
  const json& j = d.j;
  const size_t n_nodes = d.count("nodes");
  // The default scene's nodes (or, with no scene, every node no other node names as a child), walked once each:
  // glTF's node hierarchy is a forest, and a node reached twice (a cycle, a shared child) is an error.
  std::vector<int> parent(n_nodes, -1);
  im.node_mesh.assign(n_nodes, -1);
  for (size_t n = 0; n < n_nodes; ++n) {
    const json& node = d.element("nodes", static_cast<long>(n));
    const std::string what = "node " + std::to_string(n);
    im.node_mesh[n] = static_cast<int>(gltf::get_index(d, node, "mesh", -1, what));
    if (im.node_mesh[n] >= 0) d.element("meshes", im.node_mesh[n]);
    const auto kids = node.find("children");
    if (kids == node.end()) continue;
    if (!kids->is_array()) d.fail(what + ": 'children' is not an array");
    for (const auto& k : *kids) {
      if (!k.is_number_integer() || k.get<long long>() < 0 || static_cast<size_t>(k.get<long long>()) >= n_nodes)
        d.fail(what + ": child " + k.dump() + " is not a node");
      const size_t c = static_cast<size_t>(k.get<long long>());
      if (parent[c] >= 0 || c == n) d.fail("node " + std::to_string(c) + " has two parents (or is its own)");
      parent[c] = static_cast<int>(n);
    }
  }
  if (d.count("scenes") > 0) {
    const long scene = gltf::get_index(d, j, "scene", 0, "the file");
    const json& sc = d.element("scenes", scene);
    const auto nodes = sc.find("nodes");
    if (nodes != sc.end()) {
      if (!nodes->is_array()) d.fail("scene " + std::to_string(scene) + ": 'nodes' is not an array");
      for (const auto& k : *nodes) {
        if (!k.is_number_integer() || k.get<long long>() < 0 || static_cast<size_t>(k.get<long long>()) >= n_nodes)
          d.fail("scene " + std::to_string(scene) + ": node " + k.dump() + " does not exist");
        im.roots.push_back(static_cast<int>(k.get<long long>()));
      }
    }
  } else {
    for (size_t n = 0; n < n_nodes; ++n)
      if (parent[n] < 0) im.roots.push_back(static_cast<int>(n));
  }
  std::vector<Matrix> world(n_nodes);
  std::vector<char> reached(n_nodes, 0);
  std::vector<std::pair<int, Matrix>> stack;
  for (int r : im.roots) stack.push_back({r, identity()});
  while (!stack.empty()) {
    auto [n, m] = stack.back();
    stack.pop_back();
    if (reached[n]) d.fail("node " + std::to_string(n) + " is reached twice from the scene (a cycle or a shared node)");
    reached[n] = 1;
    const json& node = j["nodes"][static_cast<size_t>(n)];
    world[n] = multiply(m, local_matrix(d, node, "node " + std::to_string(n)));
    const auto kids = node.find("children");
    if (kids != node.end())
      for (const auto& k : *kids) stack.push_back({static_cast<int>(k.get<long long>()), world[n]});
  }

  bool warned_points = false;
  for (size_t m = 0; m < d.count("meshes"); ++m) {
    const json& mesh = d.element("meshes", static_cast<long>(m));
    const auto prims = mesh.find("primitives");
    if (prims == mesh.end() || !prims->is_array() || prims->empty()) d.fail("mesh " + std::to_string(m) + " has no primitives");
    for (size_t p = 0; p < prims->size(); ++p) {
      GltfPrimitive g;
      g.mesh = static_cast<int>(m), g.primitive = static_cast<int>(p);
      g.mesh_name = gltf::get_string(mesh, "name");
      const json& prim = (*prims)[p];
      const std::string what = g.label();
      if (!prim.is_object()) d.fail(what + " is not an object");
      const long mode = gltf::get_index(d, prim, "mode", 4, what);
      if (mode > 6) d.fail(what + ": mode " + std::to_string(mode) + " is not a glTF primitive mode");
      if (mode < 4) {  // points and lines: kept in the file, no faces to map
        ++im.skipped;
        if (!warned_points) warnings.add(path, what + " holds points or lines (mode " + std::to_string(mode) + "): kept as they are, not mapped");
        warned_points = true;
        continue;
      }
      const auto attrs = prim.find("attributes");
      if (attrs == prim.end() || !attrs->is_object() || attrs->find("POSITION") == attrs->end())
        d.fail(what + " has no POSITION attribute");
      for (auto it = attrs->begin(); it != attrs->end(); ++it) {
        if (!it.value().is_number_integer()) d.fail(what + ": attribute " + it.key() + " is not an accessor index");
        d.element("accessors", it.value().get<long>());
        g.attributes.push_back(it.key());
      }
      g.vertices = d.accessor_count(gltf::get_index(d, *attrs, "POSITION", -1, what));
      const long indices = gltf::get_index(d, prim, "indices", -1, what);
      const size_t n_idx = indices >= 0 ? d.accessor_count(indices) : g.vertices;
      if (mode == 4 && n_idx % 3 != 0) d.fail(what + ": " + std::to_string(n_idx) + " indices is not a multiple of 3 (triangles)");
      g.triangles = mode == 4 ? n_idx / 3 : (n_idx >= 3 ? n_idx - 2 : 0);
      const auto ext = prim.find("extensions");
      g.draco = ext != prim.end() && ext->is_object() && ext->contains("KHR_draco_mesh_compression");
      g.material = static_cast<int>(gltf::get_index(d, prim, "material", -1, what));
      if (g.material >= 0) {
        g.material_name = gltf::get_string(d.element("materials", g.material), "name");
        if (g.material_name.empty()) g.material_name = "material " + std::to_string(g.material);
      }
      for (size_t n = 0; n < n_nodes; ++n)
        if (im.node_mesh[n] == static_cast<int>(m) && reached[n]) {
          g.nodes.push_back(node_name(j["nodes"][n], n));
          g.world.push_back(world[n]);
        }
      if (g.world.empty()) g.world.push_back(identity());  // in no scene: its own space
      im.prims.push_back(std::move(g));
    }
  }
  im.replaced.resize(im.prims.size());
  return s;
}

GltfSceneSummary GltfScene::summary() const {
  const gltf::Document& d = impl_->doc;
  GltfSceneSummary s;
  for (size_t n = 0; n < d.count("nodes"); ++n) {
    const json& node = d.j["nodes"][n];
    GltfNode g;
    g.name = node_name(node, n);
    g.mesh = impl_->node_mesh[n];
    if (node.contains("children"))
      for (const auto& k : node["children"]) g.children.push_back(static_cast<int>(k.get<long long>()));
    g.has_matrix = node.contains("matrix") || node.contains("translation") || node.contains("rotation") || node.contains("scale");
    s.nodes.push_back(std::move(g));
  }
  s.roots = impl_->roots;
  for (size_t m = 0; m < d.count("materials"); ++m) {
    const std::string n = gltf::get_string(d.j["materials"][m], "name");
    s.materials.push_back(n.empty() ? "material " + std::to_string(m) : n);
  }
  for (size_t i = 0; i < d.count("images"); ++i) {
    const json& im = d.j["images"][i];
    std::string uri = gltf::get_string(im, "uri");
    if (uri.rfind("data:", 0) == 0) uri = "(embedded " + uri.substr(5, uri.find(';') - 5) + ")";
    if (uri.empty()) uri = "(buffer view, " + gltf::get_string(im, "mimeType") + ")";
    s.images.push_back(uri);
  }
  if (d.j.contains("extensionsUsed") && d.j["extensionsUsed"].is_array())
    for (const auto& e : d.j["extensionsUsed"])
      if (e.is_string()) s.extensions_used.push_back(e.get<std::string>());
  s.meshes = d.count("meshes");
  s.skipped_primitives = impl_->skipped;
  return s;
}

Mesh GltfScene::mesh(size_t i, Warnings& warnings) const {
  const GltfPrimitive& g = impl_->prims.at(i);
  MeshSoup soup;
  try {
    soup = gltf::primitive_soup(impl_->doc, g, warnings);
  } catch (const gltf::json::exception& e) {
    throw MeshError(impl_->doc.path, g.label() + ": malformed glTF: " + e.what());
  }
  Mesh m = build_mesh(std::move(soup), warnings);
  m.source = impl_->doc.path;
  return m;
}

void GltfScene::set_mesh(size_t i, const Mesh& mesh) { impl_->replaced.at(i) = {std::make_shared<const Mesh>(mesh), {}}; }

MeshSoup GltfScene::world_soup(Warnings& warnings) const {
  MeshSoup all;
  all.file = impl_->doc.path;
  bool any_uv = false, any_normal = false, any_color = false;
  std::vector<MeshSoup> parts;
  // Instancing multiplies a file's vertices: a bound on the merged whole keeps a small hostile file (one mesh under
  // many nodes) from asking for unbounded memory.
  constexpr size_t kMaxWorldVertices = size_t(1) << 27;
  size_t total = 0;
  for (const GltfPrimitive& g : impl_->prims) {
    try {
      parts.push_back(gltf::primitive_soup(impl_->doc, g, warnings));
    } catch (const gltf::json::exception& e) {
      throw MeshError(impl_->doc.path, g.label() + ": malformed glTF: " + e.what());
    }
    const MeshSoup& p = parts.back();
    any_uv |= !p.corner_uv.empty(), any_normal |= !p.corner_normal.empty(), any_color |= !p.colors.empty();
    total += p.positions.size() * g.world.size();
    if (total > kMaxWorldVertices)
      throw MeshError(impl_->doc.path, "the scene's instances hold more than " + std::to_string(kMaxWorldVertices) +
                                           " vertices in world space (read it per mesh: project and convert do)");
  }
  // Each instance's faces carry its node's name as their object and the primitive's material, so a scene written as
  // OBJ keeps them (o, usemtl) and comes back as the same nodes and materials.
  std::map<std::string, int> object_index, material_index;
  auto index_of = [&](std::map<std::string, int>& m, int kind, const std::string& n) {
    const auto [it, fresh] = m.emplace(n, static_cast<int>(all.groups.names[kind].size()));
    if (fresh) all.groups.names[kind].push_back(n);
    return it->second;
  };
  for (size_t k = 0; k < parts.size(); ++k) {
    const GltfPrimitive& g = impl_->prims[k];
    for (size_t i = 0; i < g.world.size(); ++i) {
      gltf::append_transformed(all, parts[k], g.world[i], any_uv, any_normal, any_color);
      const std::string object = i < g.nodes.size() ? g.nodes[i] : (g.mesh_name.empty() ? "mesh " + std::to_string(g.mesh) : g.mesh_name);
      const int o = index_of(object_index, FaceGroups::Object, object);
      const int m = g.material_name.empty() ? -1 : index_of(material_index, FaceGroups::Material, g.material_name);
      all.groups.face.resize(all.num_faces(), std::array<int, 4>{o, -1, m, -1});
    }
  }
  return all;
}

GltfScene GltfScene::single(const Mesh& mesh, const std::string& name) {
  return single(std::make_shared<const Mesh>(mesh), name);
}

GltfScene GltfScene::single(std::shared_ptr<const Mesh> shared, const std::string& name) {
  const Mesh& mesh = *shared;
  GltfScene s;
  Impl& im = *s.impl_;
  im.doc.path = mesh.source.empty() ? name : mesh.source;
  // OBJ objects become nodes (each with its mesh), OBJ materials the primitives' materials (named, PBR defaults):
  // one primitive per (object, material), its faces taken from the one shared mesh. Without groups: one of each.
  const FaceGroups& fg = mesh.groups;
  const bool grouped = !fg.face.empty() && fg.face.size() == mesh.om.n_faces();
  std::vector<std::pair<int, int>> keys;                // (object, material) in order of first appearance
  std::vector<std::vector<int>> faces_of;
  std::map<std::pair<int, int>, size_t> slot;
  for (size_t f = 0; f < mesh.om.n_faces(); ++f) {
    const std::pair<int, int> key = grouped ? std::make_pair(fg.face[f][FaceGroups::Object], fg.face[f][FaceGroups::Material])
                                            : std::make_pair(-1, -1);
    const auto [it, fresh] = slot.emplace(key, keys.size());
    if (fresh) keys.push_back(key), faces_of.emplace_back();
    faces_of[it->second].push_back(static_cast<int>(f));
  }
  std::vector<int> objects;  // distinct objects, in order
  for (const auto& k : keys)
    if (std::find(objects.begin(), objects.end(), k.first) == objects.end()) objects.push_back(k.first);
  json nodes = json::array(), meshes = json::array(), roots = json::array(), materials = json::array();
  std::map<int, int> material_index;
  // glTF's strings are UTF-8; an OBJ's names are bytes (utf8.h).
  auto object_name = [&](int o) { return utf8_from_latin1_bytes(o >= 0 ? fg.names[FaceGroups::Object][static_cast<size_t>(o)] : name); };
  for (size_t oi = 0; oi < objects.size(); ++oi) {
    const std::string oname = object_name(objects[oi]);
    json prims = json::array();
    for (size_t k = 0; k < keys.size(); ++k) {
      if (keys[k].first != objects[oi]) continue;
      json prim = {{"attributes", json::object()}, {"mode", 4}};
      const int mat = keys[k].second;
      if (mat >= 0) {
        const auto [it, fresh] = material_index.emplace(mat, static_cast<int>(materials.size()));
        if (fresh) materials.push_back({{"name", utf8_from_latin1_bytes(fg.names[FaceGroups::Material][static_cast<size_t>(mat)])}});
        prim["material"] = it->second;
      }
      GltfPrimitive g;
      g.mesh = static_cast<int>(oi), g.primitive = static_cast<int>(prims.size()), g.mesh_name = oname;
      g.nodes = {oname};
      g.world = {identity()};
      g.attributes = {"POSITION"};
      g.triangles = faces_of[k].size();
      im.prims.push_back(g);
      im.replaced.push_back({shared, faces_of.size() == 1 ? std::vector<int>{} : faces_of[k]});
      prims.push_back(prim);
    }
    nodes.push_back({{"name", oname}, {"mesh", oi}});
    meshes.push_back({{"name", oname}, {"primitives", prims}});
    roots.push_back(oi);
    im.node_mesh.push_back(static_cast<int>(oi));
    im.roots.push_back(static_cast<int>(oi));
  }
  im.doc.j = {{"asset", {{"version", "2.0"}, {"generator", "texmap"}}},
              {"scene", 0},
              {"scenes", json::array({{{"nodes", roots}}})},
              {"nodes", nodes},
              {"meshes", meshes}};
  if (!materials.empty()) im.doc.j["materials"] = materials;
  return s;
}

WriteReport GltfScene::write(const std::string& path, const WriteOptions& opt) const {
  WriteReport report;
  const bool glb = lower_extension(path) == ".glb";
  report.format = glb ? "glb" : "gltf";
  std::vector<gltf::Rewrite> rewrite = impl_->replaced;
  Warnings w;
  for (size_t i = 0; i < impl_->prims.size(); ++i) {
    // A Draco primitive written plain, or a plain one written with Draco, is re-encoded from its mesh; every other
    // primitive not replaced keeps its accessors (or its compressed bytes) as the file had them.
    if (rewrite[i] || impl_->prims[i].draco == opt.gltf_draco) continue;
    // Compressing re-encodes the four attributes texmap models: a primitive with others (skin weights, tangents,
    // further UV sets, morph targets) stays as it is rather than losing them.
    const GltfPrimitive& g = impl_->prims[i];
    const bool others = std::any_of(g.attributes.begin(), g.attributes.end(), [](const std::string& a) {
      return a != "POSITION" && a != "NORMAL" && a != "TEXCOORD_0" && a != "COLOR_0";
    });
    const json& prim = impl_->doc.j["meshes"][static_cast<size_t>(g.mesh)]["primitives"][static_cast<size_t>(g.primitive)];
    if (opt.gltf_draco && (others || prim.contains("targets"))) {
      report.notes.push_back(g.label() + ": kept uncompressed: Draco output would drop its other attributes");
      continue;
    }
    rewrite[i] = {std::make_shared<const Mesh>(mesh(i, w)), {}};
  }
  for (const auto& d : w.items) report.notes.push_back(d.message);
  // A primitive kept as the file had it is still decoded once: its accessors are checked (indices within the vertex
  // count, finite positions, whole triangles) so a broken input is refused by name instead of copied into the output
  // (assimp's AllIndicesOutOfRange.gltf went through convert into a GLB the Khronos validator rejects).
  for (size_t i = 0; i < impl_->prims.size(); ++i) {
    if (rewrite[i]) continue;
    Warnings checked;  // what reading it says was said when it was read
    try {
      (void)gltf::primitive_soup(impl_->doc, impl_->prims[i], checked);
    } catch (const gltf::json::exception& e) {
      throw MeshError(impl_->doc.path, impl_->prims[i].label() + ": malformed glTF: " + e.what());
    }
  }
  gltf::Written out;
  try {
    out = gltf::assemble(impl_->doc, impl_->prims, rewrite, path, opt, report);
  } catch (const gltf::json::exception& e) {
    throw MeshError(impl_->doc.path, std::string("malformed glTF: ") + e.what());
  }
  if (glb) {
    AtomicFile af(path);
    OutFile f(af);
    f.write(gltf::glb_container(out.json_text, out.bin));
    f.close();
    af.commit();
  } else {
    const std::string bin_path = gltf_buffer_path(path);
    AtomicFile ab(bin_path), aj(path);
    {
      OutFile f(ab);
      f.write(out.bin);
      f.close();
    }
    {
      OutFile f(aj);
      f.write(out.json_text);
      f.close();
    }
    ab.commit();
    aj.commit();
  }
  return report;
}

MeshSoup read_gltf_soup(const std::string& path, Warnings& warnings) {
  const GltfScene s = GltfScene::read(path, warnings);
  if (s.primitives().empty()) throw MeshError(path, "the scene holds no triangle primitives");
  if (s.primitives().size() > 1)
    warnings.add(path, std::to_string(s.primitives().size()) +
                           " primitives merged into one mesh in world space (project and convert work on each)");
  return s.world_soup(warnings);
}

void write_gltf(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report) {
  // texmap's glTF is triangle primitives (as its reader reads them): a mesh of points alone would be a scene with
  // no meshes (the Khronos validator's EMPTY_ENTITY) and the points lost.
  if (mesh.om.n_faces() == 0)
    throw MeshError(path, "the mesh has no faces, and glTF triangle primitives need them (a point cloud: write .ply or .obj)");
  const std::string name = std::filesystem::path(mesh.source.empty() ? path : mesh.source).stem().string();
  // The scene lives only for this write: it refers to the mesh instead of copying it.
  const WriteReport r = GltfScene::single(std::shared_ptr<const Mesh>(&mesh, [](const Mesh*) {}), name).write(path, opt);
  report.vertices_written = r.vertices_written, report.faces_written = r.faces_written;
  report.faces_triangulated = r.faces_triangulated;
  report.max_position_error = r.max_position_error, report.max_uv_error = r.max_uv_error;
  report.notes.insert(report.notes.end(), r.notes.begin(), r.notes.end());
  std::vector<std::string> latin1;
  if (!is_utf8(name)) latin1.push_back(name);
  for (int kind : {FaceGroups::Object, FaceGroups::Material})
    for (const std::string& n : mesh.groups.names[kind])
      if (!is_utf8(n)) latin1.push_back(n);
  if (!latin1.empty())
    report.notes.push_back(std::to_string(latin1.size()) + " name(s) are not UTF-8, which glTF requires (first: '" +
                           utf8_from_latin1_bytes(latin1[0]) + "'): written reading their bytes as Latin-1");
}

}  // namespace texmap
