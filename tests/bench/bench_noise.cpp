// Noise evaluations per second by octave count (one thread), unlimited and band-limited at a spacing that keeps
// about half the octaves.  Usage: texmap_bench_noise [--evals N]
#include "mapping/procedural/noise.h"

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
  return 0;
}
