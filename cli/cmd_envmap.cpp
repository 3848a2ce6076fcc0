// texmap envmap IN -o OUT --map FILE --eye X,Y,Z [--bake uv|color] [--layout ...] [--convention ...] [--filter F]
//   [--report FILE.json] [--preview FILE.png]
#include "cli_common.h"
#include "io_paths.h"
#include "parse_values.h"
#include "preview_options.h"
#include "texture_options.h"
#include "write_options.h"

#include "mapping/envmap/envmap_bake.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>

namespace texmap::cli {
namespace {

struct EnvmapCli {
  std::string input, output, map, eye, bake = "uv", layout = "auto", convention = "blender", report, preview;
  bool in_place = false;
  TextureCli tex;
  WriteOptions write;
};

}  // namespace

Runner add_envmap_command(CLI::App& app) {
  auto c = std::make_shared<EnvmapCli>();
  CLI::App* sub = app.add_subcommand(
      "envmap",
      "Bake environment reflections (lat-long or cube maps) as UVs or vertex colours.\n"
      "Per vertex (per corner where normals are per corner)\n"
      "V = unit vector from the point to --eye, R = 2 (N.V) N - V. --bake uv writes the (u,v) of R in the map as the\n"
      "mesh's UVs (continuous u across the lat-long seam; poles take their face's mean u); --bake color writes the\n"
      "environment at R as vertex colours (PLY, OBJ 'v x y z r g b'), filtered over the spread of R across each\n"
      "vertex's neighbours (values clamped to [0,1]).\n"
      "Lat-long conventions (v = 0 at the bottom row):\n"
      "  blender  Z up: u = 0.5 - atan2(y,x)/2pi, v = 1 - acos(z)/pi\n"
      "  oiio     Z up: s = atan2(y,x)/2pi + 0.5, t = 0.5 - atan2(z, hypot(x,y))/pi (t = 0 top row): u = s, v = 1 - t\n"
      "  openexr  Y up: longitude atan2(x,z) (0 along +Z, pi/2 along +X), left column +pi, top row latitude +pi/2\n"
      "Cube maps (OpenGL face table): cross-h 4x3 (. +Y . . / -X +Z +X -Z / . -Y . .), cross-v 3x4 (-Z turned 180),\n"
      "strip 6x1 (+X -X +Y -Y +Z -Z); --layout auto tells them (and 2:1 lat-long) from the aspect ratio.\n"
      "N.V < 0 (back side, eye inside): R from the same formula, counted; zero normals: R = -V, counted.");
  sub->add_option("input", c->input, "Mesh to read")->required();
  sub->add_option("-o,--output", c->output, "Mesh to write")->required();
  sub->add_option("--map", c->map, "Environment image")->required();
  sub->add_option("--eye", c->eye, "X,Y,Z: the eye (camera) position")->required();
  sub->add_option("--bake", c->bake, "What to bake")->capture_default_str()->check(CLI::IsMember({"uv", "color"}));
  sub->add_option("--layout", c->layout, "latlong | cross-h | cross-v | strip | auto")->capture_default_str()
      ->check(CLI::IsMember({"latlong", "cross-h", "cross-v", "strip", "auto"}));
  sub->add_option("--convention", c->convention, "Lat-long convention")->capture_default_str()->check(CLI::IsMember({"blender", "oiio", "openexr"}));
  add_texture_options(*sub, c->tex, false);
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG");
  add_write_options(*sub, c->write, c->in_place);
  name_fields(*sub, {{"EnvLayout", "--layout"}});
  return [c]() {
    IoPlan()
        .read("input", c->input)
        .read("--map", c->map)
        .write_mesh("-o", c->output, c->bake == "color" ? kAddsColors : kAddsUVs, c->write, c->in_place)
        .write_json("--report", c->report)
        .write_image("--preview", c->preview)
        .check();
    EnvBakeOptions o;
    o.eye = parse_vec3(c->eye, "--eye");
    o.bake = c->bake == "uv" ? EnvBake::UV : EnvBake::Color;
    o.filter = parse_filter(c->tex);
    const auto conv = latlong_from_string(c->convention);
    const auto layout = env_layout_from_string(c->layout);
    Warnings w;
    Mesh mesh = read_mesh_staged(c->input, w);
    print_warnings(w);
    const auto t0 = std::chrono::steady_clock::now();
    const Environment env(read_image_staged(c->map), layout, conv, c->map);
    Stage bake_stage("bake environment");
    const EnvBakeReport r = bake_environment(mesh, env, o);
    bake_stage.finish();
    const auto t1 = std::chrono::steady_clock::now();
    if (r.facing_away) print_info(std::to_string(r.facing_away) + " sample(s) face away from the eye (N.V < 0)");
    if (r.zero_normals) print_info("warning: " + std::to_string(r.zero_normals) + " sample(s) have no normal: R = -V");
    const WriteReport wr = write_mesh_staged(mesh, c->output, c->write);
    print_write_report(wr, c->output);
    if (!c->preview.empty()) {
      PreviewCli p;
      if (c->bake == "color") p.vertex_colors = true;  // the baked reflection colours
      else p.texture = c->map;                          // the environment itself through the baked UVs
      p.mesh_normals = true;
      write_preview(mesh, c->preview, p);
    }
    if (!c->report.empty()) {
      const char* lay = env.layout() == EnvLayout::LatLong ? "latlong" : env.layout() == EnvLayout::CrossH ? "cross-h"
                        : env.layout() == EnvLayout::CrossV ? "cross-v" : "strip";
      nlohmann::json j = {{"input", c->input}, {"output", c->output}, {"map", c->map}, {"layout", lay},
                          {"convention", c->convention}, {"bake", c->bake}, {"filter", to_string(o.filter)},
                          {"samples", r.samples}, {"facing_away", r.facing_away}, {"zero_normals", r.zero_normals},
                          {"eye_at_point", r.eye_at_point}, {"seam_faces", r.seam_faces}, {"pole_corners", r.pole_corners},
                          {"faces_across_cube_edges", r.faces_across_cube_edges}, {"mean_cone_deg", r.mean_cone_deg},
                          {"seconds", std::chrono::duration<double>(t1 - t0).count()}, {"write", write_report_json(wr)}};
      write_report(j, c->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
