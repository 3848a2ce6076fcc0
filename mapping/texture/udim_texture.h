// Maps given as UDIM tile patterns (tex.<UDIM>.exr, tex_<UVTILE>.png, tex_<u>_<v>.tif; mesh/udim.h) read into one
// tiled Texture; any other path is one image.
#pragma once

#include "texture.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace texmap {

// The files beside the pattern that match it, with their tiles, ascending ({} for a path that is not a pattern).
std::vector<std::pair<int, std::string>> udim_tile_files(const std::string& pattern);

// A map as read from disk, before it becomes a texture: one image, or the tiles a UDIM pattern matches (with
// their ids). Read once, it can make a texture for each of several meshes.
struct MapData {
  std::string path;
  bool tiled = false;
  std::vector<std::pair<int, Image>> images;  // (tile id, image); a single image has id 0
  std::vector<int> tile_ids() const;
};
MapData read_map_data(const std::string& path);  // MeshError when a UDIM pattern matches no file
// A tile `needed` (the UVs reach it) without a file is a MeshError naming the file looked for, unless missing
// values are allowed.
void check_tiles(const MapData& map, const std::vector<int>& needed, bool missing_allowed);
// The texture: one image with `wrap`, or the tiles clamped each (`missing` where a tile has no image).
Texture make_texture(MapData&& map, WrapMode wrap, std::optional<float> missing);
std::unique_ptr<Texture> make_texture_ptr(MapData&& map, WrapMode wrap, std::optional<float> missing);
std::unique_ptr<Texture> make_texture_ptr(const MapData& map, WrapMode wrap, std::optional<float> missing);  // copies

// Reads `path` and makes its texture, the tiles `needed` checked (read_map_data, check_tiles, make_texture).
Texture read_texture(const std::string& path, WrapMode wrap, const std::vector<int>& needed = {},
                     std::optional<float> missing = std::nullopt);

}  // namespace texmap
