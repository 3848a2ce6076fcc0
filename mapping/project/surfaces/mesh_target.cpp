#include "mesh_target.h"

#include "mesh/diagnostics.h"
#include "mesh/mesh.h"
#include "mesh/numeric.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace texmap {

namespace {
int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}
}  // namespace

std::shared_ptr<const MeshTarget> MeshTarget::build(const Mesh& target) {
  const std::string name = target.source.empty() ? "the target" : "'" + target.source + "'";
  if (!target.attrs.corner_uvs)
    throw MeshError(target.source, name + " has no UVs: a target surface needs texture coordinates (vt in OBJ)");
  const PolyMesh& om = target.om;
  if (om.n_faces() == 0) throw MeshError(target.source, name + " has no faces");
  auto t = std::shared_ptr<MeshTarget>(new MeshTarget());
  t->source_ = target.source;
  std::vector<Vec3d> pts(om.n_vertices());
  for (auto v : om.vertices()) pts[static_cast<size_t>(v.idx())] = om.point(v);
  std::vector<std::array<int, 3>> tris;
  for (auto f : om.faces()) {
    std::vector<int> vs;
    std::vector<Vec2d> uvs;
    for (auto h : om.fh_range(f)) {
      vs.push_back(om.to_vertex_handle(h).idx());
      const auto tc = om.texcoord2D(h);
      uvs.emplace_back(tc[0], tc[1]);
    }
    for (size_t k = 1; k + 1 < vs.size(); ++k) {
      tris.push_back({vs[0], vs[k], vs[k + 1]});
      t->tri_uv_.push_back({uvs[0], uvs[k], uvs[k + 1]});
    }
  }
  // Triangle edges keyed by the file's vertices (so non-manifold copies still meet): two triangles are adjacent
  // across an edge whose corner UVs agree at both ends (fan edges inside a polygon always do); an edge where they
  // differ is a seam. Charts are the components of that adjacency.
  struct TriSide {
    int tri, edge;
    Vec2d ua, ub;
  };
  std::unordered_map<uint64_t, std::vector<TriSide>> sides;
  sides.reserve(tris.size() * 2);
  auto file_vertex = [&](int v) { return target.source_vertex.empty() ? v : target.source_vertex[static_cast<size_t>(v)]; };
  for (size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      int a = file_vertex(tris[i][k]), b = file_vertex(tris[i][(k + 1) % 3]);
      Vec2d ua = t->tri_uv_[i][k], ub = t->tri_uv_[i][(k + 1) % 3];
      if (a > b) std::swap(a, b), std::swap(ua, ub);
      const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
      sides[key].push_back(TriSide{static_cast<int>(i), k, ua, ub});
    }
  std::vector<int> parent(tris.size());
  std::iota(parent.begin(), parent.end(), 0);
  t->adjacent_.assign(tris.size(), {-1, -1, -1});
  for (const auto& [key, list] : sides) {
    (void)key;
    bool seam = false;
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t j = 0; j < list.size(); ++j) {
        if (i == j) continue;
        if (!(list[i].ua == list[j].ua && list[i].ub == list[j].ub)) {
          seam = true;
          continue;
        }
        int& nb = t->adjacent_[static_cast<size_t>(list[i].tri)][static_cast<size_t>(list[i].edge)];
        if (nb < 0) nb = list[j].tri;
        const int ra = find_root(parent, list[i].tri), rb = find_root(parent, list[j].tri);
        if (ra != rb) parent[static_cast<size_t>(rb)] = ra;
      }
    t->seam_edges_ += seam;
  }
  for (size_t i = 0; i < tris.size(); ++i) t->charts_ += find_root(parent, static_cast<int>(i)) == static_cast<int>(i);
  t->engine_ = std::make_unique<RayEngine>(std::move(pts), std::move(tris));
  return t;
}

void MeshTarget::region(int from, const Vec3d& center, double reach, std::vector<int>& out) const {
  out.clear();
  out.push_back(from);
  for (size_t i = 0; i < out.size(); ++i) {
    for (int nb : adjacent_[static_cast<size_t>(out[i])]) {
      if (nb < 0 || std::find(out.begin(), out.end(), nb) != out.end()) continue;
      if ((engine_->closest_on_triangle(static_cast<size_t>(nb), center) - center).norm() > reach) continue;
      out.push_back(nb);
    }
    if (out.size() > 4096) break;  // a neighbourhood this large is a chart, not a face's surroundings
  }
}

int MeshTarget::nearest_of(const std::vector<int>& tris, const Vec3d& q) const {
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (int t : tris) {
    const double d = (engine_->closest_on_triangle(static_cast<size_t>(t), q) - q).norm();
    if (d < bd) bd = d, best = t;
  }
  return best;
}

Vec2d MeshTarget::uv_at(int t, const Vec3d& q, Vec3d* du, Vec3d* dv) const {
  const auto& tri = engine_->triangle(static_cast<size_t>(t));
  const auto& uv = tri_uv_[static_cast<size_t>(t)];
  const Vec3d p0 = engine_->point(tri[0]);
  const Vec3d e1 = engine_->point(tri[1]) - p0, e2 = engine_->point(tri[2]) - p0, w = q - p0;
  // Barycentric coordinates from the 2x2 normal equations of q - p0 = b1 e1 + b2 e2 (the least-squares solution is
  // the projection onto the plane).
  const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2);
  const double det = difference_of_products(g11, g22, g12, g12);
  if (!(det > 1e-30 * g11 * g22) || !(g11 > 0) || !(g22 > 0)) {
    // Degenerate: the UV of the nearest corner.
    int k = 0;
    double best = (q - p0).sqrnorm();
    for (int i = 1; i < 3; ++i)
      if ((q - engine_->point(tri[i])).sqrnorm() < best) best = (q - engine_->point(tri[i])).sqrnorm(), k = i;
    if (du) *du = Vec3d(0, 0, 0);
    if (dv) *dv = Vec3d(0, 0, 0);
    return uv[k];
  }
  const double r1 = dot(w, e1), r2 = dot(w, e2);
  const double b1 = (g22 * r1 - g12 * r2) / det, b2 = (g11 * r2 - g12 * r1) / det;
  const Vec2d d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
  if (du || dv) {
    const Vec3d db1 = (g22 * e1 - g12 * e2) / det, db2 = (g11 * e2 - g12 * e1) / det;
    if (du) *du = d1[0] * db1 + d2[0] * db2;
    if (dv) *dv = d1[1] * db1 + d2[1] * db2;
  }
  return uv[0] + b1 * d1 + b2 * d2;
}

}  // namespace texmap
