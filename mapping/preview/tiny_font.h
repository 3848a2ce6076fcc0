// A 5 x 7 bitmap font for the few labels the pictures carry (digits, '.', '+', and upper-case letters).
#pragma once

#include "mapping/texture/image.h"

#include <string>

namespace texmap {

// Draws `text` with its lower-left corner at (x, y) (image rows up), each glyph `scale` pixels per dot.
void draw_text(Image& img, int x, int y, const std::string& text, const float rgb[3], int scale = 1);
// Width in pixels of `text`.
int text_width(const std::string& text, int scale = 1);

}  // namespace texmap
