#include "polygon_soup.h"

#include "mesh/normals.h"

#include "mesh/mesh_soup.h"

#include "mesh/parallel_each.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace texmap {

namespace {
// `g` emptied as a new soup, but for its face and corner arrays (their memory is what a read into it reuses) and,
// with vertex_attrs, its per-vertex attributes.
void keep_only_arrays(Polygons& g, bool vertex_attrs) {
  Polygons fresh;
  fresh.offs = std::move(g.offs), fresh.cv = std::move(g.cv), fresh.attr_cn = std::move(g.attr_cn);
  fresh.old_uv = std::move(g.old_uv);
  if (vertex_attrs) fresh.color = std::move(g.color), fresh.attr_vn = std::move(g.attr_vn);
  g = std::move(fresh);
}

// Corner k of the soup from the mesh's halfedge h (the one pointing to the corner's vertex, holding its attributes).
inline void read_corner(const Mesh& mesh, Polygons& g, uint32_t k, OpenMesh::HalfedgeHandle h) {
  const PolyMesh& om = mesh.om;
  g.cv[k] = om.to_vertex_handle(h).idx();
  if (mesh.attrs.corner_normals) g.attr_cn[k] = om.normal(h);
  if (mesh.attrs.corner_uvs) g.old_uv[k] = om.texcoord2D(h);
}
}  // namespace

Polygons from_mesh(const Mesh& mesh) {
  Polygons g;
  from_mesh(mesh, g);
  return g;
}

void from_mesh(const Mesh& mesh, Polygons& g) {
  // Face by face in parallel (a 2M-triangle mesh is a hot path of every projection): the offsets from the faces'
  // valences first, then each face's corners written at its own place.
  const PolyMesh& om = mesh.om;
  const size_t nf = om.n_faces(), nv = om.n_vertices();
  keep_only_arrays(g, false);
  g.P = om.points();
  g.nv = nv;
  // Each array made with room for the corners of a few splits at a projection's poles (kRoomVertices), so the lists
  // read again after them fit where these are.
  auto room = [](auto& v, size_t n, size_t extra) {
    if (v.capacity() < n) v.reserve(n + extra);
  };
  room(g.offs, nf + 1, 3 * kRoomVertices);
  g.offs.resize(nf + 1);  // (every entry written below: uninitialized, no serial memset of 8 MB on 2M faces)
  g.offs[0] = 0;
  auto sized = [&](size_t nc) {  // (emptied first: after a triangle pass that gave up, nothing is copied over)
    auto make = [&](auto& v) { v.clear(), room(v, nc, 8 * kRoomVertices), v.resize(nc); };
    make(g.cv);
    if (mesh.attrs.corner_normals) make(g.attr_cn);
    if (mesh.attrs.corner_uvs) make(g.old_uv);
  };
  auto corner = [&](uint32_t k, OpenMesh::HalfedgeHandle h) { read_corner(mesh, g, k, h); };
  // Triangles first (most large meshes): each face's corners at 3 f, and whether it is one, in one walk of the
  // halfedges (a pass for the valences, then one for the corners, read them twice: 2M triangles 17 -> 9 ms).
  std::atomic<bool> triangles{nf < (size_t(1) << 31) / 3};
  if (triangles) {
    sized(3 * nf);
    parallel_each(nf, [&](size_t f) {
      if (!triangles.load(std::memory_order_relaxed)) return;  // (a polygon seen: the other faces wait for the pass below)
      const auto h0 = om.halfedge_handle(OpenMesh::FaceHandle(static_cast<int>(f)));
      const auto h1 = om.next_halfedge_handle(h0), h2 = om.next_halfedge_handle(h1);
      if (om.next_halfedge_handle(h2) != h0) {
        triangles.store(false, std::memory_order_relaxed);
        return;
      }
      const uint32_t k = static_cast<uint32_t>(3 * f);
      corner(k, h0), corner(k + 1, h1), corner(k + 2, h2);
      g.offs[f + 1] = k + 3;
    });
  }
  if (!triangles) {
    parallel_each(nf, [&](size_t f) { g.offs[f + 1] = om.valence(OpenMesh::FaceHandle(static_cast<int>(f))); });
    for (size_t f = 0; f < nf; ++f) g.offs[f + 1] += g.offs[f];
    sized(g.offs[nf]);
    parallel_each(nf, [&](size_t f) {
      uint32_t k = g.offs[f];
      for (auto h : om.fh_range(OpenMesh::FaceHandle(static_cast<int>(f)))) corner(k++, h);
    });
  }
  if (mesh.attrs.vertex_colors && nv) g.color.assign(om.vertex_colors(), om.vertex_colors() + nv);
  if (mesh.attrs.vertex_normals && nv) g.attr_vn.assign(om.vertex_normals(), om.vertex_normals() + nv);
}

