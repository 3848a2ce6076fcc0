// Environment mapping by reflection direction (seed: "poor man's ray-tracing ... map onto surface of objects using
// reflection direction", the map's centre of projection assumed at the surface point): per vertex (per corner where
// normals are per corner) V = unit vector from the point to the eye, R = 2 (N.V) N - V, baked as the mesh's UVs (the
// (u, v) of R in the map) or as vertex colours (the environment at R, filtered over the spread of R across the
// vertex's neighbours, so a coarse mesh gets a blurred reflection rather than an aliased one).
#pragma once

#include "mapping/envmap/environment.h"

namespace texmap {

enum class EnvBake { UV, Color };

struct EnvBakeOptions {
  Vec3d eye{0, 0, 10};
  EnvBake bake = EnvBake::UV;
  Filter filter = Filter::EWA;
};

struct EnvBakeReport {
  size_t samples = 0;          // reflection vectors computed
  size_t facing_away = 0;      // N.V < 0 (back side seen from the eye, or the eye inside): R from the same formula
  size_t zero_normals = 0;     // no normal: R = -V (the environment straight behind the point)
  size_t eye_at_point = 0;     // the eye on the surface: V taken as N (R = N)
  size_t seam_faces = 0;       // lat-long: faces whose corners were unwrapped across the seam
  size_t pole_corners = 0;     // lat-long: corners whose R points along the up axis (u from the face's other corners)
  size_t faces_across_cube_edges = 0;  // cube maps: faces whose corners fall on different cube faces
  double mean_cone_deg = 0;    // --bake color: mean filter footprint
};

// The reflection of direction-to-eye v about the unit normal n.
inline Vec3d reflect(const Vec3d& n, const Vec3d& v) { return 2 * dot(n, v) * n - v; }

// The (u, v) of direction R in the environment image (lat-long convention, or a cube layout's atlas).
Vec2d environment_uv(const Environment& env, const Vec3d& R, bool* pole = nullptr);

EnvBakeReport bake_environment(Mesh& mesh, const Environment& env, const EnvBakeOptions& opt);

}  // namespace texmap
