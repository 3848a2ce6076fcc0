#include "bulk_connectivity.h"

#include "parallel_each.h"
#include "silence_openmesh.h"
#include "whole_huge_pages.h"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <limits>

namespace texmap {

namespace {

// The corners' faces and cyclic neighbours. Triangles: by arithmetic (no per-corner array: a 2M-triangle read holds
// 24 MB less, and the hot sorts and walks read no memory for them); any polygons: through a per-corner face array.
struct Triangles {
  uint32_t face(uint32_t k) const { return k / 3; }
  uint32_t next(uint32_t k) const { return k % 3 == 2 ? k - 2 : k + 1; }
  uint32_t prev(uint32_t k) const { return k % 3 == 0 ? k + 2 : k - 1; }
};
struct AnyPolygons {
  const std::vector<uint32_t>& offs;
  std::vector<uint32_t> face_of;
  uint32_t face(uint32_t k) const { return face_of[k]; }
  uint32_t next(uint32_t k) const { return k + 1 < offs[face_of[k] + 1] ? k + 1 : offs[face_of[k]]; }
  uint32_t prev(uint32_t k) const { return k > offs[face_of[k]] ? k - 1 : offs[face_of[k] + 1] - 1; }
};

// The connectivity itself (`build`'s, once OpenMesh's arrays are under way in `arrays`): false when not a manifold.
template <class Layout>
bool connect(PolyMesh& om, size_t nv, const BulkVector<int32_t>& cv, const std::vector<uint32_t>& offs,
             BulkVector<int>& corner_he, const Layout& layout, tbb::task_group& arrays, size_t ne_made) {
  using OpenMesh::FaceHandle;
  using OpenMesh::HalfedgeHandle;
  using OpenMesh::VertexHandle;
  const size_t nc = cv.size();
  const size_t nf = offs.size() - 1;
  // The loops over vertices and corners run in parallel (each writes only its own element; the halfedges they set are
  // distinct: every halfedge is one corner's, or the boundary twin of one, and the next of exactly one).
  auto next = [&](uint32_t k) { return layout.next(k); };
  auto prev = [&](uint32_t k) { return layout.prev(k); };
  auto to = [&](uint32_t k) { return cv[next(k)]; };

  // Each vertex's corners (its outgoing halfedges), sorted by the vertex they point to: a counting sort, then a sort
  // of each (small) range. Two corners pointing the same way along one edge make it non-manifold.
  // (Serial: a parallel counting sort needs a histogram per thread, nv entries each; on two cores it gained nothing
  // measurable, and on a many-core machine with a large mesh it would hold gigabytes.)
  std::vector<uint32_t> start(nv + 1, 0);
  BulkVector<uint32_t> by_vertex(nc);  // (BulkVector: arrays written whole before they are read, not zeroed first)
  for (int32_t v : cv) ++start[static_cast<size_t>(v) + 1];
  for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t k = 0; k < nc; ++k) by_vertex[fill[static_cast<size_t>(cv[k])]++] = k;
  }
  BulkVector<int32_t> key(nc);  // the pointed-to vertex of each corner, in by_vertex order (sorted alongside)
  std::atomic<bool> manifold{true};
  parallel_each(nv, [&](size_t v) {
    const uint32_t b = start[v], e = start[v + 1];
    if (e - b > 1)
      std::sort(by_vertex.begin() + b, by_vertex.begin() + e,
                [&](uint32_t x, uint32_t y) { const int32_t tx = to(x), ty = to(y); return tx != ty ? tx < ty : x < y; });
    for (uint32_t i = b; i < e; ++i) {
      key[i] = to(by_vertex[i]);
      if (i > b && key[i] == key[i - 1]) manifold = false;  // an edge used twice in one direction
    }
  });
  if (!manifold) return false;
  // The twin of corner k (a -> b) is b's corner pointing to a, if any.
  BulkVector<int> twin(nc);
  parallel_each(nc, [&](size_t k) {
    const size_t b = static_cast<size_t>(to(static_cast<uint32_t>(k)));
    const auto lo = key.begin() + start[b], hi = key.begin() + start[b + 1];
    const auto it = std::lower_bound(lo, hi, cv[k]);
    twin[k] = it != hi && *it == cv[k] ? static_cast<int>(by_vertex[static_cast<size_t>(it - key.begin())]) : -1;
  });
  key.clear();
  key.shrink_to_fit();
  // Halfedges as add_face numbers them: a new edge per corner in order, unless an earlier corner made its twin.
  // In parallel: the new edges counted per block of corners, numbered from the blocks before; then each other
  // corner takes its (earlier, so new) twin's edge.
  BulkVector<int>& he = corner_he;
  he.resize(nc);  // (every element written below)
  auto makes_edge = [&](size_t k) { return !(twin[k] >= 0 && static_cast<size_t>(twin[k]) < k); };
  const size_t blocks = std::max<size_t>(1, std::min<size_t>(256, nc / 16384));
  const size_t per_block = (nc + blocks - 1) / blocks;
  std::vector<int> first_edge(blocks + 1, 0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    int n = 0;
    for (size_t k = b * per_block; k < std::min(nc, (b + 1) * per_block); ++k) n += makes_edge(k);
    first_edge[b + 1] = n;
  });
  for (size_t b = 0; b < blocks; ++b) first_edge[b + 1] += first_edge[b];
  const int ne = first_edge[blocks];
  std::vector<int> vertex_he(nv, -1);
  // The halfedge numbers, then the fans.
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    int e = first_edge[b];
    for (size_t k = b * per_block; k < std::min(nc, (b + 1) * per_block); ++k)
      if (makes_edge(k)) he[k] = 2 * e++;
  });
  parallel_each(nc, [&](size_t k) {
    if (!makes_edge(k)) he[k] = he[static_cast<size_t>(twin[k])] ^ 1;
  });
  // Every vertex's corners must form one fan: walking from corner to corner across the edge each comes in by
  // (c -> twin[prev(c)]) from the one whose outgoing edge is on the boundary (any, for a closed fan) reaches them
  // all. Its halfedge: the outgoing boundary halfedge, or (closed) the outgoing halfedge of its last face.
  parallel_each(nv, [&](size_t v) {
    const uint32_t b = start[v], e = start[v + 1];
    if (b == e) return;  // isolated
    uint32_t first = by_vertex[b];
    int open = 0;
    for (uint32_t i = b; i < e; ++i)
      if (twin[by_vertex[i]] < 0) ++open, first = by_vertex[i];
    if (open > 1) {  // two gaps: faces meeting only at this vertex
      manifold = false;
      return;
    }
    uint32_t c = first, steps = 0, last_face = 0;
    int c_he = -1;
    while (true) {
      ++steps;
      if (layout.face(c) >= last_face) last_face = layout.face(c), c_he = he[c];
      const int t = twin[prev(c)];
      if (t < 0) {
        if (open == 0) {  // cannot happen in a closed fan
          manifold = false;
          return;
        }
        vertex_he[v] = he[prev(c)] ^ 1;
        break;
      }
      c = static_cast<uint32_t>(t);
      if (c == first || steps > e - b) break;
    }
    if (steps != e - b) {  // more than one fan around the vertex
      manifold = false;
      return;
    }
    if (open == 0) vertex_he[v] = c_he;
  });
  arrays.wait();
  if (!manifold) return false;
  if (static_cast<size_t>(ne) != ne_made) om.resize(nv, static_cast<size_t>(ne), nf);  // (within the reserved room)
  parallel_each(nc, [&](size_t kk) {
    const uint32_t k = static_cast<uint32_t>(kk);
    const HalfedgeHandle h(he[k]);
    om.set_vertex_handle(h, VertexHandle(static_cast<int>(to(k))));
    om.set_face_handle(h, FaceHandle(static_cast<int>(layout.face(k))));
    om.set_next_halfedge_handle(h, HalfedgeHandle(he[next(k)]));
    if (twin[k] < 0) {  // the boundary halfedge opposite: it points to this corner's vertex, then leaves it
      const HalfedgeHandle o(he[k] ^ 1);
      om.set_vertex_handle(o, VertexHandle(static_cast<int>(cv[k])));
      om.set_next_halfedge_handle(o, HalfedgeHandle(vertex_he[static_cast<size_t>(cv[k])]));
    }
  });
  parallel_each(nf, [&](size_t f) { om.set_halfedge_handle(FaceHandle(static_cast<int>(f)), HalfedgeHandle(he[offs[f + 1] - 1])); });
  parallel_each(nv, [&](size_t v) {
    if (vertex_he[v] >= 0) om.set_halfedge_handle(VertexHandle(static_cast<int>(v)), HalfedgeHandle(vertex_he[v]));
  });
  // Corner k's attributes live on the halfedge that points to its vertex: the previous corner's.
  // (into twin's storage, no longer needed: one array fewer at the peak of a read)
  parallel_each(nc, [&](size_t k) { twin[k] = he[prev(static_cast<uint32_t>(k))]; });
  corner_he.swap(twin);
  return true;
}

