// The options every command that samples a map shares: --filter, --wrap, --channel.
#pragma once

#include "mapping/texture/texture.h"
#include "mapping/texture/udim_texture.h"
#include "mesh/mesh.h"

#include <cmath>
#include <memory>
#include <vector>

#include <string>

namespace CLI {
class App;
}

namespace texmap::cli {

struct TextureCli {
  std::string filter = "ewa";
  std::string wrap;  // "" = the command's default (periodic in u for cylinder and sphere mappings)
  int channel = -1;  // -1: all channels (lookup) or the first (height maps)
  double missing_tile = std::nan("");  // --missing-tile: the value of a UDIM tile without a file (NaN: an error)
};

// Adds --filter, --wrap and (when with_channel) --channel to a command.
void add_texture_options(CLI::App& sub, TextureCli& t, bool with_channel);
Filter parse_filter(const TextureCli& t);
// "MODE" for both axes or "U_MODE,V_MODE"; `fallback` when t.wrap is empty.
WrapMode parse_wrap(const TextureCli& t, WrapMode fallback);
// Reads a map (a file, or a UDIM pattern such as tex.<UDIM>.exr: every tile beside it; the tiles `mesh`'s UVs use
// must exist unless --missing-tile), as a "read image" stage.
Texture read_map_staged(const std::string& path, WrapMode wrap, const TextureCli& t, const Mesh* mesh = nullptr);
Texture read_map_staged(const std::string& path, WrapMode wrap, const TextureCli& t, const std::vector<int>& tiles);
// For several meshes (a scene's): the map read once, then each mesh's texture made from it (its wrap, the tiles
// its UVs reach checked; the images copied).
MapData read_map_data_staged(const std::string& path, const TextureCli& t);
std::unique_ptr<Texture> texture_for(const MapData& map, WrapMode wrap, const TextureCli& t, const Mesh& mesh);
std::unique_ptr<Texture> read_map_staged_ptr(const std::string& path, WrapMode wrap, const TextureCli& t, const Mesh* mesh = nullptr);

// Help text shared by the commands: how filters trade speed for accuracy (README table) and channel choice.
extern const char* const kFilterHelp;

}  // namespace texmap::cli
