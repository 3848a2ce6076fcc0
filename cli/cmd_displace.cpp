// texmap displace IN -o OUT --map FILE [--scale S] [--midlevel M] [--tolerance T] [--max-faces N] [--filter F]
//   [--uniform LEVEL] [--report FILE.json], with the projection options of texmap project.
#include "cli_common.h"
#include "preview_options.h"
#include "projection_cli.h"
#include "report_json.h"
#include "texture_options.h"
#include "write_options.h"

#include "mapping/displace/displace.h"
#include "mapping/project_mesh.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <sys/resource.h>

namespace texmap::cli {
namespace {

struct DisplaceCli {
  std::string input, output, map, report, preview;
  double scale = 1, midlevel = 0, tolerance = 0;
  size_t max_faces = 5000000;
  int uniform = -1;
  bool in_place = false;
  TextureCli tex;
  ProjectionCli proj;
  WriteOptions write;
};

}  // namespace

Runner add_displace_command(CLI::App& app) {
  auto c = std::make_shared<DisplaceCli>();
  CLI::App* sub = app.add_subcommand(
      "displace",
      "Displace a mesh by a height map, tessellating only where the map and --tolerance require.\n"
      "The seed's O' = O + B N/|N| with d = --scale x (B(u,v) - --midlevel) along the unit normal. An edge is split\n"
      "where the exact displaced point at its midpoint is farther than --tolerance from the displaced chord (and a\n"
      "face where its centroid is), so flat regions of the map stay coarse and both faces of an edge always agree (no\n"
      "cracks, no T-junctions). Detail narrower than the spacing between those tests is not seen; every sample is\n"
      "filtered over the local tessellation spacing, so it is averaged in rather than aliased. New points lie on the\n"
      "original faces with interpolated UVs and normals; a position on a UV seam is displaced once (the mean of its\n"
      "corners' samples). --uniform LEVEL instead splits every edge into 2^LEVEL (the baseline). Normals are\n"
      "recomputed from the new geometry. If the input has no UVs, give --onto (and any option of texmap project).");
  sub->add_option("input", c->input, "Mesh to read")->required();
  sub->add_option("-o,--output", c->output, "Mesh to write")->required();
  sub->add_option("--map", c->map, "Height map (any image OpenImageIO reads)")->required();
  sub->add_option("--scale", c->scale, "Displacement of a map value of 1 above --midlevel, object units")->capture_default_str();
  sub->add_option("--midlevel", c->midlevel, "Map value that does not move the surface")->capture_default_str();
  sub->add_option("--tolerance", c->tolerance, "Largest distance between the output and the exact displaced surface, object units (default 1e-3 of the bounding-box diagonal)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-faces", c->max_faces, "Stop refining at this many faces (with a warning that the tolerance was not reached)")->capture_default_str();
  sub->add_option("--uniform", c->uniform, "Split every face LEVEL times instead (each edge into 2^LEVEL)")->check(CLI::Range(0, 12));
  add_texture_options(*sub, c->tex, true);
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG");
  add_projection_options(*sub, c->proj, false, false);
  add_write_options(*sub, c->write, c->in_place);
  return [c]() {
    check_output_path(c->input, c->output, c->in_place);
    format_of(c->output);
    const Filter filter = parse_filter(c->tex);
    const auto t0 = std::chrono::steady_clock::now();
    Warnings w;
    Mesh mesh = read_mesh(c->input, w);
    print_warnings(w);
    nlohmann::json j;
    c->proj.max_faces = c->max_faces;
    const WrapMode default_wrap = ensure_uvs(mesh, c->proj, c->input, j);
    Texture map(read_image(c->map), parse_wrap(c->tex, default_wrap));
    DisplaceOptions o;
    o.scale = c->scale;
    o.midlevel = c->midlevel;
    o.tolerance = c->tolerance;
    o.max_faces = c->max_faces;
    o.uniform = c->uniform;
    o.filter = filter;
    o.channel = c->tex.channel < 0 ? 0 : c->tex.channel;
    const auto t1 = std::chrono::steady_clock::now();
    Progress progress("displace");
    o.progress = progress.callback();
    const DisplaceReport r = displace_mesh(mesh, map, o);
    progress.finish();
    const auto t2 = std::chrono::steady_clock::now();
    if (c->uniform < 0) {
      char b[160];
      std::snprintf(b, sizeof b, "tolerance %.6g (object units): %zu -> %zu faces in %d rounds, estimated largest error %.3g",
                    r.tolerance, r.faces_in, r.faces_out, r.rounds, r.estimated_error);
      print_info(b);
    }
    if (!r.tolerance_reached)
      print_info("warning: the tolerance was not reached (stopped at " + std::to_string(r.faces_out) + " faces); raise --max-faces");
    if (r.flipped_faces) print_info("warning: the displacement folds the surface: " + std::to_string(r.flipped_faces) + " face(s) flipped");
    const WriteReport wr = write_mesh(mesh, c->output, c->write);
    print_write_report(wr, c->output);
    if (!c->preview.empty()) write_preview(mesh, c->preview, PreviewCli{});
    if (!c->report.empty()) {
      struct rusage ru {};
      getrusage(RUSAGE_SELF, &ru);
      j["input"] = c->input;
      j["output"] = c->output;
      j["displace"] = {{"scale", c->scale}, {"midlevel", c->midlevel}, {"filter", to_string(filter)},
                       {"mode", c->uniform >= 0 ? "uniform" : "adaptive"}, {"uniform_level", c->uniform},
                       {"tolerance", r.tolerance}, {"tolerance_reached", r.tolerance_reached},
                       {"estimated_largest_error", r.estimated_error}, {"faces_in", r.faces_in}, {"faces_out", r.faces_out},
                       {"vertices_out", r.vertices_out}, {"rounds", r.rounds}, {"seam_positions", r.seam_positions},
                       {"flipped_faces", r.flipped_faces}};
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      j["seconds"] = {{"read_and_project", sec(t0, t1)}, {"displace", sec(t1, t2)}};
      j["peak_memory_mb"] = ru.ru_maxrss / 1024.0;
      j["write"] = write_report_json(wr);
      write_json(j, c->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
