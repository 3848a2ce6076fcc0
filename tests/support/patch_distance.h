// The distance of a patch tessellation from its surface, measured densely: at 10 barycentric points of every
// triangle and 9 bilinear points of every quad, the facet's point against the surface at the same parameter (the
// corners' domain coordinates recovered from their atlas UVs; an upper bound of the distance to the surface).
// For tests and benchmarks of --uv patch tessellations of quad and triangle faces.
#pragma once

#include "mapping/patch/patch_atlas.h"
#include "mapping/patch/tessellate_patches.h"

namespace texmap::test {

double facet_distance(const PatchSet& surface, const PatchTessellation& t, const PatchAtlas& atlas);

}  // namespace texmap::test
