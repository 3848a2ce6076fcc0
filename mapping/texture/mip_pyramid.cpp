#include "mip_pyramid.h"

namespace texmap {

std::vector<Image> build_pyramid(const Image& base) {
  std::vector<Image> levels{base};
  while (levels.back().width > 1 || levels.back().height > 1) {
    const Image& a = levels.back();
    Image b;
    b.width = (a.width + 1) / 2;
    b.height = (a.height + 1) / 2;
    b.channels = a.channels;
    b.texels.assign(static_cast<size_t>(b.width) * b.height * b.channels, 0.f);
    for (int y = 0; y < b.height; ++y) {
      const int y0 = 2 * y, y1 = std::min(2 * y + 1, a.height - 1);
      for (int x = 0; x < b.width; ++x) {
        const int x0 = 2 * x, x1 = std::min(2 * x + 1, a.width - 1);
        const int nx = x1 - x0 + 1, ny = y1 - y0 + 1;
        for (int c = 0; c < a.channels; ++c) {
          double s = 0;
          for (int yy = y0; yy <= y1; ++yy)
            for (int xx = x0; xx <= x1; ++xx) s += a.at(xx, yy, c);
          b.at(x, y, c) = static_cast<float>(s / (nx * ny));
        }
      }
    }
    levels.push_back(std::move(b));
  }
  return levels;
}

}  // namespace texmap
