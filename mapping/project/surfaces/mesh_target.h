// A mesh with UVs as an intermediate surface: its polygons fan-triangulated (the same fan as every other fan in
// texmap: corner 0 with corners k, k+1), the ray engine over them, and its UV charts (islands: faces joined across
// every edge whose two corners' UVs agree on both sides; a seam is an edge where they differ).
#pragma once

#include "mapping/ray/ray_engine.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace texmap {

struct Mesh;

class MeshTarget {
 public:
  // Throws MeshError naming target.source when it has no UVs or no faces.
  static std::shared_ptr<const MeshTarget> build(const Mesh& target);

  const RayEngine& engine() const { return *engine_; }
  const std::string& source() const { return source_; }
  size_t triangle_count() const { return tri_uv_.size(); }  // after fan triangulation
  size_t chart_count() const { return charts_; }
  size_t seam_edges() const { return seam_edges_; }
  double diagonal() const { return engine_->diagonal(); }

  // The UV-continuous neighbourhood of triangle `from`: the triangles reached from it across edges whose corner UVs
  // agree on both sides (never across a seam), each within `reach` of `center`. Breadth-first, bounded by the ball,
  // so its cost is that of the faces near the point, not of the chart.
  void region(int from, const Vec3d& center, double reach, std::vector<int>& out) const;
  // The triangle of `tris` nearest to q (exact distances in double); -1 when tris is empty.
  int nearest_of(const std::vector<int>& tris, const Vec3d& q) const;

  // (u, v) of point q by triangle t's affine map: barycentric interpolation of its corner UVs, in double, on the
  // triangle's plane (q projected onto it), extended beyond the triangle where q lies outside. du, dv: gradients.
  Vec2d uv_at(int t, const Vec3d& q, Vec3d* du = nullptr, Vec3d* dv = nullptr) const;

 private:
  std::unique_ptr<RayEngine> engine_;
  std::vector<std::array<Vec2d, 3>> tri_uv_;
  std::vector<std::array<int, 3>> adjacent_;  // per triangle edge (corners k, k+1): the triangle across it if UVs agree, else -1
  size_t charts_ = 0, seam_edges_ = 0;
  std::string source_;
};

}  // namespace texmap