void reread_faces(const Mesh& mesh, Polygons& g, const std::vector<uint32_t>& changed,
                  size_t first_new) {
  const PolyMesh& om = mesh.om;
  const size_t nf = om.n_faces(), nv = om.n_vertices(), old_nv = g.nv;
  bool same_sizes = first_new + 1 == g.offs.size() && first_new <= nf && old_nv <= nv;
  for (uint32_t f : changed)
    same_sizes = same_sizes && f < first_new && om.valence(OpenMesh::FaceHandle(static_cast<int>(f))) == g.offs[f + 1] - g.offs[f];
  if (!same_sizes) {  // a changed face has another corner count (a quad split into triangles): the whole soup again
    from_mesh(mesh, g);
    return;
  }
  keep_only_arrays(g, true);  // (everything else as from_mesh leaves it)
  g.P = om.points(), g.nv = nv;
  auto corner = [&](uint32_t k, OpenMesh::HalfedgeHandle h) { read_corner(mesh, g, k, h); };
  for (uint32_t f : changed) {
    uint32_t k = g.offs[f];
    for (auto h : om.fh_range(OpenMesh::FaceHandle(static_cast<int>(f)))) corner(k++, h);
  }
  for (size_t f = first_new; f < nf; ++f) {
    uint32_t k = g.offs[f];
    const auto fh = OpenMesh::FaceHandle(static_cast<int>(f));
    const size_t n = om.valence(fh);
    g.cv.resize(k + n);
    if (mesh.attrs.corner_normals) g.attr_cn.resize(k + n);
    if (mesh.attrs.corner_uvs) g.old_uv.resize(k + n);
    for (auto h : om.fh_range(fh)) corner(k++, h);
    g.offs.push_back(k);
  }
  for (size_t v = old_nv; v < nv; ++v) {
    const auto vh = OpenMesh::VertexHandle(static_cast<int>(v));
    if (mesh.attrs.vertex_colors) g.color.push_back(om.color(vh));
    if (mesh.attrs.vertex_normals) g.attr_vn.push_back(om.normal(vh));
  }
}

Vec3d poly_normal(const Polygons& g, size_t f) {
  FanNormal n;
  for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k) n.add(g.P[g.cv[k]]);
  return n.normal();
}
Vec3d poly_center(const Polygons& g, size_t f) {
  Vec3d c(0, 0, 0);
  for (uint32_t k = g.offs[f]; k < g.offs[f + 1]; ++k) c += g.P[g.cv[k]];
  return c / static_cast<double>(g.offs[f + 1] - g.offs[f]);
}

Vec3d unit_or_zero(const Vec3d& v) {
  const double l = v.norm();
  return l > 0 ? v / l : Vec3d(0, 0, 0);
}

namespace {
// A new vertex of `o` at position t along edge (a, b) of `g`, its per-vertex attributes interpolated there (normals
// renormalized, colours rounded); returns its index. Shared by split (t = 1/2) and cut_faces.
int append_edge_vertex(Polygons& o, const Polygons& g, int a, int b, double t) {
  const int idx = static_cast<int>(o.P_own.size());
  o.P_own.push_back((1 - t) * g.P[a] + t * g.P[b]);
  if (!g.N.empty()) o.N.push_back(unit_or_zero((1 - t) * g.N[a] + t * g.N[b]));
  if (!g.color.empty()) {
    Vec4uc c;
    for (int i = 0; i < 4; ++i) c[i] = static_cast<unsigned char>(std::lround((1 - t) * g.color[a][i] + t * g.color[b][i]));
    o.color.push_back(c);
  }
  if (!g.attr_vn.empty()) o.attr_vn.push_back(unit_or_zero((1 - t) * g.attr_vn[a] + t * g.attr_vn[b]));
  return idx;
}
}  // namespace

