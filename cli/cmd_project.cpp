// texmap project IN -o OUT --onto plane|cylinder|sphere|box|torus|mesh [--via normal|centroid|surface] ...
#include "cli_common.h"
#include "io_paths.h"

#include "mapping/project/project_mesh.h"
#include "mapping/uv_quality.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_soup.h"
#include "projection_cli.h"
#include "preview_options.h"
#include "report_json.h"
#include "scene_job.h"
#include "write_options.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>

namespace texmap::cli {
namespace {

struct ProjectCli {
  std::string input, output, report;
  std::string preview, uv_layout;
  ProjectionCli proj;
  bool in_place = false;
  WriteOptions write;
  std::vector<std::string> meshes;  // --mesh
};

}  // namespace

Runner add_project_command(CLI::App& app) {
  auto c = std::make_shared<ProjectCli>();
  CLI::App* sub = app.add_subcommand(
      "project",
      "Assign UVs by two-stage mapping (u,v) = S(O(p)): an intermediate surface S (--onto) and a projection O (--via).\n"
      "Surfaces fit the mesh automatically (the report prints every fitted value so you can pin it):\n"
      "  plane     through --center (default: centroid) with normal --axis; u along --ref, v along axis x ref;\n"
      "            bounds = the mesh's extent, or --bounds UL:UR,VL:VR (object units)\n"
      "  cylinder  axis --axis through the centroid (or base centre --center); u = theta/2pi from --ref,\n"
      "            v = height along the axis / --height; radius = largest radial distance (or --radius)\n"
      "  sphere    centre = centroid (or --center), radius = largest distance (or --radius); u from theta\n"
      "            (angle around --axis from --ref), v = 1 at the pole +axis, 0 at -axis; a part with\n"
      "            --theta T0:T1 --phi F0:F1 (degrees): u = (theta-T0)/(T1-T0), v = (F1-phi)/(F1-F0)\n"
      "  box       six sides of the mesh's bounding box in the frame; each face mapped whole by the side\n"
      "            facing its normal; cells of the unit square: top row +X +Y +Z, bottom row -X -Y -Z\n"
      "  torus     core circle of --radius R around --axis, tube --tube r (default: fitted to enclose the\n"
      "            mesh); u = angle around the axis / 2pi, v = angle around the tube / 2pi (0 on the outer\n"
      "            equator): periodic in both, seams in both directions\n"
      "  mesh      --target CAGE: any mesh with UVs (a cage, a retopology); (u,v) = the barycentric\n"
      "            interpolation of the triangle hit, in double; --max-distance bounds every query. A face\n"
      "            landing across the target's UV seam is evaluated on one side of it (the side its centre\n"
      "            lands on; counted as target_seam_faces)\n"
      "Projections: normal = along the object's normal; centroid = on the ray from the centroid through the\n"
      "point; surface = along the intermediate surface's own normal (orthographic, radial, central).\n"
      "Seams get continuous u per face (edges on the seam carry two UVs); poles and axis points take\n"
      "their face's mean u.\n"
      "glTF scenes (.gltf/.glb in and out): every mesh (or each --mesh NAME) is projected in its own space with\n"
      "its own fitted surface and report entry; nodes, materials and the other meshes are written as they were.");
  sub->add_option("input", c->input, "Mesh to read")->required();
  sub->add_option("-o,--output", c->output, "Mesh to write (.obj .ply .drc .gltf .glb keep UVs)")->required();
  add_projection_options(*sub, c->proj, true);
  sub->add_option("--report", c->report, "Write a JSON report (fitted surface, counts, UV quality) to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG (a checker on two views; see texmap preview)");
  sub->add_option("--uv-layout", c->uv_layout, "Also draw the result's UV layout to this PNG");
  add_write_options(*sub, c->write, c->in_place);
  add_mesh_selection(*sub, c->meshes);
  return [c]() {
    IoPlan()
        .read("input", c->input)
        .read("--target", c->proj.target)
        .write_mesh("-o", c->output, kAddsUVs, c->write, c->in_place)
        .write_json("--report", c->report)
        .write_image("--preview", c->preview)
        .write_image("--uv-layout", c->uv_layout)
        .check();
    ProjectOptions opt = to_options(c->proj);
    auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    if (scene_job(c->input, c->output, c->meshes)) {
      // Each primitive of the scene on its own, in its own space: its own fitted surface and report entry.
      const SceneResult r = run_scene(c->input, c->output, c->meshes, c->write, [&](Mesh& mesh, const GltfPrimitive& p) {
        Progress progress("project " + p.label(), opt.max_uv_error > 0 ? opt.max_rounds : 0);
        ProjectOptions o = opt;
        o.progress = progress.callback();
        const ProjectReport rep = project_mesh(mesh, o);
        progress.finish();
        print_info(p.label() + ": " + describe_surface(rep.surface));
        print_projection_warnings(rep, o);
        return nlohmann::json{{"projection", project_report_json(rep, o)}, {"uv_quality", uv_quality_json(measure_uv_quality(mesh))}};
      });
      print_write_report(r.write, c->output);
      write_scene_pictures(c->output, c->preview, c->uv_layout);
      if (!c->report.empty()) write_report(scene_report_json(r, c->input, c->output), c->report);
      return kOk;
    }
    const auto t0 = std::chrono::steady_clock::now();
    Warnings w;
    // Reading in its two parts (the file parsed into flat arrays; the mesh built and checked), timed apart for the
    // report: where a large job's read time goes.
    std::chrono::steady_clock::time_point tp;
    Mesh mesh = [&] {
      Stage s("read");
      MeshSoup soup = read_soup(c->input, w);
      tp = std::chrono::steady_clock::now();
      return build_mesh(std::move(soup), w);
    }();
    print_warnings(w);
    const auto t1 = std::chrono::steady_clock::now();
    Progress progress("project", opt.max_uv_error > 0 ? opt.max_rounds : 0);  // rounds of --max-uv-error
    opt.progress = progress.callback();
    const ProjectReport rep = project_mesh(mesh, opt);
    progress.finish();
    const auto t2 = std::chrono::steady_clock::now();
    print_info(describe_surface(rep.surface));
    print_projection_warnings(rep, opt);
    const WriteReport wr = write_mesh_staged(mesh, c->output, c->write);
    const auto t3 = std::chrono::steady_clock::now();
    print_write_report(wr, c->output);
    if (!c->preview.empty()) write_preview(mesh, c->preview, PreviewCli{});
    if (!c->uv_layout.empty()) write_uv_layout(mesh, c->uv_layout, 512);
    if (!c->report.empty()) {
      nlohmann::json j;
      j["input"] = c->input;
      j["output"] = c->output;
      j["projection"] = project_report_json(rep, opt);
      j["uv_quality"] = uv_quality_json(measure_uv_quality(mesh));
      j["write"] = write_report_json(wr);
      j["seconds"] = {{"read", sec(t0, t1)}, {"project", sec(t1, t2)}, {"write", sec(t2, t3)}};
      j["read_seconds"] = {{"parse", sec(t0, tp)}, {"build", sec(tp, t1)}};  // the parts of seconds.read
      write_report(j, c->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
