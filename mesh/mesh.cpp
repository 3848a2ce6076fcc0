#include "mesh.h"

#include "whole_huge_pages.h"

namespace texmap {

PolyMesh lean_polymesh() {
  PolyMesh om;
  // (found by their type and OpenMesh's default names; remove_property leaves an empty slot, which every copy, resize
  // and garbage collection skips)
  OpenMesh::VPropHandleT<PolyMesh::VertexData> v;
  OpenMesh::HPropHandleT<PolyMesh::HalfedgeData> h;
  OpenMesh::EPropHandleT<PolyMesh::EdgeData> e;
  OpenMesh::FPropHandleT<PolyMesh::FaceData> f;
  if (om.get_property_handle(v, "<vprop>")) om.remove_property(v);
  if (om.get_property_handle(h, "<hprop>")) om.remove_property(h);
  if (om.get_property_handle(e, "<eprop>")) om.remove_property(e);
  if (om.get_property_handle(f, "<fprop>")) om.remove_property(f);
  return om;
}

void request_corner_uvs(PolyMesh& om) {
  if (om.has_halfedge_texcoords2D()) return;
  om.request_halfedge_texcoords2D();
  std::vector<Vec2d>& uv = om.property(om.halfedge_texcoords2D_pph()).data_vector();
  const size_t room = count_in_whole_huge_pages(uv.size() + 6 * kRoomVertices, sizeof(Vec2d));
  if (room * sizeof(Vec2d) < kWholeHugePagesFrom) return;
  std::vector<Vec2d> placed;
  placed.reserve(room);
  placed.resize(uv.size());  // (Vec2d's constructor writes nothing: no page is touched)
  uv.swap(placed);
}

void request_attributes(Mesh& mesh) {
  auto& om = mesh.om;
  if (mesh.attrs.corner_uvs) request_corner_uvs(om);
  if (mesh.attrs.vertex_normals && !om.has_vertex_normals()) om.request_vertex_normals();
  if (mesh.attrs.corner_normals && !om.has_halfedge_normals()) om.request_halfedge_normals();
  if (mesh.attrs.vertex_colors && !om.has_vertex_colors()) om.request_vertex_colors();
}

FaceGroups FaceGroups::carried(const FaceGroups& from, const std::vector<uint32_t>& origin) {
  FaceGroups to;
  for (int k = 0; k < 4; ++k) to.names[k] = from.names[k];
  to.mtllibs = from.mtllibs;
  to.mtllib_dir = from.mtllib_dir;
  if (from.face.empty()) return to;
  to.face.reserve(origin.size());
  for (uint32_t f : origin) to.face.push_back(f < from.face.size() ? from.face[f] : std::array<int, 4>{-1, -1, -1, -1});
  return to;
}

}  // namespace texmap
