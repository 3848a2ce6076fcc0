#include "mesh_soup.h"

#include "bulk_connectivity.h"
#include "normals.h"
#include "parallel_each.h"
#include "silence_openmesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <limits>
#include <cstdint>
#include <unordered_set>
#include <cmath>
#include <string>

namespace texmap {
namespace {

bool finite3(const Vec3d& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

std::string where_vertex(const MeshSoup& s, size_t i, long* line) {
  *line = s.line_of_vertex(i);
  return *line > 0 ? std::string() : "vertex " + std::to_string(i) + ": ";
}

void check_values(const MeshSoup& s) {
  for (size_t i = 0; i < s.positions.size(); ++i) {
    if (!finite3(s.positions[i])) {
      long line;
      std::string w = where_vertex(s, i, &line);
      throw MeshError(s.file, line, w + "vertex position is not finite (NaN or Inf)");
    }
  }
  for (size_t i = 0; i < s.vertex_normals.size(); ++i)
    if (!finite3(s.vertex_normals[i])) {
      long line;
      std::string w = where_vertex(s, i, &line);
      throw MeshError(s.file, line, w + "vertex normal is not finite");
    }
  for (size_t i = 0; i < s.vertex_uvs.size(); ++i)
    if (!std::isfinite(s.vertex_uvs[i][0]) || !std::isfinite(s.vertex_uvs[i][1])) {
      long line;
      std::string w = where_vertex(s, i, &line);
      throw MeshError(s.file, line, w + "texture coordinate is not finite");
    }
  for (size_t i = 0; i < s.uv_pool.size(); ++i)
    if (!std::isfinite(s.uv_pool[i][0]) || !std::isfinite(s.uv_pool[i][1]))
      throw MeshError(s.file, "texture coordinate " + std::to_string(i + 1) + " is not finite");
  for (size_t i = 0; i < s.normal_pool.size(); ++i)
    if (!finite3(s.normal_pool[i])) throw MeshError(s.file, "normal " + std::to_string(i + 1) + " is not finite");
}

std::string face_prefix(const MeshSoup& s, size_t f) {
  return s.has_lines() ? std::string() : "face " + std::to_string(f) + ": ";
}

std::string plural(const std::string& what, size_t n) {
  if (n == 1) return what;
  return what == "vertex" ? "vertices" : what + "s";
}

void check_index(const MeshSoup& s, size_t f, int64_t idx, size_t count, const char* what, int base) {
  if (idx < 0 || static_cast<size_t>(idx) >= count)
    throw MeshError(s.file, s.line_of_face(f),
                    face_prefix(s, f) + what + " index " + std::to_string(idx + base) + " is out of range (file has " +
                        std::to_string(count) + " " + plural(what, count) + ")");
}

// The arrays a reader filled must agree in size: a mismatch is a reader's bug, never an out-of-bounds read.
void check_sizes(const MeshSoup& s) {
  const size_t nv = s.positions.size(), nc = s.corner_vertex.size();
  auto per_vertex = [&](size_t n, const char* what) {
    if (n != 0 && n != nv)
      throw MeshError(s.file, std::string("the file gives ") + what + " for " + std::to_string(n) + " of its " +
                                  std::to_string(nv) + " vertices");
  };
  per_vertex(s.colors.size(), "colours");
  per_vertex(s.vertex_normals.size(), "normals");
  per_vertex(s.vertex_uvs.size(), "texture coordinates");
  if (!s.position_line.empty() && s.position_line.size() != nv) throw MeshError(s.file, "inconsistent vertex lines");
  if ((!s.corner_uv.empty() && s.corner_uv.size() != nc) || (!s.corner_normal.empty() && s.corner_normal.size() != nc))
    throw MeshError(s.file, "per-corner texture coordinates or normals do not match the faces' corners");
  if (s.face_offsets.empty() || s.face_offsets.front() != 0 || s.face_offsets.back() != nc ||
      !std::is_sorted(s.face_offsets.begin(), s.face_offsets.end()))
    throw MeshError(s.file, "inconsistent face corner lists");
  if (!s.face_line.empty() && s.face_line.size() != s.num_faces()) throw MeshError(s.file, "inconsistent face lines");
}

}  // namespace

Mesh build_mesh(MeshSoup&& s, Warnings& warnings, const BuildOptions& options) {
  silence_openmesh();
  check_sizes(s);
  check_values(s);
  const size_t nv = s.positions.size();
  const size_t nf = s.num_faces();
  const bool has_corner_uv = !s.corner_uv.empty();
  const bool has_corner_n = !s.corner_normal.empty();
  const int vbase = s.index_base;

  // ---- Per-face checks: sizes, indices, repeated vertices; compacted in place (no copy of a large mesh) ----
  size_t removed_repeats = 0, dropped_faces = 0, first_repeat_face = 0;
  size_t repeating_faces = 0, first_repeating_face = 0;  // faces repeating a vertex (options.copy_repeated_vertices)
  std::vector<uint32_t> repeating;                        // those faces, ascending
  BulkVector<int64_t>& cv = s.corner_vertex;
  BulkVector<int64_t>& cuv = s.corner_uv;
  BulkVector<int64_t>& cn = s.corner_normal;
  std::vector<uint32_t>& offsets = s.face_offsets;
  std::vector<uint32_t> src_face;  // original index of each kept face; empty while none was dropped (identity)
  std::vector<uint32_t> keep;
  std::vector<int64_t> sorted;
  // First, in parallel: is every face already clean (3 or more corners, every index in range, no vertex twice)? Then
  // the loop below would change nothing, and is skipped; otherwise it runs, in order, and words the first problem.
  std::atomic<bool> clean{offsets.size() == nf + 1 && offsets[0] == 0 && offsets[nf] == cv.size()};
  if (clean)
    tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 16384), [&](const tbb::blocked_range<size_t>& r) {
      bool ok = clean.load(std::memory_order_relaxed);  // (a local flag: the shared one is written once, at the end)
      for (size_t f = r.begin(); f < r.end() && ok; ++f) {
        const uint32_t b = offsets[f], e = offsets[f + 1];
        if (e < b + 3 || e - b > 32) {
          ok = false;
          break;
        }
        for (uint32_t k = b; k < e; ++k) {
          ok &= cv[k] >= 0 && static_cast<size_t>(cv[k]) < nv;
          if (has_corner_uv) ok &= cuv[k] >= -1 && (cuv[k] < 0 || static_cast<size_t>(cuv[k]) < s.uv_pool.size());
          if (has_corner_n) ok &= cn[k] >= -1 && (cn[k] < 0 || static_cast<size_t>(cn[k]) < s.normal_pool.size());
          for (uint32_t j = k + 1; j < e; ++j) ok &= cv[j] != cv[k];
        }
      }
      if (!ok) clean.store(false, std::memory_order_relaxed);
    });
  size_t w = 0, fo = 0;
  uint32_t fb = offsets[0];
  for (size_t f = 0; f < nf && !clean; ++f) {
    const uint32_t e = offsets[f + 1];
    const uint32_t n = e - fb;
    if (n < 3)
      throw MeshError(s.file, s.line_of_face(f),
                      face_prefix(s, f) + "face has " + std::to_string(n) + " " + plural("vertex", n) +
                          " (a face needs at least 3)");
    for (uint32_t k = fb; k < e; ++k) {
      check_index(s, f, cv[k], nv, "vertex", vbase);
      if (has_corner_uv && cuv[k] >= 0) check_index(s, f, cuv[k], s.uv_pool.size(), "texture coordinate", vbase);
      if (has_corner_n && cn[k] >= 0) check_index(s, f, cn[k], s.normal_pool.size(), "normal", vbase);
    }
    // Drop a corner that repeats the previous one (cyclically): the polygon's shape is unchanged.
    keep.clear();
    for (uint32_t k = fb; k < e; ++k) {
      const uint32_t prev = (k == fb) ? e - 1 : k - 1;
      if (cv[k] == cv[prev]) continue;
      keep.push_back(k);
    }
    if (keep.size() != n) {
      if (removed_repeats == 0 && dropped_faces == 0) first_repeat_face = f;
      removed_repeats += n - keep.size();
    }
    if (keep.size() < 3) {
      if (dropped_faces++ == 0)
        for (uint32_t i = 0; i < fo; ++i) src_face.push_back(i);
      fb = e;
      continue;
    }
    // A vertex twice in one face: pairwise for small faces, sorted for large ones (a face of 10^6 corners).
    int64_t repeated = -1;
    if (keep.size() <= 32) {
      for (size_t i = 0; i < keep.size() && repeated < 0; ++i)
        for (size_t j = i + 1; j < keep.size(); ++j)
          if (cv[keep[i]] == cv[keep[j]]) {
            repeated = cv[keep[i]];
            break;
          }
    } else {
      sorted.resize(keep.size());
      for (size_t i = 0; i < keep.size(); ++i) sorted[i] = cv[keep[i]];
      std::sort(sorted.begin(), sorted.end());
      const auto it = std::adjacent_find(sorted.begin(), sorted.end());
      if (it != sorted.end()) repeated = *it;
    }
    if (repeated >= 0 && options.copy_repeated_vertices) {
      if (repeating_faces++ == 0) first_repeating_face = f;
      repeating.push_back(static_cast<uint32_t>(fo));  // its index among the kept faces
    } else if (repeated >= 0)
      throw MeshError(s.file, s.line_of_face(f),
                      face_prefix(s, f) + "vertex " + std::to_string(repeated + vbase) + " appears twice in the face");
    for (uint32_t k : keep) {  // w <= k always: moving down in place is safe
      cv[w] = cv[k];
      if (has_corner_uv) cuv[w] = cuv[k];
      if (has_corner_n) cn[w] = cn[k];
      ++w;
    }
    offsets[++fo] = static_cast<uint32_t>(w);
    if (dropped_faces) src_face.push_back(static_cast<uint32_t>(f));
    fb = e;
  }
  if (!clean) {
    offsets.resize(fo + 1);
    cv.resize(w);
    if (has_corner_uv) cuv.resize(w);
    if (has_corner_n) cn.resize(w);
  }
  auto source_face = [&](size_t f) -> size_t { return src_face.empty() ? f : src_face[f]; };
  if (removed_repeats > 0)
    warnings.add(s.file, s.line_of_face(first_repeat_face),
                 std::to_string(removed_repeats) + " repeated consecutive corner(s) removed, " +
                     std::to_string(dropped_faces) + " face(s) with fewer than 3 distinct vertices dropped (first: face " +
                     std::to_string(first_repeat_face) + ")");

