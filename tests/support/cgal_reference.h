// CGAL's AABB_tree over the same triangles as the ray engine: the tests' and benchmarks' independent reference for
// nearest hits and closest points (CGAL types stay in cgal_reference.cpp).
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <memory>
#include <vector>

namespace texmap::test {

class CgalReference {
 public:
  // Degenerate triangles (zero area) are left out of the tree: CGAL's triangle predicates require non-degenerate ones.
  CgalReference(const std::vector<Vec3d>& points, const std::vector<std::array<int, 3>>& triangles);
  ~CgalReference();
  // The first intersection of the ray o + t d (t >= 0): its point and triangle; false on a miss.
  bool first_hit(const Vec3d& o, const Vec3d& d, Vec3d& point, int& triangle) const;
  void closest(const Vec3d& p, Vec3d& point, int& triangle) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace texmap::test
