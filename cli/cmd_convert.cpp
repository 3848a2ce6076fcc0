// texmap convert IN OUT [options]
#include "cli_common.h"
#include "io_paths.h"
#include "scene_job.h"

#include "mesh/mesh_io.h"
#include "write_options.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace texmap::cli {
namespace {

struct ConvertOptions {
  std::string input, output, report;
  bool in_place = false;
  WriteOptions write;
};

}  // namespace

Runner add_convert_command(CLI::App& app) {
  auto opt = std::make_shared<ConvertOptions>();
  CLI::App* sub = app.add_subcommand("convert", "Convert a mesh between formats, keeping every attribute both can hold.\nglTF to glTF keeps the scene: nodes, materials and every primitive as they were (--draco compresses them, a\nplain output decodes them); glTF to another format writes every instance merged, in world space.");
  sub->add_option("input", opt->input, "Mesh to read (.obj .ply .off .stl .drc .gltf .glb)")->required();
  sub->add_option("output", opt->output, "Mesh to write; format from the extension")->required();
  add_write_options(*sub, opt->write, opt->in_place);
  sub->add_option("--report", opt->report, "Write a JSON report (counts, splits, Draco errors) to FILE ('-' for stdout)");
  return [opt]() {
    IoPlan()
        .read("input", opt->input)
        .write_mesh("output", opt->output, kAddsNothing, opt->write, opt->in_place)
        .write_json("--report", opt->report)
        .check();  // before reading a large input
    Warnings w;
    WriteReport r;
    if (scene_job(opt->input, opt->output, {})) {
      // Scene to scene: nodes, materials, every primitive's accessors as they were (Draco decoded or applied).
      GltfScene scene = [&] {
        Stage s("read");
        return GltfScene::read(opt->input, w);
      }();
      print_warnings(w);
      Stage s("write");
      r = scene.write(opt->output, opt->write);
    } else {
      Mesh mesh = read_mesh_staged(opt->input, w);
      print_warnings(w);
      r = write_mesh_staged(mesh, opt->output, opt->write);
    }
    print_write_report(r, opt->output);
    if (!opt->report.empty()) {
      nlohmann::json j = write_report_json(r);
      j["input"] = opt->input;
      j["output"] = opt->output;
      write_report(j, opt->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
