// The ray engine (Embree, refined in double) against CGAL's AABB_tree: the same queries give the same point (within
// 1e-9 of the diagonal) on the same triangle (or, at a tie on an edge or vertex, on a triangle the point lies on).
#include "mapping/ray/ray_engine.h"
#include "tests/support/cgal_reference.h"
#include "tests/support/shapes.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

struct Soup {
  std::vector<Vec3d> pts;
  std::vector<std::array<int, 3>> tris;
};

// A mesh's triangles (fans), moved by `offset` and scaled by `scale`, with noise of `noise` (relative) on positions.
Soup soup_of(const Mesh& m, double scale = 1, Vec3d offset = Vec3d(0, 0, 0), double noise = 0, unsigned seed = 1) {
  Soup s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (auto v : m.om.vertices()) {
    const Vec3d p = m.om.point(v);
    s.pts.push_back(offset + scale * (p + noise * Vec3d(U(rng), U(rng), U(rng))));
  }
  for (auto f : m.om.faces()) {
    std::vector<int> vs;
    for (auto v : m.om.fv_range(f)) vs.push_back(v.idx());
    for (size_t k = 1; k + 1 < vs.size(); ++k) s.tris.push_back({vs[0], vs[k], vs[k + 1]});
  }
  return s;
}

// Every triangle intersected in double (Moller-Trumbore with edges included to 1e-12): the nearest t >= 0, or -1.
// The reference for rays built to pass exactly through vertices and along edges, where CGAL's AABB_tree's
// first_intersection was measured to skip the hit on a folded mesh (the far side of a sphere for a ray through a
// vertex where noise exceeded the pole triangles).
double brute_force_t(const Soup& s, const Vec3d& o, const Vec3d& d) {
  double best = -1;
  for (const auto& t : s.tris) {
    const Vec3d a = s.pts[t[0]], e1 = s.pts[t[1]] - a, e2 = s.pts[t[2]] - a;
    const Vec3d pv = cross(d, e2);
    const double det = dot(e1, pv);
    if (!(std::abs(det) > 1e-14 * cross(e1, e2).norm())) continue;
    const Vec3d tv = o - a, qv = cross(tv, e1);
    const double u = dot(tv, pv) / det, v = dot(d, qv) / det, tt = dot(e2, qv) / det;
    if (u >= -1e-12 && v >= -1e-12 && u + v <= 1 + 1e-12 && tt >= 0 && (best < 0 || tt < best)) best = tt;
  }
  return best;
}

double point_triangle_distance(const RayEngine& e, int tri, const Vec3d& p) { return (e.closest_on_triangle(tri, p) - p).norm(); }

