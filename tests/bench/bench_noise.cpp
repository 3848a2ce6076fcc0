// Noise evaluations per second by octave count (one thread), unlimited and band-limited at a spacing that keeps
// about half the octaves; and what band-limiting buys: at sample spacings h, the RMS deviation of one sample from the
// average of the full (unlimited) sum over its footprint (a box of side h, 256 samples), band-limited against
// unlimited (what a vertex of a mesh with that spacing should carry).  Usage: texmap_bench_noise [--evals N]
#include "mapping/procedural/noise.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

using namespace texmap;

int main(int argc, char** argv) {
  long evals = 2000000;
  if (argc == 3 && !std::strcmp(argv[1], "--evals")) evals = std::atol(argv[2]);
  const PerlinNoise n(1);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(0, 100);
  std::vector<Vec3d> pts(4096);
  for (auto& p : pts) p = Vec3d(U(rng), U(rng), U(rng));
  std::printf("| function | octaves | Mevals/s (unlimited) | Mevals/s (band-limited to ~half) |\n|---|---|---|---|\n");
  for (int kind = 0; kind < 2; ++kind)
    for (int oct : {1, 2, 4, 8}) {
      NoiseParams q{1, oct, 2, 0.5};
      double rate[2];
      for (int lim = 0; lim < 2; ++lim) {
        const double h = lim ? 0.5 / std::pow(2.0, oct / 2.0) : 0;
        volatile double sink = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (long i = 0; i < evals; ++i) {
          const Vec3d& p = pts[i & 4095];
          sink = sink + (kind == 0 ? fbm(n, p, q, h) : turbulence(n, p, q, h));
        }
        rate[lim] = evals / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 1e6;
      }
      std::printf("| %s | %d | %.1f | %.1f |\n", kind == 0 ? "fbm" : "turbulence", oct, rate[0], rate[1]);
    }
  // Band-limiting against the footprint average: 8 octaves from frequency 2 (finest 256 cycles per unit).
  const long points = std::max(16L, std::min(400L, evals / 5000));
  std::printf("\n| function | spacing h | RMS vs footprint average: band-limited | unlimited | ratio |\n|---|---|---|---|---|\n");
  for (int kind = 0; kind < 2; ++kind)
    for (double h : {1.0 / 4, 1.0 / 16, 1.0 / 64, 1.0 / 256}) {
      const NoiseParams q{2, 8, 2, 0.7};
      std::uniform_real_distribution<double> V(0, 10), W(-0.5, 0.5);
      double el = 0, eu = 0;
      for (long i = 0; i < points; ++i) {
        const Vec3d p(V(rng), V(rng), V(rng));
        double ref = 0;
        for (int k = 0; k < 256; ++k) {
          const Vec3d x = p + h * Vec3d(W(rng), W(rng), W(rng));
          ref += kind == 0 ? fbm(n, x, q, 0) : turbulence(n, x, q, 0);
        }
        ref /= 256;
        const double lim = kind == 0 ? fbm(n, p, q, h) : turbulence(n, p, q, h);
        const double unl = kind == 0 ? fbm(n, p, q, 0) : turbulence(n, p, q, 0);
        el += (lim - ref) * (lim - ref);
        eu += (unl - ref) * (unl - ref);
      }
      el = std::sqrt(el / points), eu = std::sqrt(eu / points);
      std::printf("| %s | 1/%g | %.4f | %.4f | %.2f |\n", kind == 0 ? "fbm" : "turbulence", 1 / h, el, eu, el / eu);
    }
  return 0;
}
