// texmap displace IN -o OUT --map FILE [--scale S] [--midlevel M] [--tolerance T] [--max-faces N] [--filter F]
//   [--uniform LEVEL] [--report FILE.json], with the projection options of texmap project.
#include "cli_common.h"
#include "io_paths.h"
#include "patch_options.h"
#include "preview_options.h"
#include "projection_cli.h"
#include "report_json.h"
#include "scene_job.h"
#include "texture_options.h"
#include "write_options.h"

#include "mapping/displace/displace.h"
#include "mapping/project/project_mesh.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <cstdio>
#include <sys/resource.h>

namespace texmap::cli {
namespace {

struct DisplaceCli {
  std::string input, output, map, report, preview;
  // --scale, --midlevel, --tolerance, --max-faces and --uniform, bound to the library's options (and their
  // defaults); displace_one fills the filter, channel and progress, and max_rounds from --max-rounds, which the
  // projection options add (proj.opt.max_rounds) and which bounds both refinements.
  DisplaceOptions opt;
  bool in_place = false, limit = false;
  PatchCli patch;
  TextureCli tex;
  ProjectionCli proj;
  WriteOptions write;
  std::vector<std::string> meshes;  // --mesh
};

// --limit: tessellate the displaced limit surface directly.
ExitCode run_limit(const DisplaceCli& c, Filter filter) {
  if (!c.proj.onto.empty()) throw UsageError("--limit: the patches carry their own UVs (--uv); --onto does not apply");
  if (c.opt.uniform >= 0) throw UsageError("--limit: use --rate N for a uniform tessellation (--uniform splits facets)");
  const auto t0 = std::chrono::steady_clock::now();
  PatchCli pc = c.patch;
  pc.tess.max_faces = c.opt.max_faces;    // displace's own --max-faces bounds the limit surface's tessellation too,
  pc.tess.max_rounds = c.proj.opt.max_rounds;  // and its --max-rounds (added with the projection options) its rounds
  const LoadedPatches lp = load_patches(c.input, pc);
  Texture map = read_map_staged(c.map, parse_wrap(c.tex, WrapMode{}), c.tex);
  const int channel = c.tex.channel < 0 ? 0 : c.tex.channel;
  if (channel >= map.channels())
    throw UsageError("--channel " + std::to_string(channel) + ": the map has " + std::to_string(map.channels()) + " channel(s)");
  double tolerance = 0;
  if (!c.patch.rate_given) {
    // Default tolerance: 1e-3 of the bounding box of the patches' corners.
    Vec3d lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
    for (size_t f = 0; f < lp.set->num_faces(); ++f)
      for (int k = 0; lp.set->face_has_surface(f) && k < lp.set->face_size(f); ++k) {
        double st[2];
        domain_corner(lp.set->scheme(), lp.set->face_size(f), k, st);
        LimitSample s;
        lp.set->evaluate(f, st, s);
        lo.minimize(s.P), hi.maximize(s.P);
      }
    tolerance = c.opt.tolerance > 0 ? c.opt.tolerance : 1e-3 * (hi - lo).norm();
  }
  const double scale = c.opt.scale, mid = c.opt.midlevel;
  auto displacement = [&map, filter, channel, scale, mid](const Vec2d& uv, double spacing, const LimitSample&) {
    float v[4];
    map.lookup(filter, uv[0], uv[1], Footprint{spacing, 0, 0, spacing}, v);
    return scale * (static_cast<double>(v[channel]) - mid);
  };
  const auto t1 = std::chrono::steady_clock::now();
  PatchAtlas atlas;
  PatchTessellation t = tessellate(lp, pc, tolerance, atlas, c.input, KeepPerCorner{}, displacement);
  const auto t2 = std::chrono::steady_clock::now();
  print_patch_summary(lp, t.report);
  const WriteReport wr = write_mesh_staged(t.mesh, c.output, c.write);
  print_write_report(wr, c.output);
  if (!c.preview.empty()) write_preview(t.mesh, c.preview, PreviewCli{});
  if (!c.report.empty()) {
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    nlohmann::json j;
    j["input"] = c.input;
    j["output"] = c.output;
    j["patch"] = patch_report_json(lp, pc, atlas, t.report);
    j["displace"] = {{"scale", c.opt.scale}, {"midlevel", c.opt.midlevel}, {"filter", to_string(filter)}, {"surface", "limit"},
                     {"mode", c.patch.rate_given ? "rate" : "tolerance"}, {"tolerance", tolerance},
                     {"tolerance_reached", t.report.tolerance_reached}, {"estimated_largest_error", t.report.max_error},
                     {"faces_in", t.report.faces_in}, {"faces_out", t.report.faces_out}, {"vertices_out", t.report.vertices_out}};
    auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    j["seconds"] = {{"read_and_setup", sec(t0, t1)}, {"displace", sec(t1, t2)}};
    j["peak_memory_mb"] = ru.ru_maxrss / 1024.0;
    j["write"] = write_report_json(wr);
    write_report(j, c.report);
  }
  return kOk;
}

// Displaces one mesh (projected first where it has no UVs; the projection's report goes into j) with the map
// `map_for` makes for it (given the wrap its mapping asks for) and says how it went; returns the report's
// "displace" entry.
using MapFor = std::function<std::unique_ptr<Texture>(WrapMode, const Mesh&)>;
nlohmann::json displace_one(const DisplaceCli& c, Mesh& mesh, Filter filter, const std::string& input, nlohmann::json& j,
                            const MapFor& map_for) {
  ProjectionCli proj = c.proj;
  proj.opt.max_faces = c.opt.max_faces;
  const WrapMode default_wrap = ensure_uvs(mesh, proj, input, j);
  const std::unique_ptr<Texture> map_ptr = map_for(parse_wrap(c.tex, default_wrap), mesh);
  const Texture& map = *map_ptr;
  DisplaceOptions o = c.opt;
  o.max_rounds = c.proj.opt.max_rounds;  // displace's --max-rounds (added with the projection options) bounds both
  o.filter = filter;
  o.channel = c.tex.channel < 0 ? 0 : c.tex.channel;
  Progress progress("displace", o.max_rounds);
  o.progress = progress.callback();
  const DisplaceReport r = displace_mesh(mesh, map, o);
  print_warnings(r.warnings);
  progress.finish();
  if (o.uniform < 0) {
    char b[160];
    std::snprintf(b, sizeof b, "tolerance %.6g (object units): %zu -> %zu faces in %d rounds, estimated largest error %.3g",
                  r.tolerance, r.faces_in, r.faces_out, r.rounds, r.estimated_error);
    print_info(b);
  }
  if (o.uniform < 0 && !r.tolerance_reached)
    print_info("warning: the tolerance was not reached (stopped at " + std::to_string(r.faces_out) + " faces, estimated error " +
               std::to_string(r.estimated_error) + ") by the " + r.stop_reason +
               (r.stop_reason == "face limit" ? " (--max-faces " + std::to_string(o.max_faces) + "): raise --max-faces"
                                              : " (" + std::to_string(r.rounds) + " rounds)"));
  if (o.uniform >= 0 && r.stop_reason == "face limit")
    print_info("warning: --uniform " + std::to_string(o.uniform) + " stopped after " + std::to_string(r.rounds) +
               " level(s): the next would pass --max-faces " + std::to_string(o.max_faces));
  if (r.seam_gap > r.tolerance) {
    char b[320];
    std::snprintf(b, sizeof b, "note: at %zu seam position(s) the UVs on the two sides sample the map differently, by up "
                  "to %.3g (object units; next to a pole, where each face has its own u): the output takes their mean there",
                  r.seam_positions, r.seam_gap);
    print_info(b);
  }
  if (r.flipped_faces) print_info("warning: the displacement folds the surface: " + std::to_string(r.flipped_faces) + " face(s) flipped");
  nlohmann::json d = displace_report_json(r, o.uniform >= 0);
  const nlohmann::json settings = {{"scale", o.scale}, {"midlevel", o.midlevel}, {"filter", to_string(filter)},
                                   {"mode", o.uniform >= 0 ? "uniform" : "adaptive"}, {"uniform_level", o.uniform},
                                   {"max_faces", o.max_faces}, {"max_rounds", o.max_rounds}};
  for (auto it = settings.begin(); it != settings.end(); ++it) d[it.key()] = it.value();
  return d;
}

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
      "recomputed from the new geometry. If the input has no UVs, give --onto (and any option of texmap project).\n"
      "--limit: the input is a subdivision cage or a .bpt patch set (as texmap patch), and what is displaced is its\n"
      "limit surface along its exact normal Du x Dv: the patches are tessellated with rates per edge chosen so the\n"
      "output is within --tolerance of the displaced limit surface at its test points (or --rate N uniformly), the\n"
      "map sampled at each point's --uv (patch atlas or face-varying) over the local spacing. Points shared by\n"
      "several faces take the mean of their faces' displaced points.\n"
      "glTF scenes (.gltf/.glb in and out): every mesh (or each --mesh NAME) is displaced in its own space, with\n"
      "--tolerance and --max-faces per mesh; nodes, materials and the other meshes are written as they were.");
  sub->add_option("input", c->input, "Mesh to read")->required();
  sub->add_option("-o,--output", c->output, "Mesh to write")->required();
  sub->add_option("--map", c->map, "Height map (any image OpenImageIO reads)")->required();
  sub->add_option("--scale", c->opt.scale, "Displacement of a map value of 1 above --midlevel, object units")->capture_default_str();
  sub->add_option("--midlevel", c->opt.midlevel, "Map value that does not move the surface")->capture_default_str();
  sub->add_option("--tolerance", c->opt.tolerance, "Largest distance between the output and the exact displaced surface, object units (default 1e-3 of the bounding-box diagonal)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-faces", c->opt.max_faces, "Stop refining at this many faces (with a warning that the tolerance was not reached)")->capture_default_str();
  sub->add_option("--uniform", c->opt.uniform, "Split every face LEVEL times instead (each edge into 2^LEVEL)")->check(CLI::Range(0, 12));
  add_texture_options(*sub, c->tex, true);
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG");
  add_projection_options(*sub, c->proj, false, false);
  sub->add_flag("--limit", c->limit, "Displace the limit surface of the input's patches (the patch options below apply)");
  add_patch_options(*sub, c->patch, false, "--atlas-gutter", "");
  add_write_options(*sub, c->write, c->in_place);
  add_mesh_selection(*sub, c->meshes);
  return [c]() {
    IoPlan()
        .read("input", c->input)
        .read("--target", c->proj.target)
        .read("--map", c->map)
        .write_mesh("-o", c->output, c->proj.onto.empty() ? kAddsNothing : kAddsUVs, c->write, c->in_place)
        .write_json("--report", c->report)
        .write_image("--preview", c->preview)
        .check();
    const Filter filter = parse_filter(c->tex);
    const auto t0 = std::chrono::steady_clock::now();
    if (c->limit) return run_limit(*c, filter);
    if (c->opt.uniform >= 0 && c->opt.tolerance > 0)
      throw UsageError("--uniform LEVEL splits every face LEVEL times whatever the error: it takes no --tolerance");
    if (c->patch.rate_given) throw UsageError("--rate applies with --limit only (without it: --uniform LEVEL)");
    if (scene_job(c->input, c->output, c->meshes)) {
      const MapData map_data = read_map_data_staged(c->map, c->tex);  // once for every mesh
      // Every selected primitive of the scene displaced in its own space (its own tolerance and --max-faces).
      const SceneResult sr = run_scene(c->input, c->output, c->meshes, c->write, [&](Mesh& mesh, const GltfPrimitive& p) {
        nlohmann::json e;
        e["displace"] = displace_one(*c, mesh, filter, c->input + " (" + p.label() + ")", e, [&](WrapMode wrap, const Mesh& m) {
          return texture_for(map_data, wrap, c->tex, m);
        });
        return e;
      });
      print_write_report(sr.write, c->output);
      write_scene_pictures(c->output, c->preview, "");
      if (!c->report.empty()) write_report(scene_report_json(sr, c->input, c->output), c->report);
      return kOk;
    }
    Warnings w;
    Mesh mesh = read_mesh_staged(c->input, w);
    print_warnings(w);
    nlohmann::json j;
    const auto t1 = std::chrono::steady_clock::now();
    const nlohmann::json entry = displace_one(*c, mesh, filter, c->input, j, [&](WrapMode wrap, const Mesh& m) {
      return read_map_staged_ptr(c->map, wrap, c->tex, &m);
    });
    const auto t2 = std::chrono::steady_clock::now();
    const WriteReport wr = write_mesh_staged(mesh, c->output, c->write);
    print_write_report(wr, c->output);
    if (!c->preview.empty()) write_preview(mesh, c->preview, PreviewCli{});
    if (!c->report.empty()) {
      struct rusage ru {};
      getrusage(RUSAGE_SELF, &ru);
      j["input"] = c->input;
      j["output"] = c->output;
      j["displace"] = entry;
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      j["seconds"] = {{"read_and_project", sec(t0, t1)}, {"displace", sec(t1, t2)}};
      j["peak_memory_mb"] = ru.ru_maxrss / 1024.0;
      j["write"] = write_report_json(wr);
      write_report(j, c->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