// Splits every marked edge at its midpoint; faces with a marked edge are fan-triangulated and each triangle is
// split by the red-green patterns (1, 2 or 3 marked edges), so no T-junctions arise.
Polygons split(const Polygons& g, std::unordered_map<uint64_t, int>& marks, bool longest_edge_closure) {
  // Longest-edge closure (Rivara): a triangle with any marked edge also gets its longest edge marked, repeated until
  // nothing changes. Without it, a triangle whose short edge is split gains a new edge as long as its old ones
  // (opposite vertex to midpoint), and rounds of refinement can chase an error along a fan of ever thinner slivers.
  for (bool changed = longest_edge_closure; changed;) {
    changed = false;
    for (size_t f = 0; f < g.faces(); ++f) {
      const uint32_t b0 = g.offs[f];
      if (g.offs[f + 1] - b0 != 3) continue;
      const int v[3] = {g.cv[b0], g.cv[b0 + 1], g.cv[b0 + 2]};
      bool any = false;
      int longest = 0;
      double best = -1;
      for (int i = 0; i < 3; ++i) {
        const int a1 = v[i], a2 = v[(i + 1) % 3];
        any |= marks.count(EdgeKey::of(a1, a2)) > 0;
        const double l = (g.P[a1] - g.P[a2]).sqrnorm();
        if (l > best) best = l, longest = i;
      }
      if (any && marks.emplace(EdgeKey::of(v[longest], v[(longest + 1) % 3]), -1).second) changed = true;
    }
  }
  Polygons o;
  o.P_own.assign(g.P, g.P + g.nv);
  o.N = g.N;
  o.color = g.color;
  o.attr_vn = g.attr_vn;
  const bool cn = !g.CN.empty(), acn = !g.attr_cn.empty(), cuv = !g.old_uv.empty();
  // New vertices at marked edges' midpoints.
  o.splits = g.splits;
  for (auto& [key, idx] : marks) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    idx = append_edge_vertex(o, g, a, b, 0.5);
    o.splits.emplace(key, idx);
  }
  if (!g.on_axis.empty()) o.on_axis.resize(o.P_own.size(), 0), std::copy(g.on_axis.begin(), g.on_axis.end(), o.on_axis.begin());
  struct C {
    int v;
    Vec3d n, an;
    Vec2d uv;
  };
  size_t src = 0;  // the face being split (emit's faces come from it)
  auto emit = [&](std::initializer_list<C> cs) {
    for (const C& c : cs) {
      o.cv.push_back(c.v);
      if (cn) o.CN.push_back(c.n);
      if (acn) o.attr_cn.push_back(c.an);
      if (cuv) o.old_uv.push_back(c.uv);
    }
    o.offs.push_back(static_cast<uint32_t>(o.cv.size())), o.origin.push_back(g.origin_of(src));
  };
  auto mid = [](const C& a, const C& b, int v) {
    return C{v, unit_or_zero(a.n + b.n), unit_or_zero(a.an + b.an), 0.5 * (a.uv + b.uv)};
  };
  for (size_t f = 0; f < g.faces(); ++f) {
    src = f;
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    auto corner = [&](uint32_t k) {
      return C{g.cv[k], cn ? g.CN[k] : Vec3d(0, 0, 0), acn ? g.attr_cn[k] : Vec3d(0, 0, 0), cuv ? g.old_uv[k] : Vec2d(0, 0)};
    };
    auto mark_of = [&](int a, int c) {
      auto it = marks.find(EdgeKey::of(a, c));
      return it == marks.end() ? -1 : it->second;
    };
    bool any = false;
    for (uint32_t k = b; k < e && !any; ++k) any = mark_of(g.cv[k], g.cv[k + 1 < e ? k + 1 : b]) >= 0;
    if (!any) {
      for (uint32_t k = b; k < e; ++k) {
        o.cv.push_back(g.cv[k]);
        if (cn) o.CN.push_back(g.CN[k]);
        if (acn) o.attr_cn.push_back(g.attr_cn[k]);
        if (cuv) o.old_uv.push_back(g.old_uv[k]);
      }
      o.offs.push_back(static_cast<uint32_t>(o.cv.size())), o.origin.push_back(g.origin_of(f));
      continue;
    }
    const uint32_t n = e - b;
    for (uint32_t k = 1; k + 1 < n; ++k) {
      const C A = corner(b), B = corner(b + k), D = corner(b + k + 1);
      // Only polygon edges (not the fan's diagonals) carry marks this round.
      const int mab = (k == 1) ? mark_of(A.v, B.v) : -1;
      const int mbd = mark_of(B.v, D.v);
      const int mda = (k + 2 == n) ? mark_of(D.v, A.v) : -1;
      const int count = (mab >= 0) + (mbd >= 0) + (mda >= 0);
      if (count == 0) {
        emit({A, B, D});
      } else if (count == 3) {
        const C m1 = mid(A, B, mab), m2 = mid(B, D, mbd), m3 = mid(D, A, mda);
        emit({A, m1, m3});
        emit({m1, B, m2});
        emit({m3, m2, D});
        emit({m1, m2, m3});
      } else if (count == 1) {
        if (mab >= 0) {
          const C m = mid(A, B, mab);
          emit({A, m, D});
          emit({m, B, D});
        } else if (mbd >= 0) {
          const C m = mid(B, D, mbd);
          emit({A, B, m});
          emit({A, m, D});
        } else {
          const C m = mid(D, A, mda);
          emit({A, B, m});
          emit({m, B, D});
        }
      } else {
        // Two marked edges: rotate so they are (X,Y) and (Y,Z) with (Z,X) unmarked.
        C X = A, Y = B, Z = D;
        int mxy = mab, myz = mbd;
        if (mab < 0) X = B, Y = D, Z = A, mxy = mbd, myz = mda;
        else if (mbd < 0) X = D, Y = A, Z = B, mxy = mda, myz = mab;
        const C m1 = mid(X, Y, mxy), m2 = mid(Y, Z, myz);
        emit({m1, Y, m2});
        emit({X, m1, m2});
        emit({X, m2, Z});
      }
    }
  }
  o.P = o.P_own.data();
  o.nv = o.P_own.size();
  return o;
}

