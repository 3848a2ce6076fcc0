// How good a mesh's UVs are: flips, stretch (Sander, Snyder, Gortler & Hoppe 2001, "Texture mapping progressive
// meshes"), angle and area distortion, seams and coverage. Polygons are measured through their fan triangles.
#pragma once

#include "mesh/mesh.h"

#include <vector>

namespace texmap {

struct UVQuality {
  size_t flipped_faces = 0;    // negative signed UV area (orientation reversed)
  size_t zero_area_faces = 0;  // no UV area (stretch undefined; left out of the stretch measures)
  // Stretch, normalized so that 1 is an isometry up to global scale (Sander's normalization by total areas).
  double l2_stretch = 0;       // sqrt(area-weighted mean of (Gamma^2 + gamma^2) / 2)
  double linf_stretch = 0;     // largest singular value Gamma over triangles
  // Robust companions of the mean: the area-weighted median and 95th percentile of the triangles' own L2 stretch
  // (same normalization), so a few slivers (a mean of 4e11) do not hide how the bulk of the surface is mapped.
  double l2_stretch_median = 0;
  double l2_stretch_p95 = 0;
  double mean_angle_distortion_deg = 0;  // mean over triangle corners of |angle in 3-D - angle in UV|
  double area_distortion = 0;  // area-weighted mean of |ln(relative UV area / relative 3-D area)|
  double seam_length = 0;      // total 3-D length of edges whose two sides carry different UVs
  double coverage = 0;         // fraction of [0,1]^2 covered by UV faces (cell centres of a 512 x 512 raster)
};

// Requires mesh.attrs.corner_uvs.
UVQuality measure_uv_quality(const Mesh& mesh);

// Per face: L2 stretch with the same global normalization as UVQuality::l2_stretch (1 = an isometry up to the
// mesh's overall UV scale); NaN for faces with no UV or 3-D area. Requires corner UVs.
std::vector<double> face_l2_stretch(const Mesh& mesh);

// One triangle's 3-D area and own L2 stretch, for the quantiles.
struct StretchSample {
  double a3, l2;
};
// The area-weighted p-quantile of the stretch over v[0, n) (reordered): the stretch of the first sample, in order of
// stretch, at which the running sum of areas reaches p * total; the largest stretch if it never does; 0 when empty.
double area_weighted_quantile(StretchSample* v, size_t n, double p, double total);

}  // namespace texmap
