// texmap solid IN -o OUT --noise perlin|fbm|turbulence --as color|displace [--frequency F] [--octaves N]
//   [--lacunarity L] [--gain G] [--seed S] [--frame TX,TY,TZ,SX,SY,SZ] [--scale S] [--tolerance T] [--report FILE.json]
#include "cli_common.h"
#include "report_json.h"
#include "io_paths.h"
#include "parse_values.h"
#include "preview_options.h"
#include "write_options.h"

#include "mapping/displace/displace.h"
#include "mapping/procedural/solid_texture.h"
#include "mapping/procedural/volume.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>

namespace texmap::cli {
namespace {

struct SolidCli {
  std::string volume;
  std::string input, output, noise = "fbm", as = "color", frame = "0,0,0,1,1,1", report, preview;
  // --frequency, --octaves, --lacunarity, --gain bound to the noise's own parameters (the command starts at 4 cycles
  // per unit rather than the library's 1: a unit-sized object gets visible detail).
  NoiseParams params = [] {
    NoiseParams p;
    p.frequency = 4;
    return p;
  }();
  uint32_t seed = SolidOptions{}.seed;
  // --scale, --midlevel, --tolerance, --max-faces of --as displace, bound to the displacement's options (the command's
  // scale is 0.05 object units per unit of noise rather than the library's 1: noise spans [-1,1]).
  DisplaceOptions disp = [] {
    DisplaceOptions o;
    o.scale = 0.05;
    return o;
  }();
  bool no_band_limit = false, in_place = false;
  WriteOptions write;
};

}  // namespace

Runner add_solid_command(CLI::App& app) {
  auto c = std::make_shared<SolidCli>();
  CLI::App* sub = app.add_subcommand(
      "solid",
      "Apply a procedural solid texture in the object's own space, as vertex colours or as displacement.\n"
      "The texture point of an object point p is w = (p - T) * S (--frame TX,TY,TZ,SX,SY,SZ), so moving the object\n"
      "together with its frame never makes the texture swim. Noise: improved Perlin gradient noise (zero at lattice\n"
      "points, in [-1,1]), fBm = sum gain^i noise(F L^i w), turbulence = sum gain^i |noise(F L^i w)|, seeded and\n"
      "deterministic. Band-limited: an octave is kept while its frequency times the local spacing (the mean edge\n"
      "length at a vertex, or the tessellation's spacing when displacing) is at most 1/2; the last one kept fades;\n"
      "for turbulence each dropped octave adds its mean so the average does not shift. Values are normalized by the\n"
      "sum of the octaves' amplitudes: [-1,1] (colour 0.5 + 0.5 v) or [0,1] for turbulence (colour v).\n"
      "--volume reads a stack of slices instead (CT-like data), trilinear with its own 3-D mip pyramid.\n"
      "--as displace moves points along the normal by --scale x (value - --midlevel) through the adaptive\n"
      "displacement of texmap displace, with --tolerance deciding where to refine.");
  sub->add_option("input", c->input, "Mesh to read")->required();
  sub->add_option("-o,--output", c->output, "Mesh to write")->required();
  CLI::Option* noise = sub->add_option("--noise", c->noise, "Noise")->capture_default_str()->check(CLI::IsMember({"perlin", "fbm", "turbulence"}));
  sub->add_option("--volume", c->volume,
                  "Instead of noise, a volume over the unit cube of texture space: numbered slices ('ct_%03d.png', from "
                  "0 or 1 to the first missing) or a multi-page TIFF; channel 0, trilinear, with its own 3-D mip pyramid")
      ->excludes(noise);
  sub->add_option("--as", c->as, "What to do with it")->capture_default_str()->check(CLI::IsMember({"color", "displace"}));
  sub->add_option("--frequency", c->params.frequency, "Frequency of the first octave, cycles per unit of texture space")->capture_default_str();
  sub->add_option("--octaves", c->params.octaves, "Octaves at most")->capture_default_str()->check(CLI::Range(1, 32));
  sub->add_option("--lacunarity", c->params.lacunarity, "Frequency ratio between octaves")->capture_default_str();
  sub->add_option("--gain", c->params.gain, "Amplitude ratio between octaves")->capture_default_str();
  sub->add_option("--seed", c->seed, "Seed of the noise")->capture_default_str();
  sub->add_option("--frame", c->frame, "TX,TY,TZ,SX,SY,SZ: texture space = (object point - T) * S")->capture_default_str();
  sub->add_flag("--no-band-limit", c->no_band_limit, "Sum every octave whatever the sampling (aliases on coarse meshes)");
  sub->add_option("--scale", c->disp.scale, "--as displace: displacement of a value of 1, object units")->capture_default_str();
  sub->add_option("--midlevel", c->disp.midlevel, "--as displace: value that does not move the surface")->capture_default_str();
  sub->add_option("--tolerance", c->disp.tolerance, "--as displace: largest distance to the exact displaced surface (default 1e-3 of the bounding-box diagonal)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-faces", c->disp.max_faces, "--as displace: stop refining at this many faces")->capture_default_str();
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render the result to this PNG");
  add_write_options(*sub, c->write, c->in_place);
  name_fields(*sub, {{"NoiseParams::frequency", "--frequency"}, {"NoiseParams::lacunarity", "--lacunarity"},
                     {"NoiseParams::octaves", "--octaves"}, {"NoiseParams::gain", "--gain"}, {"SolidOptions::volume", "--volume"},
                     {"SolidOptions::frame", "--frame"}});
  return [c]() {
    IoPlan()
        .read("input", c->input)
        .reads("--volume", c->volume.empty() ? std::vector<std::string>{} : volume_files(c->volume))
        .write_mesh("-o", c->output, c->as == "color" ? kAddsColors : kAddsNothing, c->write, c->in_place)
        .write_json("--report", c->report)
        .write_image("--preview", c->preview)
        .check();
    const auto fr = parse_list(c->frame, 6, ',', "--frame", "TX,TY,TZ,SX,SY,SZ");
    SolidOptions so;
    so.kind = noise_from_string(c->noise);
    so.params = c->params;
    so.seed = c->seed;
    so.offset = Vec3d(fr[0], fr[1], fr[2]);
    so.scale = Vec3d(fr[3], fr[4], fr[5]);
    so.band_limit = !c->no_band_limit;
    if (!c->volume.empty()) so.volume = std::make_shared<const Volume>(read_volume(c->volume));
    const SolidTexture tex(so);
    Warnings w;
    Mesh mesh = read_mesh_staged(c->input, w);
    print_warnings(w);
    const auto t0 = std::chrono::steady_clock::now();
    nlohmann::json j = {{"input", c->input}, {"output", c->output}, {"noise", c->volume.empty() ? c->noise : "volume"}, {"as", c->as},
                        {"frequency", so.params.frequency}, {"octaves", so.params.octaves}, {"lacunarity", so.params.lacunarity},
                        {"gain", so.params.gain}, {"seed", c->seed}, {"band_limited", so.band_limit}};
    if (c->as == "color") {
      const SolidColorReport r = bake_solid_color(mesh, tex);
      j["mean_octaves_kept"] = r.mean_octaves;
      print_info("coloured " + std::to_string(r.vertices) + " vertices (mean octaves kept " + std::to_string(r.mean_octaves) + ")");
    } else {
      DisplaceOptions o = c->disp;
      Progress progress("displace", o.max_rounds);
      o.progress = progress.callback();
      const HeightSource src = [&tex](const Vec3d& p, const Vec2d&, double, double h) { return tex.value(p, h); };
      const DisplaceReport r = displace_mesh(mesh, src, false, o);
      print_warnings(r.warnings);
      progress.finish();
      if (!r.tolerance_reached) print_info("warning: the tolerance was not reached (stopped at " + std::to_string(r.faces_out) + " faces)");
      j["displace"] = displace_report_json(r, false);
    }
    j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const WriteReport wr = write_mesh_staged(mesh, c->output, c->write);
    print_write_report(wr, c->output);
    if (!c->preview.empty()) {
      PreviewCli p;
      p.vertex_colors = c->as == "color";  // show the colours just made
      p.mesh_normals = true;
      write_preview(mesh, c->preview, p);
    }
    j["write"] = write_report_json(wr);
    if (!c->report.empty()) write_report(j, c->report);
    return kOk;
  };
}

}  // namespace texmap::cli
