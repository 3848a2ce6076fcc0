// The options of the two-stage mapping, shared by `texmap project` and the commands that assign UVs when the input
// has none (bump, and displacement to come).
#pragma once

#include "mapping/project/project_report.h"
#include "mapping/texture/wrap.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace CLI {
class App;
}

namespace texmap::cli {

struct ProjectionCli {
  std::string onto, via = "surface", center, axis = "0,0,1", ref = "1,0,0", bounds, centroid, theta, phi;
  std::string normals = "input", on_miss = "surface";
  std::string radius, height, tube;  // as given (empty: fitted); validated in to_options
  std::string target;                // --onto mesh: the mesh with UVs
  std::string target_seams = "split";  // --onto mesh: split | extend
  // --max-distance, --max-uv-error, --max-faces and --max-rounds are bound to the library's options (their defaults
  // are its defaults); to_options starts from these and fills the rest from the strings above.
  ProjectOptions opt;
};

// Adds --onto (required when onto_required), --via, --center, --axis, --ref, --radius, --height, --bounds,
// --centroid, --theta, --phi, --normals, --on-miss, --max-uv-error, --max-faces.
// with_max_faces = false for commands that have a --max-faces of their own (it then applies to both).
void add_projection_options(CLI::App& sub, ProjectionCli& c, bool onto_required, bool with_max_faces = true);
// Throws UsageError for inconsistent values. For --onto mesh it also reads --target (a MeshError naming the file if
// it cannot be read or has no UVs) and builds its ray engine.
ProjectOptions to_options(const ProjectionCli& c);
// Misses, corners outside [0,1], and a --max-uv-error that stopped early (naming the limit that stopped it).
void print_projection_warnings(const ProjectReport& rep, const ProjectOptions& opt);

// For commands that need UVs: projects when --onto was given (the report goes to report["projection"]), else
// requires the input's own UVs (UsageError naming the file). Returns the wrap mode maps should default to:
// periodic in u after a cylinder or sphere projection, clamp otherwise.
WrapMode ensure_uvs(Mesh& mesh, const ProjectionCli& c, const std::string& input, nlohmann::json& report);

}  // namespace texmap::cli
