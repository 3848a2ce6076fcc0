#include "cgal_reference.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace texmap::test {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
K::Point_3 pt(const Vec3d& p) { return K::Point_3(p[0], p[1], p[2]); }
}  // namespace

struct CgalReference::Impl {
  Triangles tris;
  std::vector<int> index;  // tree triangle -> input triangle
  Tree tree;
};

CgalReference::CgalReference(const std::vector<Vec3d>& points, const std::vector<std::array<int, 3>>& triangles)
    : impl_(std::make_unique<Impl>()) {
  for (size_t i = 0; i < triangles.size(); ++i) {
    const K::Triangle_3 t(pt(points[triangles[i][0]]), pt(points[triangles[i][1]]), pt(points[triangles[i][2]]));
    if (t.is_degenerate()) continue;
    impl_->tris.push_back(t);
    impl_->index.push_back(static_cast<int>(i));
  }
  impl_->tree.insert(impl_->tris.begin(), impl_->tris.end());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
  // The distance-query search tree is built lazily by the first query: build it here, so queries from many
  // threads only read.
  if (!impl_->tris.empty()) impl_->tree.closest_point(impl_->tris.front().vertex(0));
}

CgalReference::~CgalReference() = default;

bool CgalReference::first_hit(const Vec3d& o, const Vec3d& d, Vec3d& point, int& triangle) const {
  const K::Ray_3 ray(pt(o), K::Vector_3(d[0], d[1], d[2]));
  const auto hit = impl_->tree.first_intersection(ray);
  if (!hit) return false;
  triangle = impl_->index[static_cast<size_t>(hit->second - impl_->tris.begin())];
  if (const K::Point_3* p = boost::get<K::Point_3>(&hit->first)) {
    point = Vec3d(p->x(), p->y(), p->z());
  } else if (const K::Segment_3* s = boost::get<K::Segment_3>(&hit->first)) {
    // A ray in the triangle's plane: its first point along the ray.
    const K::Point_3 a = s->source(), b = s->target();
    const Vec3d pa(a.x(), a.y(), a.z()), pb(b.x(), b.y(), b.z());
    point = dot(pa - o, d) <= dot(pb - o, d) ? pa : pb;
  } else {
    return false;
  }
  return true;
}

void CgalReference::closest(const Vec3d& p, Vec3d& point, int& triangle) const {
  const auto r = impl_->tree.closest_point_and_primitive(pt(p));
  point = Vec3d(r.first.x(), r.first.y(), r.first.z());
  triangle = impl_->index[static_cast<size_t>(r.second - impl_->tris.begin())];
}

}  // namespace texmap::test
