#include "tiny_font.h"

#include <cctype>
#include <map>

namespace texmap {
namespace {

// Each glyph: 7 rows of 5 columns, top row first; '#' is ink.
const std::map<char, const char*>& glyphs() {
  static const std::map<char, const char*> g = {
      {'0', " ### #   ##  ### # ###  ##   # ### "}, {'1', "  #   ##    #    #    #    #   ### "},
      {'2', " ### #   #    #   #   #   #   #####"}, {'3', "#####   #   #     #     ##   # ### "},
      {'4', "   #   ##  # # #  # #####   #    # "}, {'5', "######    ####     #    ##   # ### "},
      {'6', "  ##  #   #    #### #   ##   # ### "}, {'7', "#####    #   #   #   #    #    #   "},
      {'8', " ### #   ##   # ### #   ##   # ### "}, {'9', " ### #   ##   # ####    #   #  ##  "},
      {'.', "                          ##   ##  "}, {'+', "       #    #  #####  #    #       "},
      {'A', " ### #   ##   #######   ##   ##   #"}, {'C', " ### #   ##    #    #    #   # ### "},
      {'D', "#### #   ##   ##   ##   ##   ##### "}, {'E', "######    #    #### #    #    #####"},
      {'F', "######    #    #### #    #    #    "}, {'H', "#   ##   ##   #######   ##   ##   #"},
      {'I', " ###   #    #    #    #    #   ### "}, {'L', "#    #    #    #    #    #    #####"},
      {'M', "#   ### ### # ## # ##   ##   ##   #"}, {'P', "#### #   ##   ##### #    #    #    "},
      {'R', "#### #   ##   ##### # #  #  # #   #"}, {'S', " ####    #     ###     #    #####  "},
      {'T', "#####  #    #    #    #    #    #  "}, {'X', "#   ##   # # #   #   # # #   ##   #"},
      {'V', "#   ##   ##   ##   ##   # # #   #  "}, {'U', "#   ##   ##   ##   ##   ##   # ### "},
      {'N', "#   ###  ## # ##  ###   ##   ##   #"}, {'O', " ### #   ##   ##   ##   ##   # ### "},
      {'G', " ### #   ##    # ####   ##   # ### "}, {'B', "#### #   ##   ##### #   ##   ##### "},
      {'W', "#   ##   ##   ## # ## # ## # # # # "}, {'K', "#   ##  # # #  ##   # #  #  # #   #"},
      {'Y', "#   ##   # # #   #    #    #    #  "}, {'Z', "#####    #   #   #   #   #    #####"},
      {':', "      ##   ##         ##   ##      "}, {'-', "               #####               "},
      {'/', "    #    #   #   #   #   #    #    "}, {' ', "                                   "}};
  return g;
}

}  // namespace

int text_width(const std::string& text, int scale) { return static_cast<int>(text.size()) * 6 * scale; }

void draw_text(Image& img, int x, int y, const std::string& text, const float rgb[3], int scale) {
  int pen = x;
  for (char ch : text) {
    auto it = glyphs().find(static_cast<char>(std::toupper(static_cast<unsigned char>(ch))));
    if (it != glyphs().end()) {
      const char* g = it->second;
      for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 5; ++col) {
          const int k = row * 5 + col;
          if (g[k] != '#') continue;
          for (int sy = 0; sy < scale; ++sy)
            for (int sx = 0; sx < scale; ++sx) {
              const int px = pen + col * scale + sx, py = y + (6 - row) * scale + sy;
              if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
              for (int c = 0; c < 3 && c < img.channels; ++c) img.at(px, py, c) = rgb[c];
            }
        }
    }
    pen += 6 * scale;
  }
}

}  // namespace texmap
