// texmap_normal_map_error NORMAL.exr POSITION.exr [REACH]: the angle between an object-space normal map (t * 0.5 +
// 0.5) and the analytic normal of the unit sphere at the origin, normalize(p), where p is the hit point a position map
// holds for the same texel. For tests/bench/bench_bake_vs_blender.sh: the high mesh there is a fine tessellation of
// that sphere, so this is each baker's error against the closed form. Texels whose position is 0 (not covered) or
// whose |p| is off the sphere by more than REACH (default 0.01) are skipped and counted.
#include "mapping/texture/image.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>
using namespace texmap;

int main(int argc, char** argv) {
  if (argc < 3) { std::fprintf(stderr, "usage: texmap_normal_map_error NORMAL.exr POSITION.exr [REACH]\n"); return 2; }
  try {
    const Image n = read_image(argv[1]), p = read_image(argv[2]);
    const double reach = argc > 3 ? std::stod(argv[3]) : 0.01;
    if (n.width != p.width || n.height != p.height || n.channels < 3 || p.channels < 3) {
      std::fprintf(stderr, "normal_map_error: %s and %s differ in size or have fewer than 3 channels\n", argv[1], argv[2]);
      return 2;
    }
    std::vector<double> angles;
    size_t skipped = 0;
    for (int y = 0; y < n.height; ++y)
      for (int x = 0; x < n.width; ++x) {
        double a[3], b[3], na = 0, nb = 0;
        for (int c = 0; c < 3; ++c) { a[c] = 2.0 * n.at(x, y, c) - 1.0; b[c] = p.at(x, y, c); na += a[c] * a[c]; nb += b[c] * b[c]; }
        if (nb == 0 || std::fabs(std::sqrt(nb) - 1.0) > reach || na == 0) { ++skipped; continue; }
        const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
        const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        angles.push_back(std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot));  // exact for small angles
      }
    if (angles.empty()) { std::fprintf(stderr, "normal_map_error: no texel of %s is on the sphere\n", argv[2]); return 1; }
    double sum = 0;
    for (double v : angles) sum += v;
    std::sort(angles.begin(), angles.end());
    std::printf("texels %zu skipped %zu mean %.3g p99 %.3g max %.3g\n", angles.size(), skipped, sum / angles.size(),
                angles[size_t(0.99 * (angles.size() - 1))], angles.back());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "normal_map_error: %s\n", e.what());
    return 1;
  }
}
