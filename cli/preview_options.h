// Pictures from the command line: `texmap preview` and the --preview option of commands that write a mesh.
#pragma once

#include "mapping/preview/render_view.h"
#include "mesh/mesh.h"
#include "texture_options.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace texmap::cli {

// The defaults are the library's (RenderOptions): one place, so the command line and the library cannot drift.
struct PreviewCli {
  std::string size = std::to_string(RenderOptions{}.width) + "x" + std::to_string(RenderOptions{}.height);
  std::string texture = "checker";
  std::vector<std::string> views;  // empty: RenderOptions' two views from opposite sides
  int checker = RenderOptions{}.checker_cells;
  int supersample = RenderOptions{}.supersample;
  bool vertex_colors = false;  // draw the mesh's vertex colours (commands that bake colours set it)
  bool mesh_normals = false;   // shade with the mesh's own normals (bump sets it)
  std::string up;              // the world's up axis: z, or y (glTF's; the default views turn with it); "" = z
  TextureCli tex;
};

// --size, --texture, --view, --checker, --supersample (and --filter/--wrap for a texture file) on `texmap preview`.
void add_preview_options(CLI::App& sub, PreviewCli& p);
// Renders `mesh` as `p` says and writes the PNG atomically.
void write_preview(const Mesh& mesh, const std::string& path, const PreviewCli& p);
// Writes the UV layout picture (size: the height of `p.size`, at least 256).
void write_uv_layout(const Mesh& mesh, const std::string& path, int size);

}  // namespace texmap::cli
