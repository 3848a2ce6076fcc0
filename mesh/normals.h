// Vertex normals computed from the geometry, and the face normal of a polygon.
#pragma once

#include "mesh.h"

#include <cmath>

#include <vector>

namespace texmap {

enum class NormalWeighting { Angle, Area, Face };

// The normal of a polygon from its corners in order: the sum of its fan's cross products about the first corner
// (Newell's normal, taken about a corner so that far-from-origin meshes keep their precision). Its direction is the
// polygon's orientation, its length twice the (projected) area; zero for a polygon with no area. The one face-normal
// routine: the OpenMesh face, the reader's zero-area check, the soups of refinement and displacement all use it.
class FanNormal {
 public:
  void add(const Vec3d& p) {
    if (count_++ == 0) {
      origin_ = p;
      return;
    }
    const Vec3d d = p - origin_;
    if (count_ > 2) sum_ += cross(prev_, d);
    prev_ = d;
  }
  const Vec3d& normal() const { return sum_; }

 private:
  Vec3d origin_{0, 0, 0}, prev_{0, 0, 0}, sum_{0, 0, 0};
  int count_ = 0;
};

// Newell's normal of face f: its direction is the face's orientation, its length twice the (projected) area.
// Zero for a face with no area.
Vec3d newell_normal(const PolyMesh& om, OpenMesh::FaceHandle f);

// The angle of face(h) at the vertex h points to (between its edges to the previous and the next corner), in
// radians: atan2(|e0 x e1|, e0 . e1), accurate for small and obtuse angles alike. The angle weight of vertex normals
// and of the bump frames' per-corner averages.
inline double corner_angle(const PolyMesh& om, OpenMesh::HalfedgeHandle h) {
  const Vec3d p = om.point(om.to_vertex_handle(h));
  const Vec3d e0 = om.point(om.from_vertex_handle(h)) - p;
  const Vec3d e1 = om.point(om.to_vertex_handle(om.next_halfedge_handle(h))) - p;
  return std::atan2(cross(e0, e1).norm(), dot(e0, e1));
}

// Unit vertex normals: each face's unit normal weighted by the corner angle (Thürmer & Wüthrich 1998), by the face
// area, or (Face) unit face normals averaged unweighted. A vertex whose weights cancel or sum to zero gets (0,0,0).
std::vector<Vec3d> vertex_normals(const PolyMesh& om, NormalWeighting w);

}  // namespace texmap
