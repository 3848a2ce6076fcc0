#include "texture_options.h"

#include "cli_common.h"

#include "mesh/diagnostics.h"

#include <CLI/CLI.hpp>

namespace texmap::cli {

const char* const kFilterHelp =
    "Texture filter: nearest | bilinear (no footprint) | trilinear (mip-map) | sat (box average over the footprint's "
    "bounding rectangle from a summed-area table: exact for axis-aligned boxes) | ewa (elliptical Gaussian over the "
    "footprint on the right mip level). Default ewa: in the README's measurements it has the lowest error on "
    "anisotropic footprints (under 0.05 of the map's deviation) at 1-2x trilinear's cost";

void add_texture_options(CLI::App& sub, TextureCli& t, bool with_channel) {
  if (with_channel) name_fields(sub, {{"channel", "--channel"}});
  sub.add_option("--filter", t.filter, kFilterHelp)->capture_default_str()->check(CLI::IsMember({"nearest", "bilinear", "trilinear", "sat", "ewa"}));
  sub.add_option("--wrap", t.wrap,
                 "Wrap mode past the map's edges, MODE or U_MODE,V_MODE, each periodic | clamp | mirror | black "
                 "(default: clamp; periodic in u where the mapping is periodic)");
  if (with_channel)
    sub.add_option("--channel", t.channel,
                   "Which channel to read (0 = R or the only channel); maps are data: no colour transform is applied, "
                   "8/16-bit values are scaled to [0, 1]");
}

Filter parse_filter(const TextureCli& t) { return filter_from_string(t.filter); }

WrapMode parse_wrap(const TextureCli& t, WrapMode fallback) {
  if (t.wrap.empty()) return fallback;
  const size_t comma = t.wrap.find(',');
  WrapMode w;
  if (comma == std::string::npos) {
    w.u = w.v = wrap_from_string(t.wrap);
  } else {
    w.u = wrap_from_string(t.wrap.substr(0, comma));
    w.v = wrap_from_string(t.wrap.substr(comma + 1));
  }
  return w;
}

}  // namespace texmap::cli
