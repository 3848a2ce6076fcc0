#include "scene_job.h"

#include "cli_common.h"
#include "preview_options.h"
#include "write_options.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <set>

namespace texmap::cli {

void add_mesh_selection(CLI::App& sub, std::vector<std::string>& names) {
  sub.add_option("--mesh", names,
                 "glTF scenes: work on the meshes with this mesh or node name only (repeatable; default: every mesh; "
                 "the others are written as they were)");
}

namespace {
// --print-config writes an empty --mesh as mesh="", which reads back as one empty name: no name at all.
bool any_name(const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(), [](const std::string& n) { return !n.empty(); });
}
}  // namespace

bool scene_job(const std::string& input, const std::string& output, const std::vector<std::string>& names) {
  const bool scene = is_gltf_path(input) && is_gltf_path(output);
  if (!scene && any_name(names))
    throw UsageError("--mesh selects meshes of a glTF scene: it applies when the input and the output are .gltf or .glb");
  return scene;
}

SceneResult run_scene(const std::string& input, const std::string& output, const std::vector<std::string>& names,
                      const WriteOptions& write, const std::function<nlohmann::json(Mesh&, const GltfPrimitive&)>& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  Warnings w;
  GltfScene scene = [&] {
    Stage s("read");
    return GltfScene::read(input, w);
  }();
  print_warnings(w);
  const auto& prims = scene.primitives();
  std::set<std::string> unmatched;
  for (const auto& n : names)
    if (!n.empty()) unmatched.insert(n);
  std::vector<size_t> selected;
  for (size_t i = 0; i < prims.size(); ++i) {
    bool take = !any_name(names);
    for (const auto& n : names)
      if (!n.empty() && prims[i].named(n)) take = true, unmatched.erase(n);
    if (take) selected.push_back(i);
  }
  if (!unmatched.empty()) {
    std::set<std::string> there;
    for (const auto& p : prims) {
      if (!p.mesh_name.empty()) there.insert(p.mesh_name);
      there.insert(p.nodes.begin(), p.nodes.end());
    }
    std::string list;
    for (const auto& n : there) list += (list.empty() ? "" : ", ") + ("'" + n + "'");
    throw UsageError("--mesh '" + *unmatched.begin() + "': no mesh or node of " + input + " has that name (there are: " + list + ")");
  }
  if (prims.empty()) throw MeshError(input, "the scene holds no triangle primitives");
  SceneResult r;
  r.kept = prims.size() - selected.size();
  for (size_t i : selected) {
    Warnings mw;
    Mesh mesh = scene.mesh(i, mw);
    print_warnings(mw);
    nlohmann::json entry = fn(mesh, prims[i]);
    entry["mesh"] = prims[i].label();
    entry["nodes"] = prims[i].nodes;
    if (!prims[i].material_name.empty()) entry["material"] = prims[i].material_name;
    r.meshes.push_back(entry);
    scene.set_mesh(i, mesh);
  }
  {
    Stage s("write");
    r.write = scene.write(output, write);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::json scene_report_json(const SceneResult& r, const std::string& input, const std::string& output) {
  return {{"input", input}, {"output", output}, {"meshes", r.meshes}, {"meshes_kept", r.kept},
          {"write", write_report_json(r.write)}, {"seconds", {{"total", r.seconds}}}};
}

void write_scene_pictures(const std::string& output, const std::string& preview, const std::string& uv_layout,
                          bool mesh_normals) {
  if (preview.empty() && uv_layout.empty()) return;
  Warnings w;
  const Mesh all = read_mesh(output, w);
  PreviewCli p;
  p.up = "y";  // glTF's up
  p.mesh_normals = mesh_normals;
  if (!preview.empty()) write_preview(all, preview, p);
  if (!uv_layout.empty()) write_uv_layout(all, uv_layout, 512);
}

}  // namespace texmap::cli