  // ---- Decide how normals are stored: per vertex when every corner of a vertex agrees ----
  Mesh mesh;
  mesh.source = s.file;
  AttributeSet& a = mesh.attrs;
  a.vertex_colors = !s.colors.empty();
  a.color_alpha = s.color_alpha;
  a.corner_uvs = has_corner_uv || !s.vertex_uvs.empty();
  a.vertex_normals = !s.vertex_normals.empty();
  std::vector<Vec3d> vnormal_from_corners;
  size_t corners_missing_uv = 0, corners_missing_n = 0;
  if (has_corner_n) {
    std::vector<int64_t> first(nv, -2);  // -2 unseen
    bool per_vertex = true;
    for (size_t k = 0; k < cv.size(); ++k) {
      int64_t& fi = first[cv[k]];
      const int64_t ni = cn[k];
      if (ni < 0) ++corners_missing_n;
      if (fi == -2) fi = ni;
      else if (fi != ni && (fi < 0 || ni < 0 || s.normal_pool[fi] != s.normal_pool[ni])) per_vertex = false;
    }
    if (per_vertex && corners_missing_n == 0) {
      a.vertex_normals = true;
      vnormal_from_corners.assign(nv, Vec3d(0, 0, 0));
      for (size_t v = 0; v < nv; ++v)
        if (first[v] >= 0) vnormal_from_corners[v] = s.normal_pool[first[v]];
    } else {
      a.corner_normals = true;
    }
  }
  if (has_corner_uv)
    for (int64_t t : cuv) corners_missing_uv += t < 0;
  if (corners_missing_uv > 0)
    warnings.add(s.file, std::to_string(corners_missing_uv) +
                             " corner(s) have no texture coordinate while others do; they were given (0, 0)");
  if (corners_missing_n > 0)
    warnings.add(s.file, std::to_string(corners_missing_n) +
                             " corner(s) have no normal while others do; they were given (0, 0, 0)");