Polygons cut_faces(const Polygons& g, std::unordered_map<uint64_t, std::pair<double, int>>& cuts,
                   const std::vector<std::vector<uint64_t>>& own, size_t& split_faces) {
  split_faces = 0;
  Polygons o;
  o.P_own.assign(g.P, g.P + g.nv);
  o.N = g.N, o.color = g.color, o.attr_vn = g.attr_vn, o.on_axis = g.on_axis;
  const bool cn = !g.CN.empty(), acn = !g.attr_cn.empty(), cuv = !g.old_uv.empty();
  o.splits = g.splits;
  for (auto& [key, cut] : cuts) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    cut.second = append_edge_vertex(o, g, a, b, cut.first);
    o.splits.emplace(key, cut.second);
    if (!o.on_axis.empty()) o.on_axis.push_back(0);
  }
  struct C {
    int v;
    Vec3d n, an;
    Vec2d uv;
  };
  size_t src = 0;  // the face being cut (put's faces come from it)
  auto put = [&](const std::vector<C>& cs) {
    for (const C& c : cs) {
      o.cv.push_back(c.v);
      if (cn) o.CN.push_back(c.n);
      if (acn) o.attr_cn.push_back(c.an);
      if (cuv) o.old_uv.push_back(c.uv);
    }
    o.offs.push_back(static_cast<uint32_t>(o.cv.size())), o.origin.push_back(g.origin_of(src));
  };
  std::vector<C> ring;
  std::vector<size_t> at;  // positions in ring of the new vertices
  for (size_t f = 0; f < g.faces(); ++f) {
    src = f;
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    ring.clear(), at.clear();
    for (uint32_t k = b; k < e; ++k) {
      const uint32_t k2 = k + 1 < e ? k + 1 : b;
      const C A{g.cv[k], cn ? g.CN[k] : Vec3d(0, 0, 0), acn ? g.attr_cn[k] : Vec3d(0, 0, 0), cuv ? g.old_uv[k] : Vec2d(0, 0)};
      const C B{g.cv[k2], cn ? g.CN[k2] : Vec3d(0, 0, 0), acn ? g.attr_cn[k2] : Vec3d(0, 0, 0), cuv ? g.old_uv[k2] : Vec2d(0, 0)};
      ring.push_back(A);
      const auto it = cuts.find(EdgeKey::of(A.v, B.v));
      if (it == cuts.end()) continue;
      const double t = A.v < B.v ? it->second.first : 1 - it->second.first;  // from A to B
      const uint64_t key = EdgeKey::of(A.v, B.v);
      if (f < own.size() && std::find(own[f].begin(), own[f].end(), key) != own[f].end()) at.push_back(ring.size());
      ring.push_back(C{it->second.second, unit_or_zero((1 - t) * A.n + t * B.n), unit_or_zero((1 - t) * A.an + t * B.an),
                       (1 - t) * A.uv + t * B.uv});
    }
    if (at.size() != 2) {
      put(ring);
      continue;
    }
    // The chord between the two new vertices: ring [at0 .. at1] and [at1 .. at0] (cyclically).
    std::vector<C> one(ring.begin() + static_cast<long>(at[0]), ring.begin() + static_cast<long>(at[1]) + 1);
    std::vector<C> two(ring.begin() + static_cast<long>(at[1]), ring.end());
    two.insert(two.end(), ring.begin(), ring.begin() + static_cast<long>(at[0]) + 1);
    put(one);
    put(two);
    ++split_faces;
  }
  o.P = o.P_own.data();
  o.nv = o.P_own.size();
  return o;
}

