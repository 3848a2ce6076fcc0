#include "bump.h"
#include "mesh/numeric.h"

#include "mesh/diagnostics.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace texmap {

void height_gradient(const Texture& map, const BumpOptions& opt, double u, double v, double hu, double hv, double& Bu,
                     double& Bv) {
  hu = std::max(hu, 1.0 / map.width());
  hv = std::max(hv, 1.0 / map.height());
  const Footprint fp{2 * hu, 0, 0, 2 * hv};
  const int k = opt.channel;
  auto at = [&](double x, double y) {
    float t[4];
    map.lookup(opt.filter, x, y, fp, t);
    return static_cast<double>(t[k]);
  };
  // A central difference, except where one of its samples would fall past a clamped (or mirrored) border of the map:
  // there the map is flat by construction, and the central difference would halve the derivative. The one-sided
  // difference on the map's own side is used instead.
  auto derivative = [&](Wrap w, double x, double h, auto sample) {
    const bool bounded = w == Wrap::Clamp || w == Wrap::Mirror;
    if (bounded && x + h > 1 && x - h >= 0) return (sample(x) - sample(x - h)) / h;
    if (bounded && x - h < 0 && x + h <= 1) return (sample(x + h) - sample(x)) / h;
    return (sample(x + h) - sample(x - h)) / (2 * h);
  };
  const WrapMode w = map.wrap();
  Bu = opt.scale * derivative(w.u, u, hu, [&](double x) { return at(x, v); });
  Bv = opt.scale * derivative(w.v, v, hv, [&](double y) { return at(u, y); });
}

Vec3d perturbed_normal(const Vec3d& N, const Vec3d& Ou, const Vec3d& Ov, double Bu, double Bv) {
  // N here is the unit normal; the seed's N = O_u x O_v carries the parameterization's scale |O_u x O_v|.
  const double len = cross(Ou, Ov).norm();
  const Vec3d Np = len * N + Bu * cross(N, Ov) - Bv * cross(N, Ou);
  const double l = Np.norm();
  if (!(l > 0) || !std::isfinite(l)) return N;
  return Np / l;
}

BumpReport bump_normals(Mesh& mesh, const Texture& map, const BumpOptions& opt) {
  if (!mesh.attrs.corner_uvs) throw MeshError(mesh.source, "the mesh has no UVs (give it UVs first: " + field("ProjectOptions::onto") + ")");
  if (opt.channel < 0 || opt.channel >= map.channels())
    throw UsageError(field("channel") + " " + std::to_string(opt.channel) + ": the map has " + std::to_string(map.channels()) + " channel(s)");
  const FaceDerivatives fd = face_derivatives(mesh.om);
  BumpReport rep = bump_normals(mesh, corner_frames(mesh, fd), map, opt);
  rep.faces_without_uv_area = fd.invalid;
  return rep;
}

BumpReport bump_normals(Mesh& mesh, const std::vector<CornerFrame>& frames, const Texture& map, const BumpOptions& opt) {
  if (!mesh.attrs.corner_uvs) throw MeshError(mesh.source, "the mesh has no UVs (give it UVs first: " + field("ProjectOptions::onto") + ")");
  if (opt.channel < 0 || opt.channel >= map.channels())
    throw UsageError(field("channel") + " " + std::to_string(opt.channel) + ": the map has " + std::to_string(map.channels()) + " channel(s)");
  PolyMesh& om = mesh.om;
  BumpReport rep;
  const size_t nh = om.n_halfedges();
  std::vector<Vec3d> result(nh, Vec3d(0, 0, 0));
  std::vector<char> perturbed(nh, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nh, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const OpenMesh::HalfedgeHandle h(static_cast<int>(i));
      if (om.is_boundary(h)) continue;
      const CornerFrame& cf = frames[i];
      result[i] = cf.N;
      if (!cf.valid) continue;
      // Local UV spacing: the two UV edges of the corner.
      const Vec2d uv = om.texcoord2D(h);
      const Vec2d a = om.texcoord2D(om.prev_halfedge_handle(h)), b = om.texcoord2D(om.next_halfedge_handle(h));
      const double spacing = 0.5 * ((a - uv).norm() + (b - uv).norm());
      const double s = 0.5 * spacing;  // half the local spacing, the same in u and v (an isotropic footprint)
      double Bu, Bv;
      height_gradient(map, opt, uv[0], uv[1], s, s, Bu, Bv);
      result[i] = perturbed_normal(cf.N, cf.Ou, cf.Ov, Bu, Bv);
      perturbed[i] = 1;
    }
  });
  // Per vertex where every corner of the vertex got the same normal.
  bool per_vertex = true;
  double tilt_sum = 0;
  for (auto v : om.vertices()) {
    const Vec3d* first = nullptr;
    for (auto h : om.vih_range(v)) {
      if (om.is_boundary(h)) continue;
      if (!first) first = &result[h.idx()];
      else if (result[h.idx()] != *first) per_vertex = false;
    }
  }
  for (auto h : om.halfedges()) {
    if (om.is_boundary(h)) continue;
    ++rep.corners;
    if (!perturbed[h.idx()]) {
      ++rep.corners_unperturbed;
      continue;
    }
    const double t = angle_between(frames[h.idx()].N, result[h.idx()]) * 180 / M_PI;
    rep.max_tilt_deg = std::max(rep.max_tilt_deg, t);
    tilt_sum += t;
  }
  const size_t np = rep.corners - rep.corners_unperturbed;
  rep.mean_tilt_deg = np ? tilt_sum / np : 0;
  rep.per_vertex = per_vertex;
  if (per_vertex) {
    mesh.attrs.vertex_normals = true;
    mesh.attrs.corner_normals = false;
    request_attributes(mesh);
    for (auto v : om.vertices())
      for (auto h : om.vih_range(v))
        if (!om.is_boundary(h)) {
          om.set_normal(v, result[h.idx()]);
          break;
        }
    if (om.has_halfedge_normals()) om.release_halfedge_normals();
  } else {
    mesh.attrs.corner_normals = true;
    mesh.attrs.vertex_normals = false;
    request_attributes(mesh);
    for (auto h : om.halfedges())
      if (!om.is_boundary(h)) om.set_normal(h, result[h.idx()]);
  }
  return rep;
}

}  // namespace texmap
