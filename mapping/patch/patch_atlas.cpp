#include "patch_atlas.h"

#include "mesh/diagnostics.h"

#include <cmath>
#include <string>

namespace texmap {

PatchAtlas layout_atlas(size_t faces, int size, int gutter) {
  if (size < 1) throw UsageError(field("PatchAtlas::size") + " must be at least 1");
  if (gutter < 0) throw UsageError(field("PatchAtlas::gutter") + " must not be negative");
  PatchAtlas a;
  a.size = size;
  a.gutter = gutter;
  if (faces == 0) return a;
  a.columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(faces))));
  a.rows = static_cast<int>((faces + a.columns - 1) / a.columns);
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
    const int col = static_cast<int>(f % a.columns), row = static_cast<int>(f / a.columns);
    const int x0 = col * a.cell_texels + lead, y0 = row * a.cell_texels + lead;
    AtlasTile& t = a.tiles[f];
    t.u0 = static_cast<double>(x0) / size;
    t.v0 = static_cast<double>(y0) / size;
    t.u1 = static_cast<double>(x0 + a.tile_texels) / size;
    t.v1 = static_cast<double>(y0 + a.tile_texels) / size;
  }
  return a;
}

}  // namespace texmap
