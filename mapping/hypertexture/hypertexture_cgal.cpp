// The one translation unit that includes CGAL (Mesh_3, AABB tree, side-of-mesh, self-intersection test).
#include "hypertexture.h"

#include "mesh/diagnostics.h"
#include "mesh/mesh_stats.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/refine_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace texmap {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SM>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

double bias(double t, double b) { return std::pow(std::clamp(t, 0.0, 1.0), std::log(b) / std::log(0.5)); }
double gain(double t, double g) {
  return t < 0.5 ? 0.5 * bias(2 * t, 1 - g) : 1 - 0.5 * bias(2 - 2 * t, 1 - g);
}

// Signed distance to the base mesh: unsigned distance from the AABB tree, sign from the side-of-mesh test.
struct MeshDistance {
  SM sm;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<SM, K>> side;
  double operator()(const Vec3d& p) const {
    const Point q(p[0], p[1], p[2]);
    const double d = std::sqrt(tree->squared_distance(q));
    return (*side)(q) == CGAL::ON_BOUNDED_SIDE ? -d : d;
  }
};

}  // namespace

double hyper_density(const HyperOptions& opt, const PerlinNoise& n, const Vec3d& p, const std::function<double(const Vec3d&)>& base_sd) {
  const double sd = base_sd(p);
  // Base density: 1 inside, 0 outside, linear across the soft region of width W; noise added inside it only.
  const double t = std::clamp(0.5 - sd / (2 * opt.soft), 0.0, 1.0);
  double d = t;
  if (t > 0 && t < 1 && opt.amplitude != 0) {
    NoiseParams q = opt.noise;
    if (opt.noise_kind == 0) q.octaves = 1;
    // Band-limited at the facet size: detail finer than the mesh can carry is not put in.
    d += opt.amplitude * (opt.noise_kind == 2 ? turbulence(n, p, q, opt.size) : fbm(n, p, q, opt.size));
  }
  d = gain(bias(std::clamp(d, 0.0, 1.0), opt.bias), opt.gain);
  return 0.5 - d;  // negative inside
}

