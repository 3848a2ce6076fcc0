// Procedural solid textures (seed: "3-D texture: x, y, z -> u, v, w ... procedurally generated"; "procedural texture
// mapping: anti-aliasing by making sure no high-frequency components are present ... additive synthesis").
// Gradient (Perlin) noise, fBm and turbulence, written here: the libraries at hand have none that is seedable and
// deterministic across platforms (OpenImageIO's noise is not seedable; CGAL and OpenSubdiv have none).
//
// Band-limited (after pbrt-v4's FBm): octave i has frequency F L^i; with a sampling spacing h (object units, the
// local edge length) an octave is kept while F L^i h <= 1/2 (at least two samples per period), the last one kept is
// faded by smoothstep over its fractional part, and the rest are dropped. For turbulence, whose octaves |noise| have a
// non-zero mean, each dropped octave adds its mean weight so the average does not shift.
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <cstdint>

namespace texmap {

class PerlinNoise {
 public:
  explicit PerlinNoise(uint32_t seed = 0);
  // Improved gradient noise (Perlin 2002): zero at every lattice point, in [-1, 1].
  double operator()(const Vec3d& p) const;
  // The mean of |noise| over space, measured once per seed from 2^16 seeded samples (used by turbulence).
  double mean_abs() const { return mean_abs_; }

 private:
  std::array<int, 512> perm_;
  double mean_abs_ = 0;
};

struct NoiseParams {
  double frequency = 1;   // of the first octave, cycles per unit of the texture frame
  int octaves = 6;
  double lacunarity = 2;  // frequency ratio between octaves
  double gain = 0.5;      // amplitude ratio between octaves
};

// sum_i gain^i noise(F L^i p), band-limited for spacing h (0 = no limit).
double fbm(const PerlinNoise& n, const Vec3d& p, const NoiseParams& q, double h);
// sum_i gain^i |noise(F L^i p)|, band-limited; dropped octaves contribute gain^i * mean|noise|.
double turbulence(const PerlinNoise& n, const Vec3d& p, const NoiseParams& q, double h);
// How many octaves (fractional) spacing h allows.
double octaves_allowed(const NoiseParams& q, double h);

}  // namespace texmap
