// Hypertexture (seed: "no underlying object shape, texture itself determines object shape"; Perlin & Hoffert 1989):
// a density made of a base shape's signed distance, modulated by noise in a soft region, whose level set becomes a
// closed triangle mesh (CGAL Mesh_3 on an implicit domain, kept in one translation unit: it is slow to compile).
#pragma once

#include "mapping/procedural/noise.h"
#include "mesh/mesh.h"

#include <functional>
#include <memory>

namespace texmap {

enum class HyperBase { Sphere, Box, Mesh };

struct HyperOptions {
  HyperBase base = HyperBase::Sphere;
  double radius = 1;                 // sphere radius, or the box's half size
  std::shared_ptr<const Mesh> mesh;  // base = Mesh: any closed mesh
  NoiseParams noise{3, 4, 2, 0.5};
  int noise_kind = 1;                // 0 perlin (one octave), 1 fbm, 2 turbulence
  uint32_t seed = 0;
  double amplitude = 0.3;            // noise added to the density in the soft region
  double bias = 0.5, gain = 0.5;     // Perlin & Hoffert's bias and gain on the density (0.5: identity)
  double soft = 0.2;                 // width W of the soft region around the base surface, object units
  double size = 0.05;                // facet size criterion, object units
  double distance = 0.005;           // facet distance criterion, object units
};

struct HyperReport {
  size_t vertices = 0, faces = 0, components = 0, seeds = 0;
  bool closed = false, self_intersecting = false;
};

// The density's signed value: negative inside. Exposed for tests.
double hyper_density(const HyperOptions& opt, const PerlinNoise& n, const Vec3d& p, const std::function<double(const Vec3d&)>& base_sd);

// Meshes the zero set. Throws MeshError when the base mesh is not closed, UsageError for bad options.
Mesh hypertexture(const HyperOptions& opt, HyperReport& report);

}  // namespace texmap
