// The atlas of `--uv patch`: every face's unit parameter square gets its own tile of an N x N texture, tiles on a
// grid aligned to texel boundaries and separated by at least G texels (G/2 from the texture's border), so no two
// tiles overlap and a mip-mapped lookup near one tile's edge does not reach its neighbour at the finest G/2 levels.
#pragma once

#include "mesh/mesh.h"

#include <cstddef>
#include <vector>

namespace texmap {

struct AtlasTile {
  double u0, v0, u1, v1;  // the rectangle [0,1]^2 of the face's domain maps to (u = u0 + s (u1 - u0), ...)
  Vec2d map(double s, double t) const { return Vec2d(u0 + s * (u1 - u0), v0 + t * (v1 - v0)); }
};

struct PatchAtlas {
  int size = 0, gutter = 0;
  int udim = 0;                          // UDIM tiles across (0: the unit square only); each tile is size x size
  int columns = 0, rows = 0;             // the grid in each UDIM tile (or the unit square)
  int cell_texels = 0, tile_texels = 0;  // grid pitch and tile side, in texels
  std::vector<AtlasTile> tiles;          // one per face
};

// Throws UsageError naming the smallest --atlas-size that fits when `faces` tiles of at least one texel do not.
// `udim` > 0 (1..10): the faces are spread over that many UDIM tiles in a row (1001, 1002, ...), each an N x N
// texture with its own grid, so no face's tile crosses a UDIM edge.
PatchAtlas layout_atlas(size_t faces, int size, int gutter, int udim = 0);

}  // namespace texmap
