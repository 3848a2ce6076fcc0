// texmap preview IN -o FILE.png [--size WxH] [--texture checker|FILE] [--view X,Y,Z] [--uv-layout FILE.png]
#include "cli_common.h"
#include "io_paths.h"
#include "preview_options.h"
#include "mesh/gltf_scene.h"
#include "write_options.h"

#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>

namespace texmap::cli {
namespace {

struct PreviewCmd {
  std::string input, output, uv_layout;
  int layout_size = 512;
  PreviewCli p;
};

}  // namespace

Runner add_preview_command(CLI::App& app) {
  auto c = std::make_shared<PreviewCmd>();
  CLI::App* sub = app.add_subcommand(
      "preview",
      "Render a textured view of a mesh to PNG: a checker (or a map) on the surface shows stretch, seams and poles.\n"
      "Software rasterizer (z-buffer, perspective camera framed on the bounding box, diffuse shading under a\n"
      "headlight, supersampled). Back faces are tinted red. Meshes without UVs are drawn plain grey.\n"
      "--uv-layout also draws the UVs over [0,1]^2: faces coloured by L2 stretch, flipped faces red, seams cyan.");
  sub->add_option("input", c->input, "Mesh to look at")->required();
  sub->add_option("-o,--output", c->output, "PNG to write")->required();
  sub->add_option("--uv-layout", c->uv_layout, "Also write the UV layout to this PNG");
  sub->add_option("--layout-size", c->layout_size, "Pixels of the UV layout's unit square")->capture_default_str()->check(CLI::Range(256, 8192));
  add_preview_options(*sub, c->p);
  return [c]() {
    IoPlan()
        .read("input", c->input)
        .read("--texture", c->p.texture == "checker" ? std::string() : c->p.texture)
        .write_image("-o", c->output)
        .write_image("--uv-layout", c->uv_layout)
        .check();
    Warnings w;
    Mesh mesh = read_mesh_staged(c->input, w);
    print_warnings(w);
    PreviewCli p = c->p;
    if (p.up.empty() && is_gltf_path(c->input)) p.up = "y";  // glTF is Y-up
    write_preview(mesh, c->output, p);
    if (!c->uv_layout.empty()) write_uv_layout(mesh, c->uv_layout, c->layout_size);
    return kOk;
  };
}

}  // namespace texmap::cli
