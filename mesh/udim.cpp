#include "udim.h"

#include <algorithm>
#include <cmath>

namespace texmap {

int udim_tile(double u, double v, UvWrap wrap) {
  const double tu = wrap.u ? (std::isfinite(u) ? 0.0 : NAN) : std::floor(u), tv = wrap.v ? (std::isfinite(v) ? 0.0 : NAN) : std::floor(v);
  if (!(tu >= 0 && tu <= 9 && tv >= 0 && tv < 1000)) return -1;
  return 1001 + static_cast<int>(tu) + 10 * static_cast<int>(tv);
}

std::vector<int> udim_tiles(const Mesh& mesh, UvWrap wrap) {
  std::vector<int> tiles;
  if (!mesh.attrs.corner_uvs) return {1001};
  std::vector<Vec2d> uv;
  for (auto f : mesh.om.faces()) {
    uv.clear();
    for (auto h : mesh.om.fh_range(f)) uv.push_back(mesh.om.texcoord2D(h));
    for (size_t k = 1; k + 1 < uv.size(); ++k) {
      const Vec2d c = (uv[0] + uv[k] + uv[k + 1]) / 3.0;
      const int t = udim_tile(c[0], c[1], wrap);
      if (t > 0) tiles.push_back(t);
    }
  }
  std::sort(tiles.begin(), tiles.end());
  tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
  if (tiles.empty()) tiles.push_back(1001);
  return tiles;
}

namespace {
bool replace(std::string& s, const std::string& token, const std::string& by) {
  const size_t at = s.find(token);
  if (at == std::string::npos) return false;
  s.replace(at, token.size(), by);
  return true;
}
}  // namespace

std::string udim_file(const std::string& pattern, int tile) {
  std::string s = pattern;
  const int tu = (tile - 1001) % 10, tv = (tile - 1001) / 10;
  if (replace(s, "<UDIM>", std::to_string(tile))) return s;
  if (replace(s, "<UVTILE>", "u" + std::to_string(tu + 1) + "_v" + std::to_string(tv + 1))) return s;
  if (s.find("<u>") != std::string::npos && s.find("<v>") != std::string::npos) {
    replace(s, "<u>", std::to_string(tu));
    replace(s, "<v>", std::to_string(tv));
  }
  return s;
}

bool is_udim_pattern(const std::string& p) {
  return p.find("<UDIM>") != std::string::npos || p.find("<UVTILE>") != std::string::npos ||
         (p.find("<u>") != std::string::npos && p.find("<v>") != std::string::npos);
}

}  // namespace texmap