SharpnessTags carry_tags(const SharpnessTags& in, const Polygons& g) {
  SharpnessTags out = in;
  out.crease_edges.clear();
  out.crease_sharpness.clear();
  std::vector<std::pair<int, int>> stack;
  for (size_t i = 0; i < in.crease_edges.size(); ++i) {
    stack.assign(1, in.crease_edges[i]);
    while (!stack.empty()) {  // depth first, second half pushed first: the pieces come out in order along the edge
      const auto [a, b] = stack.back();
      stack.pop_back();
      const auto it = g.splits.find(EdgeKey::of(a, b));
      if (it == g.splits.end() || it->second < 0) {
        out.crease_edges.emplace_back(a, b);
        out.crease_sharpness.push_back(in.crease_sharpness[i]);
        continue;
      }
      stack.emplace_back(it->second, b);
      stack.emplace_back(a, it->second);
    }
  }
  if (!in.hole_faces.empty() && !g.origin.empty()) {
    std::vector<char> hole;
    for (int h : in.hole_faces) {
      if (h < 0) continue;
      if (static_cast<size_t>(h) >= hole.size()) hole.resize(static_cast<size_t>(h) + 1, 0);
      hole[static_cast<size_t>(h)] = 1;
    }
    out.hole_faces.clear();
    for (size_t f = 0; f < g.faces(); ++f)
      if (g.origin[f] < hole.size() && hole[g.origin[f]]) out.hole_faces.push_back(static_cast<int>(f));
  }
  return out;
}

Polygons fan_triangulate(const Polygons& g) {
  Polygons o = g;
  o.offs.assign(1, 0);
  o.cv.clear(), o.CN.clear(), o.attr_cn.clear(), o.old_uv.clear(), o.origin.clear();
  auto put = [&](uint32_t k) {
    o.cv.push_back(g.cv[k]);
    if (!g.CN.empty()) o.CN.push_back(g.CN[k]);
    if (!g.attr_cn.empty()) o.attr_cn.push_back(g.attr_cn[k]);
    if (!g.old_uv.empty()) o.old_uv.push_back(g.old_uv[k]);
  };
  for (size_t f = 0; f < g.faces(); ++f) {
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    for (uint32_t k = b + 1; k + 1 < e; ++k) {
      put(b), put(k), put(k + 1);
      o.offs.push_back(static_cast<uint32_t>(o.cv.size())), o.origin.push_back(g.origin_of(f));
    }
  }
  if (!g.P_own.empty()) o.P = o.P_own.data();
  return o;
}

Mesh to_mesh(const Mesh& in, const Polygons& g, const std::vector<Vec2d>& uv, Warnings& warnings) {
  MeshSoup s;
  s.file = in.source;
  s.positions.assign(g.P, g.P + g.nv);
  s.colors = g.color;
  s.color_alpha = in.attrs.color_alpha;
  s.vertex_normals = g.attr_vn;
  s.face_offsets.assign(g.offs.begin(), g.offs.end());
  s.corner_vertex.assign(g.cv.begin(), g.cv.end());
  if (!in.groups.empty()) {  // each face keeps its input face's object, group, material and smoothing group
    std::vector<uint32_t> origin(g.faces());
    for (size_t f = 0; f < origin.size(); ++f) origin[f] = g.origin_of(f);
    s.groups = FaceGroups::carried(in.groups, origin);
  }
  s.uv_pool = uv;
  s.corner_uv.resize(uv.size());
  for (size_t k = 0; k < uv.size(); ++k) s.corner_uv[k] = static_cast<int64_t>(k);
  if (!g.attr_cn.empty()) {
    s.normal_pool = g.attr_cn;
    s.corner_normal.resize(g.attr_cn.size());
    for (size_t k = 0; k < g.attr_cn.size(); ++k) s.corner_normal[k] = static_cast<int64_t>(k);
  }
  Mesh m = build_mesh(std::move(s), warnings);
  m.source = in.source;
  m.sharpness = carry_tags(in.sharpness, g);
  return m;
}


}  // namespace texmap
