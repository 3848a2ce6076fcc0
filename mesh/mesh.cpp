#include "mesh.h"

namespace texmap {

void request_attributes(Mesh& mesh) {
  auto& om = mesh.om;
  if (mesh.attrs.corner_uvs && !om.has_halfedge_texcoords2D()) om.request_halfedge_texcoords2D();
  if (mesh.attrs.vertex_normals && !om.has_vertex_normals()) om.request_vertex_normals();
  if (mesh.attrs.corner_normals && !om.has_halfedge_normals()) om.request_halfedge_normals();
  if (mesh.attrs.vertex_colors && !om.has_vertex_colors()) om.request_vertex_colors();
}

}  // namespace texmap