Mesh hypertexture(const HyperOptions& opt, HyperReport& rep) {
  if (!(opt.soft > 0) || !(opt.size > 0) || !(opt.distance > 0) || !(opt.radius > 0))
    throw UsageError("hypertexture: " + field("HyperOptions::soft") + ", " + field("HyperOptions::size") + ", " + field("HyperOptions::distance") + " and " + field("HyperOptions::radius") + " must be positive");
  if (!(opt.bias > 0 && opt.bias < 1) || !(opt.gain > 0 && opt.gain < 1)) throw UsageError(field("HyperOptions::bias") + " and " + field("HyperOptions::gain") + " must be in (0, 1)");
  const PerlinNoise noise(opt.seed);
  // Base shape and its bounds.
  Vec3d lo(-opt.radius), hi(opt.radius);
  MeshDistance md;
  if (opt.base == HyperBase::Mesh) {
    if (!opt.mesh) throw UsageError("hypertexture: no base mesh");
    std::vector<SM::Vertex_index> vi;
    lo = Vec3d(std::numeric_limits<double>::infinity()), hi = -lo;
    for (auto v : opt.mesh->om.vertices()) {
      const Vec3d p = opt.mesh->om.point(v);
      vi.push_back(md.sm.add_vertex(Point(p[0], p[1], p[2])));
      lo.minimize(p), hi.maximize(p);
    }
    for (auto f : opt.mesh->om.faces()) {
      std::vector<SM::Vertex_index> fv;
      for (auto v : opt.mesh->om.fv_range(f)) fv.push_back(vi[v.idx()]);
      for (size_t k = 1; k + 1 < fv.size(); ++k) md.sm.add_face(fv[0], fv[k], fv[k + 1]);
    }
    if (!CGAL::is_closed(md.sm)) throw MeshError(opt.mesh->source, "the base mesh must be closed");
    md.tree = std::make_unique<Tree>(faces(md.sm).first, faces(md.sm).second, md.sm);
    md.tree->accelerate_distance_queries();
    md.side = std::make_unique<CGAL::Side_of_triangle_mesh<SM, K>>(*md.tree);
  }
  const std::function<double(const Vec3d&)> base_sd = [&opt, &md](const Vec3d& p) -> double {
    const HyperOptions& o = opt;
    switch (o.base) {
      case HyperBase::Sphere: return p.norm() - o.radius;
      case HyperBase::Box: {
        const Vec3d q(std::abs(p[0]) - o.radius, std::abs(p[1]) - o.radius, std::abs(p[2]) - o.radius);
        const Vec3d m(std::max(q[0], 0.0), std::max(q[1], 0.0), std::max(q[2], 0.0));
        return m.norm() + std::min(std::max({q[0], q[1], q[2]}), 0.0);
      }
      case HyperBase::Mesh: return md(p);
    }
    return 0;
  };
  const Vec3d centre = 0.5 * (lo + hi);
  const double reach = 0.5 * (hi - lo).norm() + opt.soft + std::abs(opt.amplitude) * opt.soft + 2 * opt.size;
  auto f = [&](const Point& p) { return hyper_density(opt, noise, Vec3d(p.x(), p.y(), p.z()), base_sd); };
  Domain domain = Domain::create_implicit_mesh_domain(
      f, K::Sphere_3(Point(centre[0], centre[1], centre[2]), reach * reach), CGAL::parameters::relative_error_bound = 1e-6);
  Criteria criteria(CGAL::parameters::facet_angle = 25, CGAL::parameters::facet_size = opt.size,
                    CGAL::parameters::facet_distance = opt.distance);

  // Seeds on every component: the surface crossings of grid edges (both meshers otherwise shoot rays from one centre
  // and can miss separate pieces).
  C3t3 c3t3;
  Tr& tr = c3t3.triangulation();
  auto cwp = tr.geom_traits().construct_weighted_point_3_object();
  auto intersect = domain.construct_intersection_object();
  const int G = 24;
  const double step = 2 * reach / G;
  std::vector<std::pair<Point, double>> samples;
  auto at = [&](int i, int j, int k) { return Point(centre[0] - reach + i * step, centre[1] - reach + j * step, centre[2] - reach + k * step); };
  for (int i = 0; i < G; ++i)
    for (int j = 0; j <= G; ++j)
      for (int k = 0; k <= G; ++k)
        for (int axis = 0; axis < 3; ++axis) {
          const Point a = axis == 0 ? at(i, j, k) : axis == 1 ? at(j, i, k) : at(j, k, i);
          const Point b = axis == 0 ? at(i + 1, j, k) : axis == 1 ? at(j, i + 1, k) : at(j, k, i + 1);
          if ((f(a) < 0) == (f(b) < 0)) continue;
          const auto x = intersect(K::Segment_3(a, b));
          if (std::get<2>(x) == 0) continue;
          auto v = tr.insert(cwp(std::get<0>(x)));
          if (v == Tr::Vertex_handle()) continue;
          c3t3.set_dimension(v, 2);
          c3t3.set_index(v, std::get<1>(x));
          ++rep.seeds;
        }
  if (tr.dimension() != 3) CGAL::Mesh_3::internal::init_c3t3(c3t3, domain, criteria, 20);
  // manifold(): detail finer than the size criterion otherwise leaves non-manifold or self-intersecting facets.
  CGAL::refine_mesh_3(c3t3, domain, criteria, CGAL::parameters::no_perturb(), CGAL::parameters::no_exude(),
                      CGAL::parameters::manifold());
  SM out;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, out);
  rep.closed = CGAL::is_closed(out);
  rep.self_intersecting = CGAL::Polygon_mesh_processing::does_self_intersect(out);
  Mesh m;
  std::vector<OpenMesh::VertexHandle> vh(out.number_of_vertices());
  for (auto v : out.vertices()) {
    const Point& p = out.point(v);
    vh[v.idx()] = m.om.add_vertex(Vec3d(p.x(), p.y(), p.z()));
  }
  for (auto fc : out.faces()) {
    std::vector<OpenMesh::VertexHandle> fv;
    for (auto v : CGAL::vertices_around_face(out.halfedge(fc), out)) fv.push_back(vh[v.idx()]);
    m.om.add_face(fv);
  }
  rep.vertices = m.om.n_vertices();
  rep.faces = m.om.n_faces();
  rep.components = compute_stats(m).components;
  return m;
}

}  // namespace texmap