template <class Layout>
bool build(PolyMesh& om, size_t nv, const BulkVector<int32_t>& cv, const std::vector<uint32_t>& offs,
           BulkVector<int>& corner_he, const Layout& layout, std::vector<Vec3d>* points) {
  const size_t nc = cv.size();
  const size_t nf = offs.size() - 1;
  // OpenMesh's arrays are made by one serial resize, which default-constructs the halfedges and so touches their
  // pages first, on one thread: 96 MB on 2M triangles, 0.17 s when the machine's memory is cold (0.04 s warm). It
  // starts here, on another thread, beside all of the connectivity below (which touches no mesh), sized for the
  // edge count of a closed mesh (half the corners) with room reserved, untouched, for every corner to be its own
  // edge; once the edges are counted the arrays are resized to the count (only the boundary's extra edges are then
  // touched, or the surplus dropped). Before, it ran beside the numbering and fan walk only, after the sorts and
  // the twins, which cold took 0.12 s of their own. (Should the faces not be a manifold, the arrays are cleared.)
  // (with room for a few splits at a projection's poles: kRoomVertices)
  silence_openmesh();
  const size_t ne_closed = nc / 2;
  // The room is reserved here, the pages touched on the other thread: a worker thread's allocations come from a
  // glibc arena of its own, which is not given huge pages (the faces' and vertices' arrays were 2,650 faults of 4 KB
  // on 2M triangles). The edges' room is whole huge pages (whole_huge_pages.h). The points are the caller's, moved in
  // first: a room of OpenMesh's own for them (24 MB on 2M triangles), never touched and freed once the caller's
  // replaced it, was a hole in the heap that later arrays took fresh pages from while the build's freed ones sat
  // unused (16 MB more at the whole job's peak: 338 against 322 MB).
  std::vector<Vec3d>& om_points = om.property(om.points_pph()).data_vector();
  if (points) om_points.swap(*points);
  auto give_back = [&] {
    if (points) om_points.swap(*points);
  };
  om.reserve(nv + kRoomVertices, count_in_whole_huge_pages(nc + 3 * kRoomVertices, sizeof(OpenMesh::ArrayItems::Edge)),
             nf + 2 * kRoomVertices);
  tbb::task_group arrays;
  arrays.run([&] { om.resize(nv, ne_closed, nf); });
  // Every way out waits for it (a task still running would write into `om` after the caller cleared it).
  auto abandon = [&] {
    arrays.wait();
    give_back();
    om.clear();
    return false;
  };
  try {
    return connect(om, nv, cv, offs, corner_he, layout, arrays, ne_closed) || abandon();
  } catch (...) {
    try {
      arrays.wait();
    } catch (...) {
    }
    give_back();
    throw;
  }
}

}  // namespace

