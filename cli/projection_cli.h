// The options of the two-stage mapping, shared by `texmap project` and the commands that assign UVs when the input
// has none (bump, and displacement to come).
#pragma once

#include "mapping/project_options.h"

#include <string>

namespace CLI {
class App;
}

namespace texmap::cli {

struct ProjectionCli {
  std::string onto, via = "surface", center, axis = "0,0,1", ref = "1,0,0", bounds, centroid, theta, phi;
  std::string normals = "input", on_miss = "surface";
  double radius = 0, height = 0, max_uv_error = 0;
  size_t max_faces = 20000000;
};

// Adds --onto (required when onto_required), --via, --center, --axis, --ref, --radius, --height, --bounds,
// --centroid, --theta, --phi, --normals, --on-miss, --max-uv-error, --max-faces.
// with_max_faces = false for commands that have a --max-faces of their own (it then applies to both).
void add_projection_options(CLI::App& sub, ProjectionCli& c, bool onto_required, bool with_max_faces = true);
// Throws UsageError for inconsistent values.
ProjectOptions to_options(const ProjectionCli& c);

}  // namespace texmap::cli