  // ---- Build the OpenMesh mesh ----
  // The corners' vertices narrowed to 32 bits (OpenMesh's handles are ints; every index was checked against nv above),
  // and the soup's 64-bit array released: the build, the read's peak, holds 24 MB less on 2M triangles (48 MB, a
  // mapping of its own, returned to the kernel at once; bulk_vector.h).
  if (nv > static_cast<size_t>(std::numeric_limits<int32_t>::max()))
    throw MeshError(s.file, std::to_string(nv) + " vertices: more than a mesh can hold (2^31 - 1; OpenMesh's handles are 32-bit)");
  BulkVector<int32_t> corners(cv.size());
  parallel_each(cv.size(), [&](size_t k) { corners[k] = static_cast<int32_t>(cv[k]); });
  s.corner_vertex = BulkVector<int64_t>();
  PolyMesh& om = mesh.om;
  request_attributes(mesh);
  std::vector<int64_t> source_vertex;  // for duplicated vertices: the soup vertex they copy
  auto vertex_attributes = [&](OpenMesh::VertexHandle vh, int64_t i) {
    if (a.vertex_colors) om.set_color(vh, s.colors[i]);
    if (!s.vertex_normals.empty()) om.set_normal(vh, s.vertex_normals[i]);
    else if (!vnormal_from_corners.empty()) om.set_normal(vh, vnormal_from_corners[i]);
  };
  auto add_vertex = [&](int64_t i) {
    auto vh = om.add_vertex(s.positions[i]);
    vertex_attributes(vh, i);
    source_vertex.push_back(i);
    return vh;
  };
  // Corner k's texture coordinate and normal, on the halfedge that points to its vertex.
  auto corner_attributes = [&](uint32_t k, OpenMesh::HalfedgeHandle h) {
    if (a.corner_uvs) {
      Vec2d uv(0, 0);
      if (has_corner_uv) {
        if (cuv[k] >= 0) uv = s.uv_pool[cuv[k]];
      } else {
        uv = s.vertex_uvs[corners[k]];
      }
      om.set_texcoord2D(h, uv);
    }
    if (a.corner_normals) om.set_normal(h, cn[k] >= 0 ? s.normal_pool[cn[k]] : Vec3d(0, 0, 0));
  };
  // Faces of zero area, counted in parallel beside the bulk connectivity, whose counting sort is serial. (Through P:
  // the connectivity moves the positions' vector into the mesh meanwhile; their memory stays where it is.)
  const Vec3d* const P = s.positions.data();
  const size_t n_positions = s.positions.size();
  size_t zero_area = 0, first_zero_area = 0;
  auto find_zero_area = [&] {
    std::atomic<size_t> zero{0}, first_zero{SIZE_MAX};
    parallel_each(offsets.size() - 1, [&](size_t f) {
      const uint32_t b = offsets[f], e = offsets[f + 1];
      FanNormal fan;
      double scale = 0;
      for (uint32_t k = b; k < e; ++k) {
        fan.add(P[corners[k]]);
        scale = std::max(scale, (P[corners[k]] - P[corners[k + 1 < e ? k + 1 : b]]).sqrnorm());
      }
      const double len = fan.normal().norm();
      if (len > 1e-300 && !(len <= 1e-15 * scale)) return;
      ++zero;
      for (size_t cur = first_zero.load(); f < cur && !first_zero.compare_exchange_weak(cur, f);) {
      }
    });
    zero_area = zero;
    if (zero_area) first_zero_area = source_face(first_zero);
  };

