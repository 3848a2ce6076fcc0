// texmap bump IN -o OUT --map FILE [--scale S] [--filter F] [--normal-map FILE --size N [--gutter G] [--green up|down]]
//   [--report FILE.json], with the projection options of texmap project when the input has no UVs.
#include "cli_common.h"
#include "io_paths.h"
#include "patch_options.h"
#include "preview_options.h"
#include "projection_cli.h"
#include "report_json.h"
#include "scene_job.h"
#include "texture_options.h"
#include "write_options.h"

#include "mapping/bump/normal_map.h"
#include "mapping/project/project_mesh.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>

namespace texmap::cli {
namespace {

struct BumpCli {
  std::string input, output, map, report, normal_map, green = "up", preview;
  int bits = 8;
  BumpOptions bump;         // --scale (and its default); bump_one fills the filter and channel
  NormalMapOptions normal;  // --size, --gutter (and their defaults); --green fills green_up
  bool in_place = false, limit = false;
  std::vector<std::string> meshes;  // --mesh
  PatchCli patch;
  TextureCli tex;
  ProjectionCli proj;
  WriteOptions write;
};

// The bump of one mesh (and its normal map, when asked for: from the mesh's own normals, before they are replaced);
// returns the report's "bump" entry.
nlohmann::json bump_one(const BumpCli& c, Mesh& mesh, const std::vector<CornerFrame>* frames, const Texture& map,
                        Filter filter, Image* nm, NormalMapReport* nr) {
  BumpOptions bo = c.bump;
  bo.filter = filter;
  bo.channel = c.tex.channel < 0 ? 0 : c.tex.channel;
  if (nm) {
    NormalMapOptions no = c.normal;
    no.green_up = c.green == "up";
    Stage bake("bake normal map");
    *nm = bake_normal_map(mesh, map, bo, no, *nr);
  }
  const BumpReport br = frames ? bump_normals(mesh, *frames, map, bo) : bump_normals(mesh, map, bo);
  if (br.faces_without_uv_area)
    print_info("warning: " + std::to_string(br.faces_without_uv_area) + " face(s) have no UV area: their corners keep the unperturbed normal");
  return {{"scale", bo.scale},
          {"filter", to_string(filter)},
          {"derivative", "central differences at footprint scale"},
          {"frame", frames ? "limit surface (Du, Dv)" : "facets (least squares per face)"},
          {"corners", br.corners},
          {"faces_without_uv_area", br.faces_without_uv_area},
          {"corners_unperturbed", br.corners_unperturbed},
          {"normals_written", br.per_vertex ? "per vertex" : "per corner"},
          {"max_tilt_deg", br.max_tilt_deg},
          {"mean_tilt_deg", br.mean_tilt_deg}};
}

nlohmann::json normal_map_json(const BumpCli& c, const NormalMapReport& nr) {
  return {{"file", c.normal_map}, {"size", c.normal.size}, {"green", c.green}, {"texels_covered", nr.texels_covered},
          {"texels_dilated", nr.texels_dilated}};
}

// The bump and everything after it, on the mesh read (or tessellated: `frames` are then the limit surface's).
ExitCode bump_and_write(const BumpCli& c, Mesh& mesh, const std::vector<CornerFrame>* frames, WrapMode default_wrap,
                        nlohmann::json& j, Filter filter, std::chrono::steady_clock::time_point t0) {
  const WrapMode wrap = parse_wrap(c.tex, default_wrap);
  Texture map = read_map_staged(c.map, wrap, c.tex, &mesh);
  const auto t1 = std::chrono::steady_clock::now();
  NormalMapReport nr;
  Image nm;
  const nlohmann::json bump = bump_one(c, mesh, frames, map, filter, c.normal_map.empty() ? nullptr : &nm, &nr);
  const auto t2 = std::chrono::steady_clock::now();
  const WriteReport wr = write_mesh_staged(mesh, c.output, c.write);
  print_write_report(wr, c.output);
  if (!c.normal_map.empty()) {
    write_image(nm, c.normal_map, c.bits == 16);
    print_info("wrote " + c.normal_map);
  }
  if (!c.preview.empty()) {
    PreviewCli p;
    p.mesh_normals = true;  // show the bumped normals, not flat faces
    write_preview(mesh, c.preview, p);
  }
  if (!c.report.empty()) {
    j["input"] = c.input;
    j["output"] = c.output;
    j["bump"] = bump;
    if (!c.normal_map.empty()) j["normal_map"] = normal_map_json(c, nr);
    j["write"] = write_report_json(wr);
    auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    j["seconds"] = {{"read_and_project", sec(t0, t1)}, {"bump", sec(t1, t2)}};
    write_report(j, c.report);
  }
  return kOk;
}

// A glTF scene: every selected primitive bumped in its own space (projected first where it has no UVs).
ExitCode bump_scene(const BumpCli& c, Filter filter) {
  if (c.limit) throw UsageError("--limit bumps a subdivision cage's limit surface: it does not apply to a glTF scene");
  NormalMapReport nr;
  Image nm;
  size_t run = 0;
  const MapData map_data = read_map_data_staged(c.map, c.tex);  // once for every mesh
  const SceneResult r = run_scene(c.input, c.output, c.meshes, c.write, [&](Mesh& mesh, const GltfPrimitive& p) {
    if (!c.normal_map.empty() && run++ > 0)
      throw UsageError("--normal-map writes one map: select one mesh of the scene with --mesh");
    nlohmann::json e;
    const WrapMode default_wrap = ensure_uvs(mesh, c.proj, c.input + " (" + p.label() + ")", e);
    const auto map = texture_for(map_data, parse_wrap(c.tex, default_wrap), c.tex, mesh);
    e["bump"] = bump_one(c, mesh, nullptr, *map, filter, c.normal_map.empty() ? nullptr : &nm, &nr);
    return e;
  });
  print_write_report(r.write, c.output);
  if (!c.normal_map.empty()) {
    write_image(nm, c.normal_map, c.bits == 16);
    print_info("wrote " + c.normal_map);
  }
  write_scene_pictures(c.output, c.preview, "", true);  // the bumped normals, not flat faces
  if (!c.report.empty()) {
    nlohmann::json j = scene_report_json(r, c.input, c.output);
    if (!c.normal_map.empty()) j["normal_map"] = normal_map_json(c, nr);
    write_report(j, c.report);
  }
  return kOk;
}

}  // namespace

Runner add_bump_command(CLI::App& app) {
  auto c = std::make_shared<BumpCli>();
  CLI::App* sub = app.add_subcommand(
      "bump",
      "Bake a height map's bump onto the mesh's normals, and optionally into a tangent-space normal map.\n"
      "The seed's N' = N + B_u (N^ x O_v) - B_v (N^ x O_u), N = O_u x O_v, then normalized; B = --scale x the\n"
      "map's --channel.\n"
      "O_u, O_v come from each face's positions and UVs (least squares; the inverse UV Jacobian), averaged per corner\n"
      "over the faces that share its UV. B_u, B_v are central differences of the filtered map at footprint scale\n"
      "(+-h, h = max(one texel, half the local UV spacing), each lookup filtered over 2h).\n"
      "Faces with no UV area keep their normal and are counted. Normals are written per vertex where all corners of\n"
      "a vertex agree, else per corner. If the input has no UVs, give --onto (and any option of texmap project).\n"
      "Normal map: MikkTSpace conventions (angle-weighted per-corner tangents, bitangent sign, per-pixel bitangent\n"
      "from the interpolated N and T), --green up = OpenGL (default), down = DirectX.\n"
      "--limit: the input is a subdivision cage or a .bpt patch set (as texmap patch): its limit surface is tessellated\n"
      "(--rate / --tolerance) and mapped (--uv patch atlas or face-varying), and the bump uses the surface's exact\n"
      "frame: N = Du x Dv normalized, O_u and O_v from Du, Dv through the UV mapping's Jacobian.\n"
      "glTF scenes (.gltf/.glb in and out): every mesh (or each --mesh NAME) is bumped in its own space; the others,\n"
      "the nodes and the materials are written as they were.");
  sub->add_option("input", c->input, "Mesh to read")->required();
  sub->add_option("-o,--output", c->output, "Mesh to write with the bumped normals")->required();
  sub->add_option("--map", c->map, "Height map (any image OpenImageIO reads)")->required();
  sub->add_option("--scale", c->bump.scale, "Height of a map value of 1, object units")->capture_default_str();
  add_texture_options(*sub, c->tex, true);
  sub->add_option("--normal-map", c->normal_map, "Also bake a tangent-space normal map to this image (.png 8/16 bit, .exr)");
  sub->add_option("--size", c->normal.size, "Normal map size N (N x N texels)")->capture_default_str()->check(CLI::Range(1, 32768));
  sub->add_option("--gutter", c->normal.gutter, "Texels of dilation around each UV chart")->capture_default_str()->check(CLI::Range(0, 1024));
  sub->add_option("--green", c->green, "Green channel: up (OpenGL) or down (DirectX)")->capture_default_str()->check(CLI::IsMember({"up", "down"}));
  sub->add_option("--bits", c->bits, "PNG bit depth of the normal map")->capture_default_str()->check(CLI::IsMember({8, 16}));
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG");
  add_projection_options(*sub, c->proj, false);
  sub->add_flag("--limit", c->limit, "Bump the limit surface of the input's patches (the patch options below apply)");
  add_patch_options(*sub, c->patch, true, "--atlas-gutter", "--limit-max-faces");
  add_write_options(*sub, c->write, c->in_place);
  add_mesh_selection(*sub, c->meshes);
  name_fields(*sub, {{"NormalMapOptions::size", "--size"}});
  return [c]() {
    IoPlan()
        .read("input", c->input)
        .read("--target", c->proj.target)
        .read("--map", c->map)
        .write_mesh("-o", c->output, kAddsNormals, c->write, c->in_place)
        .write_image("--normal-map", c->normal_map)
        .write_json("--report", c->report)
        .write_image("--preview", c->preview)
        .check();
    const Filter filter = parse_filter(c->tex);
    const auto t0 = std::chrono::steady_clock::now();
    nlohmann::json j;
    if (c->limit) {
      if (!c->proj.onto.empty()) throw UsageError("--limit: the patches carry their own UVs (--uv); --onto does not apply");
      const LoadedPatches lp = load_patches(c->input, c->patch);
      PatchAtlas atlas;
      KeepPerCorner keep;
      keep.derivatives = format_of(c->output) == MeshFormat::PLY;
      keep.frames = true;
      PatchTessellation t = tessellate(lp, c->patch, c->patch.tess.tolerance, atlas, c->input, keep);
      print_patch_summary(lp, t.report);
      j["patch"] = patch_report_json(lp, c->patch, atlas, t.report);
      // Bumped in place: an OpenMesh mesh copies rather than moves.
      const PolyMesh& om = t.mesh.om;
      std::vector<CornerFrame> frames(om.n_halfedges());
      for (auto h : om.halfedges()) {
        if (om.is_boundary(h)) continue;
        CornerFrame& f = frames[h.idx()];
        f.N = om.normal(om.to_vertex_handle(h));
        f.Ou = t.corner_Ou[h.idx()];
        f.Ov = t.corner_Ov[h.idx()];
        f.valid = cross(f.Ou, f.Ov).norm() > 0 && f.N.norm() > 0;
      }
      return bump_and_write(*c, t.mesh, &frames, WrapMode{}, j, filter, t0);
    }
    if (c->patch.rate_given || c->patch.tess.tolerance > 0) throw UsageError("--rate and --tolerance apply with --limit only");
    if (scene_job(c->input, c->output, c->meshes)) return bump_scene(*c, filter);
    Warnings w;
    Mesh mesh = read_mesh_staged(c->input, w);
    print_warnings(w);
    const WrapMode default_wrap = ensure_uvs(mesh, c->proj, c->input, j);
    return bump_and_write(*c, mesh, nullptr, default_wrap, j, filter, t0);
  };
}

}  // namespace texmap::cli