// Compares n random rays and closest points; returns the worst point difference over the diagonal.
double compare(const Soup& s, int n, unsigned seed, bool grazing_and_vertices) {
  const RayEngine e(s.pts, s.tris);
  const test::CgalReference ref(s.pts, s.tris);
  const double diag = e.diagonal();
  Vec3d lo(1e300), hi(-1e300);
  for (const auto& p : s.pts) lo.minimize(p), hi.maximize(p);
  const Vec3d mid = 0.5 * (lo + hi);
  // 1e-9 of the diagonal, or the coordinates' own rounding where that is coarser (1e7 from the origin, one ulp is
  // 2e-9 of a unit mesh): no method resolves points more finely than the numbers they are made of.
  double mag = 0;
  for (int k = 0; k < 3; ++k) mag = std::max({mag, std::abs(lo[k]), std::abs(hi[k])});
  const double tol = std::max(1e-9 * diag, 8 * std::numeric_limits<double>::epsilon() * mag);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst = 0;
  int hits = 0, agreed_misses = 0, cgal_skipped = 0, ties = 0;
  // Rays built through vertices and edges: against the brute force (CGAL's disagreements counted, printed).
  auto check_built_ray = [&](const Vec3d& o, const Vec3d& d) {
    RayHit h;
    const bool a = e.nearest_hit(o, d, 0, std::numeric_limits<double>::infinity(), h);
    const double tb = brute_force_t(s, o, d);
    if (tb < 0) return;  // in the plane of every triangle it touches: a grazing ray the brute force cannot see
    ASSERT_TRUE(a) << "missed a ray the brute force hits at t " << tb;
    EXPECT_NEAR(h.t, tb, tol) << "ray " << o << " dir " << d;
    Vec3d cp;
    int ct;
    if (!ref.first_hit(o, d, cp, ct) || std::abs(dot(cp - o, d) - tb) > tol) ++cgal_skipped;
  };
  auto check_ray = [&](const Vec3d& o, const Vec3d& d) {
    RayHit h;
    Vec3d cp;
    int ct = -1;
    const bool a = e.nearest_hit(o, d, 0, std::numeric_limits<double>::infinity(), h);
    const bool b = ref.first_hit(o, d, cp, ct);
    if (!a && !b) {
      ++agreed_misses;
      return;
    }
    // Only one of them hit: the brute force in double decides, and Embree must agree with it (a ray that only
    // touches an edge may be seen by one method and not the other).
    if (a != b) {
      const double tb = brute_force_t(s, o, d);
      if (a) EXPECT_NEAR(h.t, tb, tol) << "Embree hit a ray the brute force misses";
      else EXPECT_LT(tb, 0) << "Embree missed a ray the brute force hits at t " << tb;
      return;
    }
    ++hits;
    const double d_pt = (h.point - cp).norm() / diag;
    worst = std::max(worst, d_pt);
    EXPECT_LT(d_pt * diag, tol) << "ray " << o << " dir " << d;
    if (h.triangle != ct) {
      EXPECT_LT(point_triangle_distance(e, ct, h.point), tol) << "different triangles, and the point is not on CGAL's";
    }
    // The point is on the line: t along the unit direction.
    EXPECT_LT((o + h.t * d - h.point).norm(), tol);
  };
  for (int i = 0; i < n; ++i) {
    const Vec3d o = mid + 0.8 * (hi - lo).norm() * Vec3d(U(rng), U(rng), U(rng));
    Vec3d d(U(rng), U(rng), U(rng));
    if (i % 2) d = (mid + 0.3 * (hi - lo).norm() * Vec3d(U(rng), U(rng), U(rng))) - o;  // toward the mesh
    check_ray(o, d.normalized());
    // Closest points.
    ClosestHit c;
    if (!e.closest_point(o, std::numeric_limits<double>::infinity(), c)) { ADD_FAILURE() << "no closest point"; continue; }
    Vec3d cp;
    int ct;
    ref.closest(o, cp, ct);
    EXPECT_NEAR(c.distance, (cp - o).norm(), std::max(1e-12 * diag, tol));
    // Two different points at the same distance (a query near a torus's axis sees a whole circle of nearest points
    // within rounding) is a tie, not a disagreement: counted, and must stay rare.
    const double d_pt = (c.point - cp).norm() / diag;
    if (d_pt * diag > tol && std::abs(c.distance - (cp - o).norm()) <= tol) {
      ++ties;
      continue;
    }
    worst = std::max(worst, d_pt);
    EXPECT_LT(d_pt * diag, tol) << "closest point of " << o;
  }
  if (grazing_and_vertices) {
    for (size_t i = 0; i < s.tris.size() && i < 400; ++i) {
      const auto& t = s.tris[i];
      const Vec3d a = s.pts[t[0]], b = s.pts[t[1]];
      const Vec3d out = mid + 2 * ((a - mid).norm() > 0 ? (a - mid) : Vec3d(1, 0, 0));
      check_built_ray(out, (a - out).normalized());                  // through a vertex
      check_built_ray(out, (0.5 * (a + b) - out).normalized());      // through an edge's midpoint
      // Grazing: tangent to the sphere through the vertex, moved inwards by 1e-6 of the radius, so the ray enters
      // the mesh at a shallow angle near the silhouette.
      const Vec3d radial = (a - mid).normalized();
      Vec3d side = cross(radial, Vec3d(0.3, 0.5, 0.8));
      if (!(side.norm() > 1e-3)) side = cross(radial, Vec3d(1, 0, 0));
      side.normalize();
      const Vec3d touch = a - 1e-6 * (a - mid).norm() * radial;
      check_built_ray(touch - 2 * side, side);
      check_ray(touch - 2 * side, side);
    }
    std::printf("built rays through vertices and edges: CGAL's first_intersection disagreed with the brute force on %d\n", cgal_skipped);
  }
  EXPECT_GT(hits, n / 4);
  EXPECT_LE(ties, n / 100) << "closest points tied more often than queries near an axis explain";
  (void)agreed_misses;
  return worst;
}

