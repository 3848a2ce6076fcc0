// Displacement baking (seed: O'(u, v) = O(u, v) + B(u, v) N / |N|): d = scale * (B(u, v) - midlevel) along the unit
// normal, with tessellation only where the displaced surface departs from the facets by more than a tolerance.
//
// The criterion, per edge so that both faces of an edge agree (no T-junctions, no cracks): the exact displaced point
// at the edge's midpoint (the midpoint of the undisplaced edge, on the original face, moved along its interpolated
// normal by the displacement sampled at its interpolated UV) against the midpoint of the displaced edge's chord; and
// per face, the same at every fan triangle's centroid, which splits all its edges. It can miss detail narrower than
// the spacing between those test points: a bump that fits between two midpoints is invisible to it. The filter
// footprint covers that: every sample is taken with a footprint equal to the local tessellation spacing in UV, so
// detail finer than the spacing is averaged into what the facets can carry, rather than aliased or missed.
//
// Crack-free at UV seams: a position with several corner UVs is displaced once, by the mean of its corners' samples,
// with the same normal for all of them. The tests are made per face, against the face's own samples at its corners:
// where the two sides of a seam sample the map differently (next to a pole, where each face has its own u), the mean
// differs from both sides by an amount no split reduces, which would keep the refinement going to the face limit.
// That gap is measured and reported on its own (DisplaceReport::seam_gap).
#pragma once

#include "mapping/refine/refine_loop.h"
#include "mapping/texture/texture.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh.h"

#include <functional>
#include <string>

namespace texmap {

struct DisplaceOptions {
  double scale = 1;
  double midlevel = 0;
  double tolerance = 0;    // object units; 0 = 1e-3 of the bounding-box diagonal
  size_t max_faces = 5000000;   // a limit: a round that would pass it is not taken
  int max_rounds = kDefaultMaxRounds;  // (not applied to uniform levels)
  int uniform = -1;        // >= 0: split every face this many times instead (each edge into 2^LEVEL), the baseline
  Filter filter = Filter::EWA;
  int channel = 0;
  std::function<void(int round, size_t faces)> progress;  // called after every refinement round (may be empty)
};

struct DisplaceReport {
  size_t faces_in = 0, faces_out = 0, vertices_out = 0;
  int rounds = 0;
  double tolerance = 0;          // the one used
  double estimated_error = 0;    // largest chord error at the test points of the output
  bool tolerance_reached = true;
  std::string stop_reason;       // stop_reason(RefineStop): "tolerance reached", "face limit", "round limit",
                                 // "uniform level reached"
  size_t seam_positions = 0;     // positions whose corners carry different UVs (displaced by their mean sample)
  double seam_gap = 0;           // the largest difference between the displacements sampled at one seam position
  size_t flipped_faces = 0;      // faces whose normal turned by more than 90 degrees
  Warnings warnings;             // from building the displaced mesh (zero-area faces, ...)
};

// Displaces `mesh` in place by a map (requires corner UVs; MeshError otherwise). Normals are recomputed from the new
// geometry (angle-weighted per vertex) when the input had normals.
DisplaceReport displace_mesh(Mesh& mesh, const Texture& map, const DisplaceOptions& opt);

// What the displacement samples: the height B at an undisplaced surface point, with its UV, filtered over the local
// spacing (in UV units and in object units). A map source reads (uv, uv_spacing); a solid texture (p, obj_spacing).
using HeightSource = std::function<double(const Vec3d& p, const Vec2d& uv, double uv_spacing, double obj_spacing)>;
// The same for any source; UVs are not needed when `needs_uv` is false (they are kept if the mesh has them).
DisplaceReport displace_mesh(Mesh& mesh, const HeightSource& source, bool needs_uv, const DisplaceOptions& opt);

}  // namespace texmap
