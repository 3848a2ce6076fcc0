#include "noise.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace texmap {
namespace {

double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double lerp(double t, double a, double b) { return a + t * (b - a); }
double grad(int hash, double x, double y, double z) {
  // The 12 edge directions of a cube (Perlin 2002), picked by the low 4 bits.
  const int h = hash & 15;
  const double u = h < 8 ? x : y, v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}
double smoothstep(double x, double a, double b) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

PerlinNoise::PerlinNoise(uint32_t seed) {
  std::array<int, 256> p;
  std::iota(p.begin(), p.end(), 0);
  std::mt19937 rng(seed);
  // Fisher-Yates with the engine's raw output (std::shuffle's distribution is implementation-defined).
  for (int i = 255; i > 0; --i) std::swap(p[i], p[rng() % (i + 1)]);
  for (int i = 0; i < 512; ++i) perm_[i] = p[i & 255];
  std::mt19937 r2(seed ^ 0x9e3779b9u);
  double s = 0;
  const int n = 1 << 16;
  for (int i = 0; i < n; ++i) {
    const Vec3d q(r2() * (256.0 / 4294967296.0), r2() * (256.0 / 4294967296.0), r2() * (256.0 / 4294967296.0));
    s += std::abs((*this)(q));
  }
  mean_abs_ = s / n;
}

double PerlinNoise::operator()(const Vec3d& p) const {
  const double fx = std::floor(p[0]), fy = std::floor(p[1]), fz = std::floor(p[2]);
  const int X = static_cast<int>(static_cast<long long>(fx) & 255), Y = static_cast<int>(static_cast<long long>(fy) & 255),
            Z = static_cast<int>(static_cast<long long>(fz) & 255);
  const double x = p[0] - fx, y = p[1] - fy, z = p[2] - fz;
  const double u = fade(x), v = fade(y), w = fade(z);
  const int A = perm_[X] + Y, AA = perm_[A] + Z, AB = perm_[A + 1] + Z, B = perm_[X + 1] + Y, BA = perm_[B] + Z,
            BB = perm_[B + 1] + Z;
  const double r = lerp(w,
                        lerp(v, lerp(u, grad(perm_[AA], x, y, z), grad(perm_[BA], x - 1, y, z)),
                             lerp(u, grad(perm_[AB], x, y - 1, z), grad(perm_[BB], x - 1, y - 1, z))),
                        lerp(v, lerp(u, grad(perm_[AA + 1], x, y, z - 1), grad(perm_[BA + 1], x - 1, y, z - 1)),
                             lerp(u, grad(perm_[AB + 1], x, y - 1, z - 1), grad(perm_[BB + 1], x - 1, y - 1, z - 1))));
  return std::clamp(r, -1.0, 1.0);
}

double octaves_allowed(const NoiseParams& q, double h) {
  if (!(h > 0)) return q.octaves;
  // F L^i h <= 1/2  <=>  i <= log_L(1 / (2 F h)); octaves 0..i are kept, so i + 1 of them.
  const double i = std::log(1 / (2 * q.frequency * h)) / std::log(q.lacunarity);
  return std::clamp(i + 1, 0.0, static_cast<double>(q.octaves));
}

double fbm(const PerlinNoise& n, const Vec3d& p, const NoiseParams& q, double h) {
  const double k = octaves_allowed(q, h);
  const int whole = static_cast<int>(std::floor(k));
  double sum = 0, f = q.frequency, a = 1;
  for (int i = 0; i < whole; ++i, f *= q.lacunarity, a *= q.gain) sum += a * n(p * f);
  if (whole < q.octaves) sum += a * smoothstep(k - whole, 0.3, 0.7) * n(p * f);
  return sum;
}

double turbulence(const PerlinNoise& n, const Vec3d& p, const NoiseParams& q, double h) {
  const double k = octaves_allowed(q, h);
  const int whole = static_cast<int>(std::floor(k));
  double sum = 0, f = q.frequency, a = 1;
  for (int i = 0; i < q.octaves; ++i, f *= q.lacunarity, a *= q.gain) {
    if (i < whole) {
      sum += a * std::abs(n(p * f));
    } else if (i == whole) {
      const double s = smoothstep(k - whole, 0.3, 0.7);
      sum += a * (s * std::abs(n(p * f)) + (1 - s) * n.mean_abs());
    } else {
      sum += a * n.mean_abs();  // a dropped octave keeps its mean, so the average does not shift
    }
  }
  return sum;
}

}  // namespace texmap