bool build_connectivity(PolyMesh& om, size_t nv, const BulkVector<int32_t>& cv, const std::vector<uint32_t>& offs,
                        BulkVector<int>& corner_he, std::vector<Vec3d>* points) {
  const size_t nc = cv.size();
  if (offs.empty() || om.n_vertices() != 0 || om.n_faces() != 0) return false;
  if (points && points->size() != nv) return false;
  const size_t nf = offs.size() - 1;
  if (nc >= (size_t(1) << 30) || nv >= (size_t(1) << 31)) return false;  // halfedge ids are ints: 2 per corner
  if (offs[nf] != nc) return false;
  std::atomic<bool> triangles{nc == 3 * nf && offs[0] == 0};
  if (triangles)
    parallel_each(nf, [&](size_t f) {
      if (offs[f + 1] != 3 * (f + 1)) triangles.store(false, std::memory_order_relaxed);
    });
  if (triangles) return build(om, nv, cv, offs, corner_he, Triangles{}, points);
  AnyPolygons layout{offs, std::vector<uint32_t>(nc)};
  parallel_each(nf, [&](size_t f) {
    for (uint32_t k = offs[f]; k < offs[f + 1]; ++k) layout.face_of[k] = static_cast<uint32_t>(f);
  });
  return build(om, nv, cv, offs, corner_he, layout, points);
}

}  // namespace texmap
