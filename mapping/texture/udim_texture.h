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

// Reads `path`: one image (with `wrap`), or every tile a UDIM pattern matches (clamped per tile). `needed`: tiles a
// mesh's UVs use; one without a file is a MeshError naming the file it looked for, unless `missing` gives the
// value to read there.
Texture read_texture(const std::string& path, WrapMode wrap, const std::vector<int>& needed = {},
                     std::optional<float> missing = std::nullopt);
std::unique_ptr<Texture> read_texture_ptr(const std::string& path, WrapMode wrap, const std::vector<int>& needed = {},
                                          std::optional<float> missing = std::nullopt);
// The tiles of a UDIM pattern, read (the part of read_texture that finds and checks them).
std::vector<std::pair<int, Image>> read_udim_tiles(const std::string& pattern, const std::vector<int>& needed, bool missing_allowed);

}  // namespace texmap
