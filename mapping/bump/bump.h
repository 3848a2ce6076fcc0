// Bump mapping (seed: N' = N + B_u (N^ x O_v) - B_v (N^ x O_u), N = O_u x O_v): perturbed normals from a height map
// B(u, v) and the surface's derivatives, baked onto the mesh's corner normals.
//
// B_u and B_v are central differences of the filtered map at footprint scale: B(u +- h) with h = max(one texel,
// half the local UV spacing), each lookup filtered over a footprint of 2h, so a coarse mesh gets the slope of a
// prefiltered map rather than of its finest texels. For a sinusoid of frequency k the estimate is the exact
// derivative times sin(2 pi k h) / (2 pi k h) (that factor is what the tests check against).
#pragma once

#include "mapping/bump/surface_derivatives.h"
#include "mapping/texture/texture.h"

namespace texmap {

struct BumpOptions {
  double scale = 1;             // B = scale * map value
  Filter filter = Filter::EWA;
  int channel = 0;
};

struct BumpReport {
  size_t corners = 0;
  size_t faces_without_uv_area = 0;  // no O_u, O_v: their corners keep the unperturbed normal
  size_t corners_unperturbed = 0;
  bool per_vertex = false;           // every vertex's corners agreed, so normals were written per vertex
  double max_tilt_deg = 0;           // largest angle between N and N'
  double mean_tilt_deg = 0;
};

// The height gradient (B_u, B_v) at (u, v) with steps hu, hv (UV units).
void height_gradient(const Texture& map, const BumpOptions& opt, double u, double v, double hu, double hv, double& Bu,
                     double& Bv);

// The seed's N', normalized; the unperturbed N when the result is not a finite non-zero vector.
Vec3d perturbed_normal(const Vec3d& N, const Vec3d& Ou, const Vec3d& Ov, double Bu, double Bv);

// Replaces the mesh's normals by the bump normals (per corner, or per vertex where all corners agree).
// Requires corner UVs (MeshError otherwise).
BumpReport bump_normals(Mesh& mesh, const Texture& map, const BumpOptions& opt);

// The same with the surface's own frames per corner (indexed by halfedge): the exact N, O_u, O_v of a limit surface
// (texmap bump --limit) instead of the ones estimated from the facets.
BumpReport bump_normals(Mesh& mesh, const std::vector<CornerFrame>& frames, const Texture& map, const BumpOptions& opt);

}  // namespace texmap
