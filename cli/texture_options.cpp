#include "texture_options.h"

#include "cli_common.h"

#include "mapping/texture/udim_texture.h"
#include "mesh/diagnostics.h"
#include "mesh/udim.h"

#include <optional>

#include <CLI/CLI.hpp>

namespace texmap::cli {

const char* const kFilterHelp =
    "Texture filter: nearest | bilinear (no footprint) | trilinear (mip-map) | sat (box average over the footprint's "
    "bounding rectangle from a summed-area table: exact for axis-aligned boxes) | ewa (elliptical Gaussian over the "
    "footprint on the right mip level). Default ewa: in the README's measurements it has the lowest error on "
    "anisotropic footprints (under 0.05 of the map's deviation) at 1-2x trilinear's cost";

void add_texture_options(CLI::App& sub, TextureCli& t, bool with_channel) {
  if (with_channel) name_fields(sub, {{"channel", "--channel"}});
  name_fields(sub, {{"UdimOptions::missing", "--missing-tile"}});
  sub.add_option("--missing-tile", t.missing_tile,
                 "UDIM maps (tex.<UDIM>.exr, tex_<UVTILE>.png, tex_<u>_<v>.tif): the value read in a tile that has no "
                 "file (default: such a tile is an error naming it)");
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

namespace {
std::vector<int> tiles_of(const Mesh* mesh) { return mesh ? udim_tiles(*mesh) : std::vector<int>{}; }
std::optional<float> missing_of(const TextureCli& t) {
  return std::isnan(t.missing_tile) ? std::nullopt : std::optional<float>(static_cast<float>(t.missing_tile));
}
}  // namespace

MapData read_map_data_staged(const std::string& path, const TextureCli& t) {
  Stage s("read image");
  MapData m = read_map_data(path);
  if (m.tiled) {  // which tiles it has, and that --wrap does not apply to them
    if (!t.wrap.empty()) print_info("note: --wrap does not apply to UDIM tiles: each is clamped at its edges");
    std::string list;
    for (int id : m.tile_ids()) list += (list.empty() ? "" : " ") + std::to_string(id);
    print_info("UDIM map " + path + ": tiles " + list);
  }
  return m;
}

Texture read_map_staged(const std::string& path, WrapMode wrap, const TextureCli& t, const std::vector<int>& tiles) {
  MapData m = read_map_data_staged(path, t);
  check_tiles(m, tiles, !std::isnan(t.missing_tile));
  return make_texture(std::move(m), wrap, missing_of(t));
}

Texture read_map_staged(const std::string& path, WrapMode wrap, const TextureCli& t, const Mesh* mesh) {
  return read_map_staged(path, wrap, t, tiles_of(mesh));
}

std::unique_ptr<Texture> read_map_staged_ptr(const std::string& path, WrapMode wrap, const TextureCli& t, const Mesh* mesh) {
  MapData m = read_map_data_staged(path, t);
  check_tiles(m, tiles_of(mesh), !std::isnan(t.missing_tile));
  return make_texture_ptr(std::move(m), wrap, missing_of(t));
}

std::unique_ptr<Texture> texture_for(const MapData& map, WrapMode wrap, const TextureCli& t, const Mesh& mesh) {
  check_tiles(map, udim_tiles(mesh), !std::isnan(t.missing_tile));
  return make_texture_ptr(map, wrap, missing_of(t));
}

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
