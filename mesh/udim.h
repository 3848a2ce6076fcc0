// UDIM tiles: the unit squares of UV space numbered 1001 + u_tile + 10 v_tile (u_tile 0..9, v_tile >= 0), as Mari,
// Substance and OpenImageIO's <UDIM> name them.
#pragma once

#include "mesh.h"

#include <string>
#include <vector>

namespace texmap {

// UVs periodic along u and/or v (as a sphere, cylinder or torus projection makes them: a face across the seam reaches
// past 0 or 1 and means the same texels one period over). A periodic axis has no tiles: its coordinate is taken
// modulo 1.
struct UvWrap {
  bool u = false, v = false;
};

// The tile holding (u, v), with (u, v) inside it in [0, 1); -1 when u is outside 0..10 or v below 0 (no tile).
int udim_tile(double u, double v, UvWrap wrap = {});
// The tiles a mesh's faces use, each triangle (fan) by its UV centroid, ascending; {1001} when it has none.
std::vector<int> udim_tiles(const Mesh& mesh, UvWrap wrap = {});
// A file name pattern with <UDIM>, <UVTILE> (u<U>_v<V>, 1-based) or <u>_<v> (0-based) replaced for `tile`;
// the pattern itself when it holds none of them.
std::string udim_file(const std::string& pattern, int tile);
bool is_udim_pattern(const std::string& pattern);

}  // namespace texmap
