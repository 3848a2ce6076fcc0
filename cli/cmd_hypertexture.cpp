// texmap hypertexture -o OUT --base sphere|box|MESH [--radius R] [--noise ...] [--amplitude A] [--bias B] [--gain G]
//   [--soft W] [--size S] [--distance D] [--report FILE.json]
#include "cli_common.h"
#include "io_paths.h"
#include "preview_options.h"
#include "write_options.h"

#include "mapping/hypertexture/hypertexture.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <sys/resource.h>

namespace texmap::cli {
namespace {

struct HyperCli {
  std::string output, base = "sphere", noise = "fbm", report, preview;
  // Every number is bound to the library's option (and its default); the runner fills base, mesh and noise_kind.
  HyperOptions opt;
  WriteOptions write;
  bool in_place = false;
};

}  // namespace

Runner add_hypertexture_command(CLI::App& app) {
  auto c = std::make_shared<HyperCli>();
  CLI::App* sub = app.add_subcommand(
      "hypertexture",
      "Make a closed surface from a density (Perlin & Hoffert's hypertexture): the texture itself determines the shape.\n"
      "Density: 1 inside the base shape, 0 outside, linear across a soft region of width --soft around its surface,\n"
      "plus --amplitude x noise inside that region, then bias and gain; the surface is where it crosses 1/2, meshed with\n"
      "CGAL Mesh_3 (facet angle 25 degrees, --size, --distance). Seeds come from the surface crossings of a 24^3 grid,\n"
      "so separate pieces are all found. The report says whether the result is closed and free of self-intersections.");
  sub->add_option("-o,--output", c->output, "Mesh to write")->required();
  sub->add_option("--base", c->base, "sphere, box, or a closed mesh file")->capture_default_str();
  sub->add_option("--radius", c->opt.radius, "Sphere radius or box half size, object units")->capture_default_str();
  sub->add_option("--noise", c->noise, "Noise")->capture_default_str()->check(CLI::IsMember({"perlin", "fbm", "turbulence"}));
  sub->add_option("--frequency", c->opt.noise.frequency, "Noise frequency, cycles per object unit")->capture_default_str();
  sub->add_option("--octaves", c->opt.noise.octaves, "Noise octaves")->capture_default_str()->check(CLI::Range(1, 16));
  sub->add_option("--lacunarity", c->opt.noise.lacunarity, "Frequency ratio between octaves")->capture_default_str();
  sub->add_option("--persistence", c->opt.noise.gain, "Amplitude ratio between octaves")->capture_default_str();
  sub->add_option("--seed", c->opt.seed, "Noise seed")->capture_default_str();
  sub->add_option("--amplitude", c->opt.amplitude, "Noise added to the density in the soft region")->capture_default_str();
  sub->add_option("--bias", c->opt.bias, "Perlin & Hoffert bias, in (0, 1); 0.5 = none")->capture_default_str();
  sub->add_option("--gain", c->opt.gain, "Perlin & Hoffert gain, in (0, 1); 0.5 = none")->capture_default_str();
  sub->add_option("--soft", c->opt.soft, "Width of the soft region around the base surface, object units")->capture_default_str();
  sub->add_option("--size", c->opt.size, "Facet size, object units")->capture_default_str();
  sub->add_option("--distance", c->opt.distance, "Facet distance to the surface, object units")->capture_default_str();
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG");
  add_write_options(*sub, c->write, c->in_place);
  name_fields(*sub, {{"HyperOptions::soft", "--soft"}, {"HyperOptions::size", "--size"}, {"HyperOptions::distance", "--distance"},
                     {"HyperOptions::radius", "--radius"}, {"HyperOptions::bias", "--bias"}, {"HyperOptions::gain", "--gain"},
                     {"NoiseParams::frequency", "--frequency"}, {"NoiseParams::lacunarity", "--lacunarity"},
                     {"NoiseParams::octaves", "--octaves"}, {"NoiseParams::gain", "--persistence"}});
  return [c]() {
    const bool base_file = c->base != "sphere" && c->base != "box";
    IoPlan()
        .read("--base", base_file ? c->base : std::string())
        .write_mesh("-o", c->output, kAddsNothing, c->write, c->in_place)
        .write_json("--report", c->report)
        .write_image("--preview", c->preview)
        .check();
    HyperOptions o = c->opt;
    if (c->base == "sphere") o.base = HyperBase::Sphere;
    else if (c->base == "box") o.base = HyperBase::Box;
    else {
      Warnings w;
      o.base = HyperBase::Mesh;
      o.mesh = std::make_shared<const Mesh>(read_mesh_staged(c->base, w));
      print_warnings(w);
    }
    o.noise_kind = c->noise == "perlin" ? 0 : c->noise == "fbm" ? 1 : 2;
    const auto t0 = std::chrono::steady_clock::now();
    HyperReport r;
    Stage mesh_stage("mesh hypertexture");  // CGAL's surface mesher
    Mesh m = hypertexture(o, r);
    mesh_stage.finish();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    print_info("hypertexture: " + std::to_string(r.faces) + " triangles, " + std::to_string(r.components) + " component(s), " +
               (r.closed ? "closed" : "NOT closed") + (r.self_intersecting ? ", SELF-INTERSECTING" : ", no self-intersections"));
    const WriteReport wr = write_mesh_staged(m, c->output, c->write);
    print_write_report(wr, c->output);
    if (!c->preview.empty()) write_preview(m, c->preview, PreviewCli{});
    if (!c->report.empty()) {
      struct rusage ru {};
      getrusage(RUSAGE_SELF, &ru);
      write_report({{"output", c->output}, {"base", c->base}, {"vertices", r.vertices}, {"faces", r.faces},
                  {"components", r.components}, {"seeds", r.seeds}, {"closed", r.closed},
                  {"self_intersecting", r.self_intersecting}, {"seconds", secs}, {"peak_memory_mb", ru.ru_maxrss / 1024.0},
                  {"write", write_report_json(wr)}},
                 c->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
