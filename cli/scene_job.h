// Commands that turn a mesh into a mesh (project, bump, convert) on a glTF scene: with a .gltf/.glb input and
// output, the command runs on each primitive in its own space (or on those --mesh names), and the scene is written
// back with everything else as it was. Any other pairing reads the scene as one mesh in world space.
#pragma once

#include "mesh/gltf_scene.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace texmap::cli {

// --mesh NAME (repeatable): a glTF mesh or node name.
void add_mesh_selection(CLI::App& sub, std::vector<std::string>& names);

// True when both paths are glTF (the per-primitive path); throws UsageError when --mesh is given otherwise.
bool scene_job(const std::string& input, const std::string& output, const std::vector<std::string>& names);

struct SceneResult {
  nlohmann::json meshes = nlohmann::json::array();  // one entry per primitive run: {"mesh", "nodes", ...fn's entry}
  WriteReport write;
  size_t kept = 0;       // primitives not selected, written as they were
  double seconds = 0;    // reading, the runs and writing
};

// The command's report for a scene: input, output, meshes, meshes_kept, write, seconds.total.
nlohmann::json scene_report_json(const SceneResult& r, const std::string& input, const std::string& output);
// --preview (and --uv-layout) of a scene: the file as written, read back as one mesh in world space, drawn Y-up.
void write_scene_pictures(const std::string& output, const std::string& preview, const std::string& uv_layout,
                          bool mesh_normals = false);

// Reads the scene, runs `fn` on every selected primitive's mesh (it may change the mesh; it returns the report
// entry), writes the scene. Throws UsageError for a --mesh name no mesh or node has (listing the names there are).
SceneResult run_scene(const std::string& input, const std::string& output, const std::vector<std::string>& names,
                      const WriteOptions& write, const std::function<nlohmann::json(Mesh&, const GltfPrimitive&)>& fn);

}  // namespace texmap::cli
