#include "preview_options.h"

#include "cli_common.h"
#include "mapping/preview/render_view.h"
#include "mapping/preview/uv_layout.h"
#include "mesh/diagnostics.h"
#include "parse_values.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace texmap::cli {

void add_preview_options(CLI::App& sub, PreviewCli& p) {
  name_fields(sub, {{"RenderOptions::views", "--view"}, {"RenderOptions::size", "--size"}});
  sub.add_option("--size", p.size, "WxH of the picture in pixels (views share it side by side)")->capture_default_str();
  sub.add_option("--texture", p.texture, "checker, or an image file to texture the surface with through --filter")->capture_default_str();
  sub.add_option("--view", p.views, "X,Y,Z: direction from the mesh's centre to the camera (repeat for views side by side; default: two opposite views)");
  sub.add_option("--checker", p.checker, "Checker squares per unit of u and v")->capture_default_str()->check(CLI::Range(1, 4096));
  sub.add_option("--supersample", p.supersample, "Samples per pixel along each axis (anti-aliasing)")->capture_default_str()->check(CLI::Range(1, 8));
  sub.add_flag("--vertex-colors", p.vertex_colors, "Draw the mesh's vertex colours (when it has them) instead of the checker");
  sub.add_option("--up", p.up, "The world's up axis, drawn upright: z, or y (glTF scenes; the default for a .gltf/.glb input)")
      ->check(CLI::IsMember({"y", "z"}));
  sub.add_flag("--mesh-normals", p.mesh_normals, "Shade with the mesh's own normals (interpolated) instead of flat faces");
  add_texture_options(sub, p.tex, false);
}

void write_preview(const Mesh& mesh, const std::string& path, const PreviewCli& p) {
  Stage stage("preview");
  RenderOptions o;
  const size_t x = p.size.find('x');
  if (x == std::string::npos) throw UsageError("--size expects WxH, got '" + p.size + "'");
  const auto wh = parse_list(p.size.substr(0, x) + "," + p.size.substr(x + 1), 2, ',', "--size", "WxH");
  if (wh[0] < 8 || wh[1] < 8 || wh[0] > 16384 || wh[1] > 16384) throw UsageError("--size must be between 8x8 and 16384x16384");
  o.width = static_cast<int>(wh[0]);
  o.height = static_cast<int>(wh[1]);
  if (p.up == "y") {  // the default views turned from Z-up to Y-up: (x, y, z) -> (x, z, -y)
    o.up = Vec3d(0, 1, 0);
    for (Vec3d& v : o.views) v = Vec3d(v[0], v[2], -v[1]);
  }
  if (!p.views.empty()) {
    o.views.clear();
    for (const auto& v : p.views) o.views.push_back(parse_vec3(v, "--view"));
  }
  o.checker_cells = p.checker;
  o.vertex_colors = p.vertex_colors;
  o.mesh_normals = p.mesh_normals;
  o.supersample = p.supersample;
  std::unique_ptr<Texture> tex;
  if (p.texture != "checker") {
    tex = read_map_staged_ptr(p.texture, parse_wrap(p.tex, WrapMode{Wrap::Periodic, Wrap::Clamp}), p.tex, &mesh);
    o.texture = tex.get();
    o.filter = parse_filter(p.tex);
  }
  write_image(render_views(mesh, o), path);
  print_info("wrote " + path);
}

void write_uv_layout(const Mesh& mesh, const std::string& path, int size) {
  UVLayoutOptions o;
  o.size = std::max(256, size);
  write_image(render_uv_layout(mesh, o), path);
  print_info("wrote " + path);
}

}  // namespace texmap::cli
