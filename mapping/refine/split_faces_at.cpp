#include "split_faces_at.h"

#include <cmath>

namespace texmap {

std::vector<int> split_faces_at(Mesh& mesh, const Polygons& g, const std::vector<std::pair<uint32_t, Vec3d>>& at) {
  PolyMesh& om = mesh.om;
  // Every property the mesh has gets a value on the new elements (zero where the soup did not read one).
  const bool vn = om.has_vertex_normals(), vc = om.has_vertex_colors();
  const bool cn = om.has_halfedge_normals(), cuv = om.has_halfedge_texcoords2D();
  std::vector<char> hole;
  for (int h : mesh.sharpness.hole_faces)
    if (h >= 0) {
      if (static_cast<size_t>(h) >= hole.size()) hole.resize(static_cast<size_t>(h) + 1, 0);
      hole[static_cast<size_t>(h)] = 1;
    }
  std::vector<int> made;
  made.reserve(at.size());
  // The arrays grown once to their final sizes (a mesh read in bulk has room for a few splits already; a property
  // requested since, such as the projection's texcoords, is copied here once instead of doubling).
  size_t corners = 0;
  for (const auto& a : at) corners += g.offs[a.first + 1] - g.offs[a.first];
  om.reserve(om.n_vertices() + at.size(), om.n_edges() + corners, om.n_faces() + corners);
  for (const auto& [f, point] : at) {
    const uint32_t b = g.offs[f], e = g.offs[f + 1];
    const double w = 1.0 / (e - b);
    Vec3d an(0, 0, 0), acn(0, 0, 0);
    Vec2d uvm(0, 0);
    double col[4] = {0, 0, 0, 0};
    for (uint32_t k = b; k < e; ++k) {
      const int v = g.cv[k];
      if (!g.attr_vn.empty()) an += g.attr_vn[v];
      if (!g.color.empty())
        for (int i = 0; i < 4; ++i) col[i] += g.color[v][i] * w;
      if (!g.attr_cn.empty()) acn += g.attr_cn[k];
      if (!g.old_uv.empty()) uvm += g.old_uv[k] * w;
    }
    const OpenMesh::VertexHandle c = om.add_vertex(point);
    made.push_back(c.idx());
    if (vn) om.set_normal(c, unit_or_zero(an));
    if (vc) {
      Vec4uc cc;
      for (int i = 0; i < 4; ++i) cc[i] = static_cast<unsigned char>(std::lround(col[i]));
      om.set_color(c, cc);
    }
    const size_t first_new = om.n_faces();
    const OpenMesh::FaceHandle fh(static_cast<int>(f));
    om.split_copy(fh, c);  // (face properties copied to the pieces; new halfedges' properties undefined until set)
    // Each piece is (the face's own halfedge a -> b, new b -> c, new c -> a): the corner at c gets the means, the
    // corner at a its value in the face; the corner at b is the face's own halfedge, unchanged.
    auto set_corner = [&](OpenMesh::HalfedgeHandle h, const Vec3d& n, const Vec2d& t) {
      if (cn) om.set_normal(h, n);
      if (cuv) om.set_texcoord2D(h, t);
    };
    auto piece = [&](OpenMesh::FaceHandle p) {
      OpenMesh::HalfedgeHandle first;
      for (auto h : om.fh_range(p)) {
        if (om.to_vertex_handle(h) == c) {
          set_corner(h, unit_or_zero(acn), uvm);
        } else if (om.from_vertex_handle(h) == c) {
          const int v = om.to_vertex_handle(h).idx();
          uint32_t k = b;
          while (k + 1 < e && g.cv[k] != v) ++k;
          set_corner(h, g.attr_cn.empty() ? Vec3d(0, 0, 0) : g.attr_cn[k], g.old_uv.empty() ? Vec2d(0, 0) : g.old_uv[k]);
          // The piece's loop starts at a (a, b, c: the face's own order, then the new vertex), as the corner lists
          // the projection reads it by: a face's unwrap across the seam starts from its first corner, and a piece
          // listed from b came out a whole turn away from its neighbours (CGAL's corner_with_hole.off).
          first = h;
        }
      }
      if (first.is_valid()) om.set_halfedge_handle(p, first);
    };
    piece(fh);
    for (size_t p = first_new; p < om.n_faces(); ++p) {
      piece(OpenMesh::FaceHandle(static_cast<int>(p)));
      if (!mesh.groups.face.empty())
        mesh.groups.face.push_back(f < mesh.groups.face.size() ? mesh.groups.face[f] : std::array<int, 4>{-1, -1, -1, -1});
      if (f < hole.size() && hole[f]) mesh.sharpness.hole_faces.push_back(static_cast<int>(p));
    }
  }
  if (!at.empty()) {
    mesh.corner_du.clear(), mesh.corner_dv.clear();
    mesh.attrs.corner_derivatives = false;
    mesh.source_vertex.clear();
  }
  return made;
}

}  // namespace texmap
