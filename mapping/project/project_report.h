// What project_mesh did: the fitted surface with every value pinned, and the counts of everything it decided.
#pragma once

#include "mapping/project/project_options.h"
#include "mesh/diagnostics.h"
#include "mapping/project/surfaces/registry.h"

namespace texmap {

struct ProjectReport {
  Surface surface;             // the fitted surface, every value pinned
  Vec3d centroid{0, 0, 0};
  bool centroid_is_volume = false;
  std::string normals_used;    // "input", "input (per corner)", "angle", "area", "face"
  size_t samples = 0;          // points projected (vertices, or corners where normals are per corner)
  size_t corners = 0;
  size_t misses = 0;           // O-mapping found no intersection (counted whatever --on-miss did)
  size_t misses_mapped_by_surface = 0;  // of those, mapped along the surface's normal (--on-miss surface)
  size_t misses_kept = 0;      // samples left unmapped (--on-miss keep, or a fallback out of reach): the input's UV kept
  size_t outside = 0;          // corners whose (u, v) lies outside [0,1]^2 (outside the part / the bounds)
  size_t pole_corners = 0;     // corners with no defined u or v (pole, axis, core circle), given their face's mean
  size_t seam_faces = 0;       // faces whose corners were unwrapped across a periodic seam (u or v)
  size_t axis_faces_split = 0; // faces around the axis (no corner on it) split at the axis point, which became a pole
  size_t hole_tags_dropped = 0;  // kept for reports' readers: always 0 now (a hole face's pieces are holes)
  size_t box_faces_outside_cell = 0;  // box: faces with a corner outside their side's cell (--via normal, centroid)
  size_t target_seam_faces = 0;  // mesh target: faces with a corner beyond a seam, evaluated by one side's extension
  size_t target_seam_faces_split = 0;  // mesh target: faces cut in two along a seam (each piece on one side)
  size_t zero_normals = 0;     // samples with a zero normal under --via normal (treated as misses)
  double distance_max = 0, distance_mean = 0;  // from each mapped sample to its point on the surface (object units)
  // --max-uv-error
  size_t faces_before = 0, faces_after = 0;
  int refine_rounds = 0;
  double max_uv_error = 0;     // largest remaining error of linear interpolation (UV units), when measured
  bool refine_capped = false;  // stopped by max_faces or max_rounds before reaching the tolerance
  std::string stop_reason;     // stop_reason(RefineStop): "tolerance reached", "face limit" (max_faces), "round limit"
                               // (max_rounds); "" if no refinement
  Warnings warnings;           // from building the refined mesh (zero-area pieces, ...)
};

}  // namespace texmap
