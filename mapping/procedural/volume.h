// Volumes for solid textures ("scanned, e.g. CT"): a stack of 2-D slices read through OpenImageIO, sampled trilinearly
// in the unit cube of texture space, with a 3-D mip pyramid of its own (OpenImageIO's texture3d has no mip-mapping):
// level k+1 has ceil(n/2) voxels per axis, each the box average of the 2 x 2 x 2 block below (fewer at odd edges);
// a footprint h (texture-space units) picks level log2(h n) and blends the two levels around it.
#pragma once

#include "mapping/texture/image.h"
#include "mesh/mesh.h"

#include <string>
#include <vector>

namespace texmap {

struct VolumeLevel {
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> v;  // channel 0 only (densities and heights are scalar)
  float at(int x, int y, int z) const { return v[(static_cast<size_t>(z) * ny + y) * nx + x]; }
};

class Volume {
 public:
  // From slices: z = 0 is the first. All slices must have the same size (MeshError naming the file otherwise).
  explicit Volume(const std::vector<Image>& slices, const std::string& name);
  const std::vector<VolumeLevel>& levels() const { return levels_; }
  // Trilinear at w in [0,1]^3 (voxel centres at (i + 0.5) / n, clamped at the faces), blended between the levels a
  // footprint h asks for (h = 0: the finest).
  double sample(const Vec3d& w, double h = 0) const;
  double sample_level(int level, const Vec3d& w) const;

 private:
  std::vector<VolumeLevel> levels_;
};

// Reads a volume: a printf-style numbered pattern ("ct_%03d.png", indices from 0 or 1 up to the first missing one),
// or a multi-page file (TIFF), one slice per page. Throws MeshError naming the file.
Volume read_volume(const std::string& spec);
// The files a volume spec names (the pattern's slices in order, or the one multi-page file).
std::vector<std::string> volume_files(const std::string& spec);

}  // namespace texmap
