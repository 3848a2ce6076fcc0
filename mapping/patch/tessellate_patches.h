// Tessellation of a PatchSet with Bfr::Tessellation, watertight by construction: every cage vertex and every point
// on a shared edge is one output vertex (evaluated once, by the first face that has it), so both faces of an edge use
// the same rate and the same points. Rates are uniform (--rate) or chosen per edge and per face interior from a
// tolerance (--tolerance) on the distance between the tessellation and the surface, so flat regions stay coarse.
//
// The tolerance test, per facet of each face's tessellation: the surface point at the parametric midpoint of every
// facet edge against the chord's midpoint, and at the facet's parametric centroid against the mean of its corners.
// A segment on the face's boundary counts against that edge's rate, anything else against the interior rates; a
// failing rate r grows to about r sqrt(error / tolerance) (the chord error of a smooth surface falls as 1/r^2), and
// the test is repeated on the faces whose rates changed until none fails. The reported error is the largest at those
// test points; detail narrower than the spacing of the test points can be missed (the benchmark measures the
// distance densely).
//
// UVs: --uv patch puts each face's domain [0,1]^2 (s -> u, t -> v) into its atlas tile (an n-gon's sub-faces
// through the continuous kite layout of ngon_layout.h, which also gives the test points between sub-faces);
// --uv face-varying takes the set's own face-varying UV. Per output corner it also gives Du, Dv (the patch's derivatives in s, t) and O_u, O_v
// (the derivatives of position with respect to the output u, v: [Du Dv] times the inverse of the UV Jacobian), the
// frame bump mapping needs.
#pragma once

#include "mapping/patch/patch_atlas.h"
#include "mapping/patch/patch_set.h"
#include "mapping/refine/refine_loop.h"

#include <functional>
#include <string>

namespace texmap {

struct TessellateOptions {
  int rate = 4;              // uniform rate per edge (segments per edge), used when tolerance == 0
  double tolerance = 0;      // > 0: rates from this distance, object units
  int min_rate = 1;          // tolerance mode: the rate every edge starts from
  int max_rate = 256;        // tolerance mode: no edge or interior goes beyond this
  size_t max_faces = 20000000;  // --rate: refused above this; --tolerance: rounds stop before exceeding it
  int max_rounds = kDefaultMaxRounds;  // --tolerance: rounds of rate growth at most
  bool face_varying_uv = false;       // UVs from the set's face-varying channel
  bool quads = false;                 // keep Bfr's quads (a rate-r quad face: r x r quads) instead of triangles
  bool derivatives = true;            // fill mesh.corner_du / corner_dv (48 bytes per halfedge)
  bool frames = true;                 // fill corner_Ou / corner_Ov (bump --limit; 48 bytes per halfedge)
  const PatchAtlas* atlas = nullptr;  // --uv patch: one tile per face (required unless face_varying_uv)
  // Optional: the surface tessellated is P + d N^ with d = displacement(uv, uv_spacing, sample), where uv_spacing
  // is the local spacing of the tessellation in UV units (a filter footprint).
  std::function<double(const Vec2d& uv, double uv_spacing, const LimitSample& s)> displacement;
  std::function<void(int round, size_t faces_over)> progress;  // after each tolerance round
};

struct TessellateReport {
  size_t faces_in = 0, faces_out = 0, vertices_out = 0;
  size_t faces_without_surface = 0;  // holes (and boundary faces with boundary interpolation none): not tessellated  // faces out: triangles, or quads (and triangles) with quads
  int rounds = 0;
  double tolerance = 0;
  double max_error = 0;          // largest distance at the test points (object units)
  bool tolerance_reached = true;
  bool stopped_at_max_faces = false;
  std::string stop_reason;       // --tolerance: stop_reason(RefineStop) ("rate limit": what fails is at max_rate)
  int min_edge_rate = 0, max_edge_rate = 0;
  double mean_edge_rate = 0;
  size_t evaluations = 0;        // surface evaluations, tests included
  size_t degenerate_normals = 0; // output vertices where Du x Dv vanished (normal left zero)
  size_t collapsed_facets = 0;   // facets dropped because a collapsed edge made them degenerate (quads whose collapsed
                                 // edge leaves three corners become triangles and are kept)
  // Where the time went: choosing rates and measuring the error (evaluations at the test points), evaluating the
  // output points, building and validating the OpenMesh mesh.
  double seconds_rates = 0, seconds_points = 0, seconds_mesh = 0;
};

struct PatchTessellation {
  Mesh mesh;                              // triangles (or quads), corner UVs, vertex normals, corner Du/Dv
  std::vector<Vec3d> corner_Ou, corner_Ov;  // per halfedge (when TessellateOptions::frames)
  std::vector<int> base_face;             // per output face
  TessellateReport report;
};

// `source` names the input in messages. Throws UsageError for bad options.
PatchTessellation tessellate_patches(const PatchSet& set, const TessellateOptions& opt, const std::string& source);

}  // namespace texmap