  size_t nonmanifold = 0, first_nonmanifold = 0;
  BulkVector<int> corner_he;
  bool bulk = false, moved_in = false;
  {
    // The count on TBB's threads, the connectivity on this one: its arrays then come from this thread's malloc arena,
    // as the rest of the job's do (built on a worker thread, they left 30 MB more resident at the job's peak).
    tbb::task_group other;
    other.run(find_zero_area);
    // The soup's positions become the mesh's points, one vector of the same type for another: no copy, and 24 MB of
    // a 2M-triangle read not touched a second time. Moved in by the connectivity when they have the room its reserve
    // asks for (the readers make them so), else after it (its reserve then makes room of its own, never touched);
    // given back if the faces need the one-by-one path.
    moved_in = s.positions.capacity() >= nv + kRoomVertices;
    if (repeating.empty()) bulk = build_connectivity(om, nv, corners, offsets, corner_he, moved_in ? &s.positions : nullptr);
    other.wait();
  }
  if (bulk) {
    // A manifold mesh: its connectivity in bulk (its points the soup's positions), the attributes in flat passes.
    // (in parallel: each loop writes only its own vertex, face or halfedge)
    if (!moved_in) om.property(om.points_pph()).data_vector().swap(s.positions);
    if (a.vertex_colors || a.vertex_normals)
      parallel_each(nv, [&](size_t i) { vertex_attributes(OpenMesh::VertexHandle(static_cast<int>(i)), static_cast<int64_t>(i)); });
    if (a.corner_uvs || a.corner_normals)
      parallel_each(corners.size(), [&](size_t k) { corner_attributes(static_cast<uint32_t>(k), OpenMesh::HalfedgeHandle(corner_he[k])); });
  } else {
    om.reserve(nv, corners.size(), offsets.size() - 1);
    source_vertex.reserve(nv);
    for (size_t i = 0; i < nv; ++i) add_vertex(static_cast<int64_t>(i));
    std::vector<OpenMesh::VertexHandle> vh;
    size_t next_repeating = 0;
    for (size_t f = 0; f + 1 < offsets.size(); ++f) {
      const uint32_t b = offsets[f], e = offsets[f + 1];
      vh.clear();
      for (uint32_t k = b; k < e; ++k) vh.emplace_back(static_cast<int>(corners[k]));
      if (next_repeating < repeating.size() && repeating[next_repeating] == f) {  // the later corners get copies
        ++next_repeating;
        std::unordered_set<int> seen;
        for (auto& h : vh)
          if (!seen.insert(h.idx()).second) h = add_vertex(source_vertex[h.idx()]);
      }
      auto fh = om.add_face(vh);
      if (!fh.is_valid()) {
        // Non-manifold edge or vertex: OpenMesh's halfedge structure cannot hold it. Keep the face with its own
        // copies of its vertices (same positions and attributes), as OpenMesh's own OBJ reader does.
        if (nonmanifold++ == 0) first_nonmanifold = source_face(f);
        // Copies only of the vertices other faces already use: a vertex no face has yet stays itself, so the repair
        // never leaves an original vertex isolated that the file's faces used. All copies if that still fails.
        std::vector<OpenMesh::VertexHandle> orig = vh;
        for (auto& h : vh)
          if (!om.is_isolated(h)) h = add_vertex(source_vertex[h.idx()]);
        fh = om.add_face(vh);
        if (!fh.is_valid()) {
          for (size_t i = 0; i < vh.size(); ++i)
            if (vh[i] == orig[i]) vh[i] = add_vertex(source_vertex[orig[i].idx()]);
          fh = om.add_face(vh);
        }
        if (!fh.is_valid())
          throw MeshError(s.file, s.line_of_face(source_face(f)), face_prefix(s, source_face(f)) + "face could not be added");
      }
      if (!a.corner_uvs && !a.corner_normals) continue;
      // Walk the face's halfedges in order; each points to the corner's vertex.
      auto h0 = om.halfedge_handle(fh);
      uint32_t k0 = b;
      while (om.to_vertex_handle(h0) != vh[k0 - b]) ++k0;
      auto h = h0;
      for (uint32_t i = 0; i < e - b; ++i, h = om.next_halfedge_handle(h)) corner_attributes(b + (k0 - b + i) % (e - b), h);
    }
  }
  if (repeating_faces > 0)
    warnings.add(s.file, s.line_of_face(first_repeating_face),
                 std::to_string(repeating_faces) + " face(s) repeating a vertex were given their own copies of it (first: face " +
                     std::to_string(first_repeating_face) + ")");
  if (om.n_vertices() > nv) {  // (only the one-by-one path makes copies)
    mesh.source_vertex.resize(om.n_vertices());
    for (size_t v = 0; v < source_vertex.size(); ++v) mesh.source_vertex[v] = static_cast<int>(source_vertex[v]);
  }
  if (nonmanifold > 0)
    warnings.add(s.file, s.line_of_face(first_nonmanifold),
                 std::to_string(nonmanifold) + " face(s) on non-manifold edges or vertices were given their own copies "
                 "of their vertices (first: face " + std::to_string(first_nonmanifold) + ")");
  if (zero_area > 0)
    warnings.add(s.file, s.line_of_face(first_zero_area),
                 std::to_string(zero_area) + " face(s) have zero area (first: face " + std::to_string(first_zero_area) + ")");
  size_t isolated = 0;
  for (auto v : om.vertices()) isolated += om.is_isolated(v);
  if (isolated > 0) warnings.add(s.file, std::to_string(isolated) + " isolated vertex(es) (used by no face) kept");
  for (size_t k = 0; k < s.sharpness.crease_edges.size(); ++k) {
    const auto [ca, cb] = s.sharpness.crease_edges[k];
    if (ca < 0 || cb < 0 || static_cast<size_t>(ca) >= n_positions || static_cast<size_t>(cb) >= n_positions || ca == cb)
      throw MeshError(s.file, "crease " + std::to_string(k) + ": vertices " + std::to_string(ca) + ", " + std::to_string(cb) +
                                  " are not an edge of " + std::to_string(n_positions) + " vertices (0-based)");
  }
  for (int v : s.sharpness.corner_vertices)
    if (v < 0 || static_cast<size_t>(v) >= n_positions)
      throw MeshError(s.file, "corner tag: vertex " + std::to_string(v) + " out of range (0-based, " +
                                  std::to_string(n_positions) + " vertices)");
  // Hole tags name faces of the file: renumbered past faces dropped above, dropped with them.
  if (!s.sharpness.hole_faces.empty()) {
    std::vector<int> kept_index(nf, -1);
    for (size_t f = 0; f + 1 < offsets.size(); ++f) kept_index[source_face(f)] = static_cast<int>(f);
    std::vector<int> holes;
    for (int h : s.sharpness.hole_faces) {
      if (h < 0 || static_cast<size_t>(h) >= nf)
        throw MeshError(s.file, "hole tag: face " + std::to_string(h) + " out of range (0-based, " + std::to_string(nf) + " faces)");
      if (kept_index[h] >= 0) holes.push_back(kept_index[h]);
    }
    s.sharpness.hole_faces = std::move(holes);
  }
  mesh.sharpness = std::move(s.sharpness);
  if (!s.groups.empty()) {
    std::vector<uint32_t> origin(offsets.size() - 1);
    for (size_t f = 0; f < origin.size(); ++f) origin[f] = static_cast<uint32_t>(source_face(f));
    if (!s.groups.face.empty() && s.groups.face.size() != nf)
      throw MeshError(s.file, "the face groups list " + std::to_string(s.groups.face.size()) + " faces, the file has " + std::to_string(nf));
    mesh.groups = FaceGroups::carried(s.groups, origin);
  }
  return mesh;
}

}  // namespace texmap