TEST(RayEngine, AgreesWithCgalOnSpheres1kTo100k) {
  // Noise of a tenth of the smallest triangle's width near the poles: rough, but not folded. (On a folded mesh, a
  // ray built to pass exactly through a vertex may slip past it in float and hit a later layer: measured on a
  // sphere with noise larger than its pole triangles; the engine's double pass only sees triangles the float rays
  // touch.)
  for (int seg : {24, 220}) {
    const double noise = 0.1 * 2 * M_PI * std::sin(2 * M_PI / seg) / seg;
    const Soup s = soup_of(shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0, 0, 0), true), 1, Vec3d(0.3, -0.2, 0.1), noise, seg);
    const double worst = compare(s, 2000, 7u + seg, true);
    std::printf("%zu triangles: worst point difference %.2g of the diagonal\n", s.tris.size(), worst);
  }
}

TEST(RayEngine, AgreesWithCgalFarFromTheOriginAndAtExtremeScales) {
  const Mesh m = shapes::torus(40, 20);
  for (const auto& [scale, offset] : std::vector<std::pair<double, Vec3d>>{{1.0, Vec3d(1e7, -2e7, 3e7)}, {1e-6, Vec3d(0, 0, 0)}, {1e6, Vec3d(0, 0, 0)}}) {
    const Soup s = soup_of(m, scale, offset);
    compare(s, 500, 3u, false);
  }
}

TEST(RayEngine, DegenerateTrianglesAreSkippedByRaysAndSeenAsSegmentsByClosestPoints) {
  Soup s = soup_of(shapes::uv_sphere(16, 8, 1.0, Vec3d(0, 0, 0), true));
  // Collapse: a triangle with two equal corners and one with three collinear ones, over existing edges.
  const auto t0 = s.tris[10];
  s.tris.push_back({t0[0], t0[1], t0[1]});
  s.pts.push_back(0.5 * (s.pts[t0[0]] + s.pts[t0[1]]));
  s.tris.push_back({t0[0], static_cast<int>(s.pts.size()) - 1, t0[1]});
  const RayEngine e(s.pts, s.tris);
  compare(s, 300, 11u, true);
  // A closest-point query right at the collapsed edge's midpoint lands on it at distance zero.
  ClosestHit c;
  ASSERT_TRUE(e.closest_point(s.pts.back(), 1, c));
  EXPECT_LT(c.distance, 1e-15);
  // Filtered queries: only the group asked for.
  std::vector<int> groups(s.tris.size(), 0);
  for (size_t i = 0; i < groups.size(); i += 2) groups[i] = 1;
  const RayEngine g(s.pts, s.tris, groups);
  for (int i = 0; i < 50; ++i) {
    const Vec3d p(std::cos(i), std::sin(i), 0.1 * i - 2);
    ClosestHit a;
    ASSERT_TRUE(g.closest_point(p, 1e9, a, 1));
    EXPECT_EQ(groups[a.triangle], 1);
    double best = 1e300;
    for (size_t t = 0; t < s.tris.size(); t += 2) best = std::min(best, point_triangle_distance(g, static_cast<int>(t), p));
    EXPECT_NEAR(a.distance, best, 1e-12);
  }
  // Reach: nothing within a short distance of a far point.
  EXPECT_FALSE(e.closest_point(Vec3d(10, 0, 0), 1.0, c));
  RayHit h;
  EXPECT_FALSE(e.nearest_hit(Vec3d(10, 0, 0), Vec3d(-1, 0, 0), 0, 5.0, h));
  EXPECT_TRUE(e.nearest_hit(Vec3d(10, 0, 0), Vec3d(-1, 0, 0), 0, 9.5, h));
  EXPECT_NEAR(h.t, 9, 0.01);
}

}  // namespace
}  // namespace texmap
