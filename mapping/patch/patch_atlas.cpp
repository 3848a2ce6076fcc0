#include "patch_atlas.h"

#include "mesh/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace texmap {

PatchAtlas layout_atlas(size_t faces, int size, int gutter, int udim) {
  if (size < 1) throw UsageError(field("PatchAtlas::size") + " must be at least 1");
  if (gutter < 0) throw UsageError(field("PatchAtlas::gutter") + " must not be negative");
  if (udim < 0 || udim > 10) throw UsageError(field("PatchAtlas::udim") + " must be 1..10 tiles across (0: no UDIM)");
  PatchAtlas a;
  a.size = size;
  a.gutter = gutter;
  a.udim = udim;
  if (faces == 0) return a;
  const int n_tiles = std::max(1, udim);
  const size_t per_tile = (faces + n_tiles - 1) / n_tiles;  // faces in each UDIM tile (the last may hold fewer)
  a.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(per_tile))));
  a.rows = static_cast<int>((per_tile + a.columns - 1) / a.columns);
  a.cell_texels = size / a.columns;
  a.tile_texels = a.cell_texels - gutter;
  if (a.tile_texels < 1) {
    const long need = static_cast<long>(a.columns) * (gutter + 1);
    throw UsageError(field("PatchAtlas::size") + " " + std::to_string(size) + " with " + field("PatchAtlas::gutter") + " " + std::to_string(gutter) + " has no room for " +
                     std::to_string(faces) + " tiles (" + std::to_string(a.columns) + " x " + std::to_string(a.rows) +
                     "): use " + field("PatchAtlas::size") + " " + std::to_string(need) + " or more, or a smaller " + field("PatchAtlas::gutter"));
  }
  const int lead = gutter / 2;  // texels before the tile in its cell; gutter - lead after it
  a.tiles.resize(faces);
  for (size_t f = 0; f < faces; ++f) {
    const size_t k = f / per_tile, local = f % per_tile;  // UDIM tile k (u offset k), cell `local` in it
    const int col = static_cast<int>(local % a.columns), row = static_cast<int>(local / a.columns);
    const int x0 = col * a.cell_texels + lead, y0 = row * a.cell_texels + lead;
    AtlasTile& t = a.tiles[f];
    t.u0 = static_cast<double>(k) + static_cast<double>(x0) / size;
    t.v0 = static_cast<double>(y0) / size;
    t.u1 = static_cast<double>(k) + static_cast<double>(x0 + a.tile_texels) / size;
    t.v1 = static_cast<double>(y0 + a.tile_texels) / size;
  }
  return a;
}

}  // namespace texmap
