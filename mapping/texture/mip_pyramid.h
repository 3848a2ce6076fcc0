// Mip-map pyramid (seed: "pre average the texels by combining 4 neighbouring texels into one texel recursively").
// Level k+1 has ceil(n / 2) texels along an axis of n; texel i averages texels 2i and 2i+1 of the level below, or
// just 2i where 2i+1 is past the edge (odd sizes), so every level is an exact box average of the one below.
// The last level is 1 x 1.
#pragma once

#include "image.h"

#include <vector>

namespace texmap {

std::vector<Image> build_pyramid(const Image& base);

}  // namespace texmap
