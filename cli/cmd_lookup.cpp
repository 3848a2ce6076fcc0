// texmap lookup MAP --uv U,V [--uv U,V ...] [--footprint DUDX,DVDX,DUDY,DVDY] [--filter F] [--wrap W] [--json]
#include "cli_common.h"
#include "io_paths.h"
#include "parse_values.h"
#include "texture_options.h"
#include "mesh/udim.h"

#include "mesh/diagnostics.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace texmap::cli {
namespace {

struct LookupCli {
  std::string map;
  std::vector<std::string> uv;
  std::string footprint = "0,0,0,0";
  bool json = false;
  TextureCli tex;
};

}  // namespace

Runner add_lookup_command(CLI::App& app) {
  auto c = std::make_shared<LookupCli>();
  CLI::App* sub = app.add_subcommand(
      "lookup",
      "Sample a map at (u, v) with a filter and a footprint, and print the value of every channel.\n"
      "v = 0 is the bottom row of the image (as OBJ and Blender have it). The footprint is one pixel's\n"
      "parallelogram in texture space: the UV derivatives du/dx, dv/dx, du/dy, dv/dy.");
  sub->add_option("map", c->map, "Image (PNG, EXR, TIFF, JPEG, HDR, PFM; 1 to 4 channels)")->required();
  sub->add_option("--uv", c->uv, "U,V to sample (repeat for more)")->required();
  sub->add_option("--footprint", c->footprint, "DUDX,DVDX,DUDY,DVDY in UV units (default: a point)")->capture_default_str();
  sub->add_flag("--json", c->json, "Print JSON on stdout instead of one line per lookup");
  add_texture_options(*sub, c->tex, true);
  return [c]() {
    IoPlan().read("map", c->map).check();
    const Filter f = parse_filter(c->tex);
    const WrapMode w = parse_wrap(c->tex, WrapMode{});
    const auto fp4 = parse_list(c->footprint, 4, ',', "--footprint", "DUDX,DVDX,DUDY,DVDY");
    const Footprint fp{fp4[0], fp4[1], fp4[2], fp4[3]};
    std::vector<std::vector<double>> uvs;
    for (const auto& s : c->uv) uvs.push_back(parse_list(s, 2, ',', "--uv", "U,V"));
    std::vector<int> tiles;  // UDIM: the tiles the --uv points fall in must exist (or --missing-tile)
    for (const auto& uv : uvs) tiles.push_back(udim_tile(uv[0], uv[1]));
    Texture tex = read_map_staged(c->map, w, c->tex, tiles);
    if (c->tex.channel >= tex.channels()) throw UsageError("--channel " + std::to_string(c->tex.channel) + ": the map has " + std::to_string(tex.channels()) + " channel(s)");
    nlohmann::json j = nlohmann::json::array();
    for (const auto& uv : uvs) {
      float out[4];
      tex.lookup(f, uv[0], uv[1], fp, out);
      nlohmann::json vals = nlohmann::json::array();
      for (int k = 0; k < tex.channels(); ++k)
        if (c->tex.channel < 0 || c->tex.channel == k) vals.push_back(out[k]);
      if (c->json) {
        j.push_back({{"u", uv[0]}, {"v", uv[1]}, {"value", vals}});
      } else {
        std::printf("%.9g %.9g", uv[0], uv[1]);
        for (const auto& x : vals) std::printf(" %.9g", x.get<double>());
        std::printf("\n");
      }
    }
    if (c->json) write_json({{"map", c->map}, {"filter", to_string(f)}, {"lookups", j}}, "-");
    return kOk;
  };
}

}  // namespace texmap::cli
