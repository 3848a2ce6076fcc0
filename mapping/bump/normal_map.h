// Tangent-space normal maps: every face rasterized in UV space at N x N, the bump normal N' per texel, expressed in
// the tangent frame (T, B, N) the way MikkTSpace-based renderers decode it: per-corner tangents T by MikkTSpace's
// construction (tangent_frames.h; within 3.5e-4 rad of the reference, tests/bench/mikktspace_compare.sh), the
// bitangent sign of the face's UV orientation; the decoder interpolates N and T unnormalized across the face, takes
// B = sign (N x T) per pixel and computes normalize(t.x T + t.y B + t.z N). The baked t solves exactly
// that for N', so decoding gives N' back up to quantization. Charts are dilated by a gutter so mip-mapping does not
// pull in the background.
#pragma once

#include "mapping/bump/bump.h"

namespace texmap {

struct NormalMapOptions {
  int size = 1024;        // N x N texels
  int gutter = 4;         // texels of dilation around each chart
  bool green_up = true;   // OpenGL (+Y up); false: DirectX (green flipped)
};

struct NormalMapReport {
  size_t texels_covered = 0;  // texels inside some face
  size_t texels_dilated = 0;  // filled by the gutter
};

// RGB in [0,1] (t * 0.5 + 0.5), row 0 at v = 0. Requires corner UVs.
Image bake_normal_map(const Mesh& mesh, const Texture& map, const BumpOptions& bump, const NormalMapOptions& opt,
                      NormalMapReport& report);

// Decodes a texel's tangent-space value t (already mapped from [0,1] to [-1,1], green as baked) with the frame a
// MikkTSpace renderer would interpolate at barycentric position `bary` of the triangle (corners c0, c1, c2).
Vec3d decode_tangent_normal(const Vec3d& t, const Vec3d N[3], const Vec3d T[3], double sign, const double bary[3], bool green_up);

}  // namespace texmap
