#include "file_facts.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

namespace texmap {

FileFacts file_facts(const MeshSoup& s) {
  FileFacts r;
  r.vertices = s.positions.size();
  r.faces = s.num_faces();
  r.corners = s.corner_vertex.size();
  const size_t nv = r.vertices;
  std::vector<char> used(nv, 0);
  struct Side {
    uint64_t key;   // undirected edge
    uint32_t face;
    bool forward;   // a < b in the face's direction
  };
  std::vector<Side> sides;
  sides.reserve(r.corners);
  std::vector<int64_t> f_sorted;
  std::unordered_map<std::string, uint32_t> seen_faces;
  for (size_t f = 0; f < r.faces; ++f) {
    const uint32_t b = s.face_offsets[f], e = s.face_offsets[f + 1];
    f_sorted.clear();
    bool ok = true;
    for (uint32_t k = b; k < e; ++k) {
      const int64_t v = s.corner_vertex[k];
      if (v < 0 || static_cast<size_t>(v) >= nv) ok = false;
      else used[v] = 1, f_sorted.push_back(v);
    }
    if (!ok || e - b < 3) continue;
    std::sort(f_sorted.begin(), f_sorted.end());
    if (std::adjacent_find(f_sorted.begin(), f_sorted.end()) != f_sorted.end()) {
      ++r.faces_with_repeats;
      continue;
    }
    const std::string key(reinterpret_cast<const char*>(f_sorted.data()), f_sorted.size() * sizeof(int64_t));
    if (!seen_faces.emplace(key, static_cast<uint32_t>(f)).second) ++r.duplicate_faces;
    for (uint32_t k = b; k < e; ++k) {
      const int64_t a = s.corner_vertex[k], c = s.corner_vertex[k + 1 < e ? k + 1 : b];
      const uint64_t lo = static_cast<uint64_t>(std::min(a, c)), hi = static_cast<uint64_t>(std::max(a, c));
      sides.push_back({(lo << 32) | hi, static_cast<uint32_t>(f), a < c});
    }
  }
  for (char u : used) r.isolated_vertices += !u;
  // Non-manifold edges: more than two sides, or two sides in the same direction.
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.key < y.key; });
  std::vector<char> bad_vertex(nv, 0);
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const bool bad = j - i > 2 || (j - i == 2 && sides[i].forward == sides[i + 1].forward);
    if (bad) {
      ++r.nonmanifold_edges;
      bad_vertex[sides[i].key >> 32] = bad_vertex[sides[i].key & 0xffffffffu] = 1;
    }
    i = j;
  }
  // Bowtie vertices: the faces around a vertex, joined through the edges they share at it, form more than one fan.
  // Union-find over (vertex, face) incidences, joined where two faces share an edge at the vertex.
  std::vector<std::pair<int64_t, uint32_t>> inc;  // (vertex, face)
  inc.reserve(r.corners);
  for (size_t f = 0; f < r.faces; ++f)
    for (uint32_t k = s.face_offsets[f]; k < s.face_offsets[f + 1]; ++k)
      if (s.corner_vertex[k] >= 0 && static_cast<size_t>(s.corner_vertex[k]) < nv) inc.emplace_back(s.corner_vertex[k], f);
  std::sort(inc.begin(), inc.end());
  inc.erase(std::unique(inc.begin(), inc.end()), inc.end());
  std::vector<size_t> parent(inc.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto index_of = [&](int64_t v, uint32_t f) {
    return static_cast<size_t>(std::lower_bound(inc.begin(), inc.end(), std::make_pair(v, f)) - inc.begin());
  };
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const int64_t ends[2] = {static_cast<int64_t>(sides[i].key >> 32), static_cast<int64_t>(sides[i].key & 0xffffffffu)};
    const uint32_t first = sides[i].face;
    for (auto side = sides.begin() + static_cast<std::ptrdiff_t>(i) + 1; side != sides.begin() + static_cast<std::ptrdiff_t>(j); ++side)
      for (int64_t v : ends) {
        const size_t x = index_of(v, first), y = index_of(v, side->face);
        if (x < inc.size() && y < inc.size()) parent[find(x)] = find(y);
      }
    i = j;
  }
  for (size_t i = 0; i < inc.size();) {
    size_t j = i;
    size_t fans = 0;
    while (j < inc.size() && inc[j].first == inc[i].first) fans += find(j) == j, ++j;
    if (fans > 1) bad_vertex[inc[i].first] = 1;
    i = j;
  }
  for (char b : bad_vertex) r.nonmanifold_vertices += b;
  return r;
}

}  // namespace texmap
