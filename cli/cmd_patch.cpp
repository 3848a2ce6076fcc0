// texmap patch IN -o OUT [--scheme catmark|loop|bilinear] [--rate N | --tolerance T] [--uv patch|face-varying]
//   [--atlas-size N] [--gutter G] [--report FILE.json]
#include "cli_common.h"
#include "io_paths.h"
#include "patch_options.h"
#include "preview_options.h"
#include "report_json.h"
#include "write_options.h"

#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <sys/resource.h>

namespace texmap::cli {
namespace {

struct PatchCmd {
  std::string input, output, report, preview, uv_layout;
  PatchCli patch;
  bool in_place = false;
  WriteOptions write;
};

}  // namespace

Runner add_patch_command(CLI::App& app) {
  auto c = std::make_shared<PatchCmd>();
  CLI::App* sub = app.add_subcommand(
      "patch",
      "Tessellate bicubic patches (subdivision limit surfaces, .bpt Bezier sets) and map each one s -> u, t -> v.\n"
      "The input is a subdivision cage (any mesh: its limit surface through OpenSubdiv) or a Bezier patch set (.bpt,\n"
      "the Utah teapot's format).\n"
      "Each base face's limit surface is evaluated exactly with Bfr (regular faces are B-spline patches; faces at\n"
      "extraordinary vertices are Bfr's irregular patches, --approx-level) and tessellated with Bfr: --rate N\n"
      "segments on every edge, or --tolerance T choosing rates per edge and per face interior so the tessellation is\n"
      "within T of the surface at its test points (edge midpoints and facet centroids), flat regions staying coarse.\n"
      "Cage vertices and shared edge points are made once, so the output is watertight.\n"
      "--uv patch (default): face f's domain [0,1]^2 goes to its own tile of an --atlas-size texture, tiles G texels\n"
      "apart (--gutter); the report lists every tile (u0, v0, u1, v1), so a map painted per patch can be found.\n"
      "--uv face-varying: the cage's UVs through OpenSubdiv's face-varying interpolation (--fvar-linear).\n"
      "Output: triangles with per-vertex limit normals (Du x Dv, normalized) and, in PLY, the derivatives Du, Dv per\n"
      "corner (du_x..dv_z). An n-gon (or a triangle under catmark) is Bfr's n quad sub-faces: its tile holds the\n"
      "regular n-gon, sub-face k mapped onto the kite at corner k (continuous across sub-faces).\n"
      "Creases and corners: OBJ's 't crease 2/1/0 a b s' and 't corner 1/1/0 v s' tags (OpenSubdiv's shape format).\n"
      ".bpt patches that share an edge's four control points are welded; an edge collapsed to a point is one vertex.");
  sub->add_option("input", c->input, "Cage mesh (.obj .ply .off .stl .drc .gltf .glb) or Bezier patches (.bpt)")->required();
  sub->add_option("-o,--output", c->output, "Mesh to write (.obj .ply .off .stl .drc .gltf .glb)")->required();
  add_patch_options(*sub, c->patch, true, "--gutter", "--max-faces");
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout), with every atlas tile");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG (checker in UV)");
  sub->add_option("--uv-layout", c->uv_layout, "Also draw the result's UV layout (the atlas) to this PNG");
  add_write_options(*sub, c->write, c->in_place);
  return [c]() {
    IoPlan()
        .read("input", c->input)
        .write_mesh("-o", c->output, kAddsUVs, c->write, c->in_place)
        .write_json("--report", c->report)
        .write_image("--preview", c->preview)
        .write_image("--uv-layout", c->uv_layout)
        .check();
    const auto t0 = std::chrono::steady_clock::now();
    const LoadedPatches lp = load_patches(c->input, c->patch);
    const auto t1 = std::chrono::steady_clock::now();
    PatchAtlas atlas;
    KeepPerCorner keep;
    keep.derivatives = format_of(c->output) == MeshFormat::PLY;
    PatchTessellation t = tessellate(lp, c->patch, c->patch.tess.tolerance, atlas, c->input, keep);
    const auto t2 = std::chrono::steady_clock::now();
    print_patch_summary(lp, t.report);
    const WriteReport wr = write_mesh_staged(t.mesh, c->output, c->write);
    print_write_report(wr, c->output);
    if (!c->preview.empty()) write_preview(t.mesh, c->preview, PreviewCli{});
    if (!c->uv_layout.empty()) write_uv_layout(t.mesh, c->uv_layout, 1024);
    if (!c->report.empty()) {
      struct rusage ru {};
      getrusage(RUSAGE_SELF, &ru);
      nlohmann::json j;
      j["input"] = c->input;
      j["output"] = c->output;
      j["patch"] = patch_report_json(lp, c->patch, atlas, t.report);
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      j["seconds"] = {{"read_and_setup", sec(t0, t1)}, {"tessellate", sec(t1, t2)}};
      j["peak_memory_mb"] = ru.ru_maxrss / 1024.0;
      j["write"] = write_report_json(wr);
      write_report(j, c->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
