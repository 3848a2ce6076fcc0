#include "udim_texture.h"

#include "image.h"
#include "mesh/diagnostics.h"
#include "mesh/udim.h"

#include <algorithm>
#include <filesystem>
#include <cstring>
#include <regex>

namespace texmap {

std::vector<std::pair<int, std::string>> udim_tile_files(const std::string& pattern) {
  if (!is_udim_pattern(pattern)) return {};
  namespace fs = std::filesystem;
  const fs::path p(pattern);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  // The file name as a regular expression: the text escaped, the token a group of digits.
  const std::string name = p.filename().string();
  std::string re;
  int kind = 0;  // 1 <UDIM>, 2 <UVTILE>, 3 <u>_<v>
  for (size_t i = 0; i < name.size();) {
    auto starts = [&](const char* t) { return name.compare(i, std::strlen(t), t) == 0; };
    if (starts("<UDIM>")) re += "(\\d{4})", kind = 1, i += 6;
    else if (starts("<UVTILE>")) re += "u(\\d+)_v(\\d+)", kind = 2, i += 8;
    else if (starts("<u>")) re += "(\\d+)", kind = 3, i += 3;
    else if (starts("<v>")) re += "(\\d+)", i += 3;
    else {
      if (std::strchr(".^$|()[]{}*+?\\", name[i])) re += '\\';
      re += name[i++];
    }
  }
  const std::regex rx(re);
  std::vector<std::pair<int, std::string>> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (!std::regex_match(f, m, rx)) continue;
    // The tile's column and row, 0-based; a name outside the ten columns (u11_v1) is not a tile.
    long tu = 0, tv = 0;
    if (m[1].length() > 6 || (m.size() > 2 && m[2].length() > 6)) continue;
    if (kind == 1) {
      const long t = std::stol(m[1]) - 1001;
      if (t < 0) continue;
      tu = t % 10, tv = t / 10;
    } else if (kind == 2) {
      tu = std::stol(m[1]) - 1, tv = std::stol(m[2]) - 1;
    } else {
      tu = std::stol(m[1]), tv = std::stol(m[2]);
    }
    if (tu < 0 || tu > 9 || tv < 0 || tv > 899) continue;
    out.push_back({static_cast<int>(1001 + tu + 10 * tv), (dir / f).string()});
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> MapData::tile_ids() const {
  std::vector<int> ids;
  if (tiled)
    for (const auto& [id, img] : images) ids.push_back(id);
  return ids;
}

MapData read_map_data(const std::string& path) {
  MapData m;
  m.path = path;
  m.tiled = is_udim_pattern(path);
  if (!m.tiled) {
    m.images.push_back({0, read_image(path)});
    return m;
  }
  const auto files = udim_tile_files(path);
  if (files.empty()) throw MeshError(path, "no file matches this UDIM pattern (looked for " + udim_file(path, 1001) + ", ...)");
  for (const auto& [t, f] : files) m.images.push_back({t, read_image(f)});
  return m;
}

void check_tiles(const MapData& map, const std::vector<int>& needed, bool missing_allowed) {
  if (!map.tiled || missing_allowed) return;
  const std::vector<int> have = map.tile_ids();
  for (int t : needed)
    if (std::find(have.begin(), have.end(), t) == have.end())
      throw MeshError(udim_file(map.path, t), "UDIM tile " + std::to_string(t) + " is missing: the UVs reach it (give " +
                                                  field("UdimOptions::missing") + " VALUE to read it as a constant)");
}

Texture make_texture(MapData&& map, WrapMode wrap, std::optional<float> missing) {
  if (!map.tiled) return Texture(std::move(map.images.front().second), wrap);
  return Texture(std::move(map.images), missing.value_or(0.0f));
}

std::unique_ptr<Texture> make_texture_ptr(MapData&& map, WrapMode wrap, std::optional<float> missing) {
  if (!map.tiled) return std::make_unique<Texture>(std::move(map.images.front().second), wrap);
  return std::make_unique<Texture>(std::move(map.images), missing.value_or(0.0f));
}

std::unique_ptr<Texture> make_texture_ptr(const MapData& map, WrapMode wrap, std::optional<float> missing) {
  if (!map.tiled) return std::make_unique<Texture>(map.images.front().second, wrap);
  return std::make_unique<Texture>(map.images, missing.value_or(0.0f));
}

Texture read_texture(const std::string& path, WrapMode wrap, const std::vector<int>& needed, std::optional<float> missing) {
  MapData m = read_map_data(path);
  check_tiles(m, needed, missing.has_value());
  return make_texture(std::move(m), wrap, missing);
}

}  // namespace texmap
