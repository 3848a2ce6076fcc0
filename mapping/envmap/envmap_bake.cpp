#include "envmap_bake.h"

#include "mapping/project/seam_unwrap.h"
#include "mesh/numeric.h"

#include "mesh/normals.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace texmap {

Vec2d environment_uv(const Environment& env, const Vec3d& R, bool* pole) {
  const double len = R.norm();
  const Vec3d w = len > 0 ? R / len : Vec3d(0, 0, 1);
  if (env.is_latlong()) return latlong_uv(w, env.convention(), pole);
  if (pole) *pole = false;
  const CubeFaceCoord c = cube_face_coord(w);
  int col = 0, row = 0, cols = 1, rows = 1;
  double s = c.s, t = c.t;
  static const int hcell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  static const int vcell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {1, 3}};
  switch (env.layout()) {
    case EnvLayout::CrossH: cols = 4, rows = 3, col = hcell[c.face][0], row = hcell[c.face][1]; break;
    case EnvLayout::CrossV:
      cols = 3, rows = 4, col = vcell[c.face][0], row = vcell[c.face][1];
      if (c.face == 5) s = 1 - s, t = 1 - t;  // -Z is stored turned 180 degrees
      break;
    default: cols = 6, rows = 1, col = c.face, row = 0; break;
  }
  return Vec2d((col + s) / cols, 1 - (row + t) / rows);
}

namespace {


Vec3d reflection_at(const Vec3d& p, const Vec3d& n_in, const Vec3d& eye, EnvBakeReport& rep) {
  Vec3d V = eye - p;
  const double vl = V.norm();
  const double nl = n_in.norm();
  if (!(nl > 0)) {
    ++rep.zero_normals;
    return vl > 0 ? -V / vl : Vec3d(0, 0, 1);
  }
  const Vec3d n = n_in / nl;
  if (!(vl > 0)) {
    ++rep.eye_at_point;
    return n;
  }
  V /= vl;
  if (dot(n, V) < 0) ++rep.facing_away;
  return reflect(n, V);
}

}  // namespace

EnvBakeReport bake_environment(Mesh& mesh, const Environment& env, const EnvBakeOptions& opt) {
  PolyMesh& om = mesh.om;
  EnvBakeReport rep;
  const bool corner_n = mesh.attrs.corner_normals;
  std::vector<Vec3d> vn;
  if (!mesh.attrs.vertex_normals || corner_n) vn = vertex_normals(om, NormalWeighting::Angle);
  auto vertex_normal = [&](OpenMesh::VertexHandle v) { return (mesh.attrs.vertex_normals && !corner_n) ? om.normal(v) : vn[v.idx()]; };

  if (opt.bake == EnvBake::Color) {
    // Per vertex R; the footprint is the widest angle between R and the R of the vertex's neighbours.
    std::vector<Vec3d> R(om.n_vertices());
    for (auto v : om.vertices()) R[v.idx()] = reflection_at(om.point(v), vertex_normal(v), opt.eye, rep).normalized();
    rep.samples = om.n_vertices();
    mesh.attrs.vertex_colors = true;
    request_attributes(mesh);
    std::vector<double> cone(om.n_vertices(), 0);
    for (auto v : om.vertices())
      for (auto w : om.vv_range(v)) cone[v.idx()] = std::max(cone[v.idx()], angle_between(R[v.idx()], R[w.idx()]));
    tbb::parallel_for(tbb::blocked_range<size_t>(0, om.n_vertices(), 1024), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t i = r.begin(); i < r.end(); ++i) {
        float c[4] = {0, 0, 0, 1};
        env.lookup(R[i], cone[i], opt.filter, c);
        Vec4uc col(0, 0, 0, 255);
        const int ch = env.channels();
        for (int k = 0; k < 3; ++k) {
          const float x = ch >= 3 ? c[k] : c[0];
          col[k] = static_cast<unsigned char>(std::lround(std::clamp(x, 0.f, 1.f) * 255));
        }
        if (ch == 4) col[3] = static_cast<unsigned char>(std::lround(std::clamp(c[3], 0.f, 1.f) * 255));
        om.set_color(OpenMesh::VertexHandle(static_cast<int>(i)), col);
      }
    });
    double s = 0;
    for (double c : cone) s += c;
    rep.mean_cone_deg = om.n_vertices() ? s / om.n_vertices() * 180 / M_PI : 0;
    if (env.channels() == 4) mesh.attrs.color_alpha = true;
    return rep;
  }

  // --bake uv: R per corner (its own normal) or per vertex, then per face: continuous u across the lat-long seam,
  // poles from the face's other corners.
  mesh.attrs.corner_uvs = true;
  request_attributes(mesh);
  std::vector<Vec2d> vuv;
  std::vector<char> vpole;
  std::vector<int> vface;
  if (!corner_n) {
    vuv.resize(om.n_vertices());
    vpole.resize(om.n_vertices());
    vface.resize(om.n_vertices());
    for (auto v : om.vertices()) {
      const Vec3d R = reflection_at(om.point(v), vertex_normal(v), opt.eye, rep);
      bool pole = false;
      vuv[v.idx()] = environment_uv(env, R, &pole);
      vpole[v.idx()] = pole;
      vface[v.idx()] = env.is_latlong() ? 0 : cube_face_coord(R).face;
    }
    rep.samples = om.n_vertices();
  }
  std::vector<Vec2d> uv;
  std::vector<char> pole;
  std::vector<int> cface;
  std::vector<OpenMesh::HalfedgeHandle> hs;
  for (auto f : om.faces()) {
    hs.clear(), uv.clear(), pole.clear(), cface.clear();
    for (auto h : om.fh_range(f)) {
      hs.push_back(h);
      const auto v = om.to_vertex_handle(h);
      if (corner_n) {
        const Vec3d R = reflection_at(om.point(v), om.normal(h), opt.eye, rep);
        bool p = false;
        uv.push_back(environment_uv(env, R, &p));
        pole.push_back(p);
        cface.push_back(env.is_latlong() ? 0 : cube_face_coord(R).face);
        ++rep.samples;
      } else {
        uv.push_back(vuv[v.idx()]);
        pole.push_back(vpole[v.idx()]);
        cface.push_back(vface[v.idx()]);
      }
    }
    if (env.is_latlong()) {
      std::vector<double> u(uv.size());
      std::vector<char> defined(uv.size());
      for (size_t k = 0; k < uv.size(); ++k) u[k] = uv[k][0], defined[k] = !pole[k];
      const UnwrapResult r = unwrap_periodic(u.data(), defined.data(), nullptr, u.size(), 1.0);
      for (size_t k = 0; k < uv.size(); ++k) uv[k][0] = u[k];
      rep.seam_faces += r.moved;
      rep.pole_corners += static_cast<size_t>(r.undefined);
    } else {
      bool across = false;
      for (size_t k = 1; k < cface.size(); ++k) across |= cface[k] != cface[0];
      rep.faces_across_cube_edges += across;
    }
    for (size_t k = 0; k < hs.size(); ++k) om.set_texcoord2D(hs[k], uv[k]);
  }
  return rep;
}

}  // namespace texmap
