#include "mesh_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace texmap {

double uv_signed_area(const PolyMesh& om, OpenMesh::FaceHandle f) {
  // Shoelace formula about the first corner (smaller cancellation than about the origin).
  auto h0 = om.halfedge_handle(f);
  const Vec2d o = om.texcoord2D(h0);
  double a2 = 0;
  auto h = om.next_halfedge_handle(h0);
  Vec2d prev = om.texcoord2D(h) - o;
  for (h = om.next_halfedge_handle(h); h != h0; h = om.next_halfedge_handle(h)) {
    const Vec2d cur = om.texcoord2D(h) - o;
    a2 += prev[0] * cur[1] - prev[1] * cur[0];
    prev = cur;
  }
  return 0.5 * a2;
}

MeshStats compute_stats(const Mesh& mesh) {
  const PolyMesh& om = mesh.om;
  MeshStats s;
  s.vertices = om.n_vertices();
  s.faces = om.n_faces();
  s.edges = om.n_edges();
  const double inf = std::numeric_limits<double>::infinity();
  s.bbox_min = Vec3d(inf, inf, inf);
  s.bbox_max = -s.bbox_min;
  for (auto v : om.vertices()) {
    s.bbox_min.minimize(om.point(v));
    s.bbox_max.maximize(om.point(v));
    if (om.is_isolated(v)) ++s.isolated_vertices;
    else if (!om.is_manifold(v)) ++s.nonmanifold_vertices;
  }
  for (auto f : om.faces()) {
    const size_t n = om.valence(f);
    s.faces_by_size[n]++;
    s.corners += n;
  }
  s.manifold = s.nonmanifold_vertices == 0;

  // Components by union-find over vertices joined by edges.
  std::vector<int> parent(s.vertices);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (auto e : om.edges()) {
    int a = find(om.to_vertex_handle(om.halfedge_handle(e, 0)).idx());
    int b = find(om.from_vertex_handle(om.halfedge_handle(e, 0)).idx());
    if (a != b) parent[a] = b;
  }
  // Per component: V, E, F, boundary loops.
  std::vector<long long> cv(s.vertices, 0), ce(s.vertices, 0), cf(s.vertices, 0), cb(s.vertices, 0);
  for (auto v : om.vertices())
    if (!om.is_isolated(v)) cv[find(v.idx())]++;
  for (auto e : om.edges()) ce[find(om.to_vertex_handle(om.halfedge_handle(e, 0)).idx())]++;
  for (auto f : om.faces()) cf[find(om.to_vertex_handle(om.halfedge_handle(f)).idx())]++;
  std::vector<char> visited(om.n_halfedges(), 0);
  for (auto h : om.halfedges()) {
    if (!om.is_boundary(h) || visited[h.idx()]) continue;
    ++s.boundary_loops;
    cb[find(om.to_vertex_handle(h).idx())]++;
    auto g = h;
    size_t guard = 0;
    do {
      visited[g.idx()] = 1;
      g = om.next_halfedge_handle(g);
    } while (g != h && ++guard <= om.n_halfedges());
  }
  for (size_t r = 0; r < s.vertices; ++r) {
    if (find(static_cast<int>(r)) != static_cast<int>(r) || cf[r] == 0) continue;
    ++s.components;
    if (cb[r] == 0) ++s.closed_components;
    const long long chi = cv[r] - ce[r] + cf[r];
    s.genus += (2 - chi - cb[r]) / 2;
  }
  s.euler_characteristic = static_cast<long long>(s.vertices - s.isolated_vertices) - static_cast<long long>(s.edges) +
                           static_cast<long long>(s.faces);

  if (mesh.attrs.corner_uvs) {
    s.uv_min = Vec2d(inf, inf);
    s.uv_max = -s.uv_min;
    for (auto f : om.faces()) {
      for (auto h : om.fh_range(f)) {
        s.uv_min.minimize(om.texcoord2D(h));
        s.uv_max.maximize(om.texcoord2D(h));
      }
      const double a = uv_signed_area(om, f);
      if (a == 0) ++s.zero_uv_faces;
      else if (a < 0) ++s.flipped_uv_faces;
    }
    for (auto e : om.edges()) {
      if (om.is_boundary(e)) continue;
      // Halfedge h0 (a->b) in face F0 and h1 (b->a) in face F1. The corner UV of vertex b in F0 is on h0, in F1 on
      // prev(h1); of vertex a in F0 on prev(h0), in F1 on h1.
      const auto h0 = om.halfedge_handle(e, 0), h1 = om.halfedge_handle(e, 1);
      const bool same_b = om.texcoord2D(h0) == om.texcoord2D(om.prev_halfedge_handle(h1));
      const bool same_a = om.texcoord2D(om.prev_halfedge_handle(h0)) == om.texcoord2D(h1);
      if (!same_a || !same_b) ++s.seam_edges;
    }
  }
  return s;
}

}  // namespace texmap
