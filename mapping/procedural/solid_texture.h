// A solid texture tied to the object (seed: "texture space needs to be tied to local space of object (not world
// space)"): texture point w = (p - T) * S per axis for an object point p (--frame TX,TY,TZ,SX,SY,SZ), so moving the
// object together with its frame never makes the texture swim.
#pragma once

#include "mapping/procedural/noise.h"
#include "mapping/procedural/volume.h"
#include "mesh/mesh.h"

#include <memory>
#include <string>

namespace texmap {

enum class NoiseKind { Perlin, FBm, Turbulence };
NoiseKind noise_from_string(const std::string& s);  // UsageError otherwise
const char* to_string(NoiseKind k);

struct SolidOptions {
  NoiseKind kind = NoiseKind::FBm;
  NoiseParams params;
  uint32_t seed = 0;
  Vec3d offset{0, 0, 0};  // T
  Vec3d scale{1, 1, 1};   // S
  bool band_limit = true;
  std::shared_ptr<const Volume> volume;  // instead of noise: the volume over the unit cube of texture space
};

class SolidTexture {
 public:
  explicit SolidTexture(const SolidOptions& o);
  // The value at object point p for a sampling spacing h in object units (0: no band limit). Perlin and fBm are
  // normalized to [-1, 1] by the sum of the octaves' amplitudes, turbulence to [0, 1]; a volume gives its own values
  // (filtered on its mip pyramid at the spacing).
  double value(const Vec3d& p, double h) const;
  const SolidOptions& options() const { return opt_; }

 private:
  SolidOptions opt_;
  PerlinNoise noise_;
  double amplitude_sum_ = 1;
  double texture_scale_ = 1;  // largest |S|: object spacing -> texture spacing
};

struct SolidColorReport {
  size_t vertices = 0;
  double mean_octaves = 0;  // octaves kept on average (band-limited)
};

// Writes vertex colours: grey 0.5 + 0.5 v for perlin and fbm, v for turbulence; the spacing at a vertex is the mean
// length of its edges.
SolidColorReport bake_solid_color(Mesh& mesh, const SolidTexture& tex);

}  // namespace texmap
