// The ray engine: nearest hits of rays and closest points over a triangle mesh, built once and shared by threads.
// Embree 3 does the search in float (its types stay in ray_engine.cpp); every answer is recomputed in double on the
// triangle found: t, the point and the barycentric coordinates are exact to double rounding, whatever the float
// search's error. Coordinates are taken relative to the mesh's bounding-box centre before they become floats, so an
// offset of 1e7 costs no precision.
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <memory>
#include <vector>

namespace texmap {

struct RayHit {
  int triangle = -1;
  double t = 0;          // along the (unit) direction
  Vec3d point{0, 0, 0};  // on the triangle, in double
  double b1 = 0, b2 = 0; // barycentric coordinates of corners 1 and 2 (corner 0: 1 - b1 - b2)
};

struct ClosestHit {
  int triangle = -1;
  Vec3d point{0, 0, 0};
  double distance = 0;
};

class RayEngine {
 public:
  // points in any coordinates; triangles index them. Degenerate triangles are kept (rays skip them; closest-point
  // queries see them as segments or points). groups (optional, one per triangle): filtered closest-point queries.
  RayEngine(std::vector<Vec3d> points, std::vector<std::array<int, 3>> triangles, std::vector<int> groups = {});
  ~RayEngine();
  RayEngine(const RayEngine&) = delete;
  RayEngine& operator=(const RayEngine&) = delete;

  // The nearest hit of o + t d (d need not be unit; t is then in units of |d|) with t in [tmin, tmax].
  bool nearest_hit(const Vec3d& o, const Vec3d& d, double tmin, double tmax, RayHit& hit) const;
  // The closest point of the mesh to p within max_distance; with group >= 0, of that group's triangles only.
  bool closest_point(const Vec3d& p, double max_distance, ClosestHit& hit, int group = -1) const;

  size_t triangle_count() const { return tris_.size(); }
  const std::array<int, 3>& triangle(size_t i) const { return tris_[i]; }
  const Vec3d& point(size_t i) const { return pts_[i]; }
  double diagonal() const { return diagonal_; }
  // Closest point of triangle i to p (exact in double; degenerate triangles as segments).
  Vec3d closest_on_triangle(size_t i, const Vec3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Vec3d> pts_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<int> groups_;
  Vec3d origin_{0, 0, 0};
  double diagonal_ = 0;
  friend struct RayEngineAccess;
};

}  // namespace texmap
