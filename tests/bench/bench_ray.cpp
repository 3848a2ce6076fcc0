// The ray engine against CGAL's AABB_tree, side by side in one run: build time, rays per second (nearest hit) and
// closest points per second on a noisy sphere of about N triangles with Q queries of each kind, one thread and all
// cores (oneTBB), and how far the two disagree (largest point difference over the diagonal; ties excluded).
// Usage: texmap_bench_ray [--triangles N] [--queries Q]     (defaults 1000000 and 2000000)
#include "mapping/ray/ray_engine.h"
#include "tests/support/cgal_reference.h"
#include "tests/support/shapes.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

using namespace texmap;

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

int main(int argc, char** argv) {
  size_t tri = 1000000, nq = 2000000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--triangles")) tri = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--queries")) nq = std::stoul(argv[++i]);
  }
  const int seg = std::max(8, static_cast<int>(std::sqrt(static_cast<double>(tri))));
  const Mesh m = shapes::uv_sphere(seg, seg / 2, 1.0, Vec3d(0.1, -0.2, 0.3), true);
  std::vector<Vec3d> pts;
  std::vector<std::array<int, 3>> tris;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  const double noise = 0.1 * 2 * M_PI / seg * std::sin(2 * M_PI / seg);
  for (auto v : m.om.vertices()) pts.push_back(m.om.point(v) + noise * Vec3d(U(rng), U(rng), U(rng)));
  for (auto f : m.om.faces()) {
    std::vector<int> vs;
    for (auto v : m.om.fv_range(f)) vs.push_back(v.idx());
    for (size_t k = 1; k + 1 < vs.size(); ++k) tris.push_back({vs[0], vs[k], vs[k + 1]});
  }
  // Queries: rays from inside in random directions (every one hits), closest points within 5% of the surface.
  std::vector<Vec3d> ro(nq), rd(nq), cp(nq);
  for (size_t i = 0; i < nq; ++i) {
    Vec3d d;
    do d = Vec3d(U(rng), U(rng), U(rng));
    while (d.sqrnorm() > 1 || d.sqrnorm() < 1e-6);
    ro[i] = Vec3d(0.1, -0.2, 0.3) + 0.6 * Vec3d(U(rng), U(rng), U(rng)) / std::sqrt(3.0);
    rd[i] = d.normalized();
    cp[i] = Vec3d(0.1, -0.2, 0.3) + (1 + 0.05 * U(rng)) * rd[i];  // near the surface, as a scan's vertices near a cage
  }
  double t0 = now();
  const RayEngine e(pts, tris);
  const double build_e = now() - t0;
  t0 = now();
  const test::CgalReference c(pts, tris);
  const double build_c = now() - t0;
  std::printf("target: %zu triangles (noisy sphere), %zu rays and %zu closest points; build Embree %.3f s, CGAL %.3f s\n\n",
              tris.size(), nq, nq, build_e, build_c);
  std::vector<Vec3d> he(nq), hc(nq), ce(nq), cc(nq);
  std::vector<double> de(nq), dc(nq);
  const int cores = tbb::info::default_concurrency();
  std::printf("| engine | threads | rays/s (M) | closest points/s (M) |\n|---|---|---|---|\n");
  double ratio_ray[2] = {0, 0}, ratio_cp[2] = {0, 0};
  for (int threads : {1, cores}) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
    double rate[2][2];
    for (int engine = 0; engine < 2; ++engine) {
      t0 = now();
      tbb::parallel_for(tbb::blocked_range<size_t>(0, nq, 1024), [&](const auto& r) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
          if (engine == 0) {
            RayHit h;
            he[i] = e.nearest_hit(ro[i], rd[i], 0, 1e30, h) ? h.point : Vec3d(1e300, 0, 0);
          } else {
            int t;
            if (!c.first_hit(ro[i], rd[i], hc[i], t)) hc[i] = Vec3d(1e300, 0, 0);
          }
        }
      });
      const double tr = now() - t0;
      t0 = now();
      tbb::parallel_for(tbb::blocked_range<size_t>(0, nq, 1024), [&](const auto& r) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
          if (engine == 0) {
            ClosestHit h;
            e.closest_point(cp[i], 1e30, h);
            ce[i] = h.point, de[i] = h.distance;
          } else {
            int t;
            c.closest(cp[i], cc[i], t);
            dc[i] = (cc[i] - cp[i]).norm();
          }
        }
      });
      const double tc = now() - t0;
      rate[engine][0] = nq / tr, rate[engine][1] = nq / tc;
      std::printf("| %s | %d | %.2f | %.2f |\n", engine == 0 ? "Embree (texmap, double refined)" : "CGAL AABB_tree", threads,
                  rate[engine][0] / 1e6, rate[engine][1] / 1e6);
    }
    ratio_ray[threads == 1 ? 0 : 1] = rate[0][0] / rate[1][0];
    ratio_cp[threads == 1 ? 0 : 1] = rate[0][1] / rate[1][1];
  }
  std::printf("\nEmbree / CGAL: rays %.1fx (1 thread), %.1fx (%d threads); closest points %.1fx, %.1fx\n", ratio_ray[0], ratio_ray[1],
              cores, ratio_cp[0], ratio_cp[1]);
  const double diag = e.diagonal();
  double worst_ray = 0, worst_cp = 0;
  size_t missed = 0, ties = 0;
  for (size_t i = 0; i < nq; ++i) {
    if (he[i][0] == 1e300 || hc[i][0] == 1e300) {
      missed += he[i][0] != hc[i][0];
    } else {
      worst_ray = std::max(worst_ray, (he[i] - hc[i]).norm() / diag);
    }
    const double d = (ce[i] - cc[i]).norm() / diag;
    if (d > 1e-9 && std::abs(de[i] - dc[i]) <= 1e-12 * diag) ++ties;
    else worst_cp = std::max(worst_cp, d);
  }
  std::printf("agreement: rays %.2g of the diagonal (%zu hit by one only), closest points %.2g (%zu ties at equal distance)\n",
              worst_ray, missed, worst_cp, ties);
  return worst_ray < 1e-9 && worst_cp < 1e-9 && missed == 0 ? 0 : 1;
}
