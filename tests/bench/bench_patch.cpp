// Bicubic patches: limit evaluations per second (Bfr against Far's PatchTable on the same points), tessellated
// triangles per second, the rate / tolerance table against Far's uniform refinement at the same face count, and the
// --approx-level option's accuracy. Every distance is measured the same way: at 10 points of every output triangle
// (or 9 of every refined quad), the tessellation's point against the limit surface at the same parameter (an upper
// bound of the distance to the surface), the limit evaluated by Bfr at approximation level 6.
// Usage: texmap_bench_patch [--quick]
#include "cli/malloc_tunables.h"
#include "tests/support/far_reference.h"
#include "mapping/patch/subdiv_patches.h"
#include "mapping/patch/tessellate_patches.h"
#include "mesh/mesh_soup.h"
#include "tests/support/patch_distance.h"
#include "tests/support/shapes.h"

#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

using namespace texmap;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// A cage with extraordinary vertices: a cube refined `level` times (Catmull-Clark), so 8 valence-3 vertices among
// regular ones.
Mesh rounded_cube_cage(int level) {
  const UniformRefinement u = far_uniform(shapes::cube(), SubdivOptions{}, level, false);
  MeshSoup s;
  s.file = "cube";
  s.positions = u.points;
  s.face_offsets.assign(u.offs.begin(), u.offs.end());
  s.corner_vertex.assign(u.cv.begin(), u.cv.end());
  Warnings w;
  return build_mesh(std::move(s), w);
}

// Far's refined quads: 9 bilinear points of each (texmap's facets: test::facet_distance, the same points).
double far_distance(const SubdivPatches& ref, const UniformRefinement& u) {
  double worst = 0;
  for (size_t q = 0; q + 1 < u.offs.size(); ++q) {
    const int b = u.offs[q];
    if (u.offs[q + 1] - b != 4) continue;
    for (int i = 0; i <= 2; ++i)
      for (int j = 0; j <= 2; ++j) {
        const double x = i / 2.0, y = j / 2.0;
        const double w[4] = {(1 - x) * (1 - y), x * (1 - y), x * y, (1 - x) * y};
        Vec3d P(0, 0, 0);
        Vec2d st(0, 0);
        for (int k = 0; k < 4; ++k) P += w[k] * u.points[u.cv[b + k]], st += w[k] * u.corner_st[b + k];
        const double xx[2] = {st[0], st[1]};
        LimitSample s;
        ref.evaluate(u.base_face[q], xx, s);
        worst = std::max(worst, (s.P - P).norm());
      }
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const Mesh cage = rounded_cube_cage(quick ? 1 : 2);
  SubdivOptions o6;
  o6.approx_level_smooth = 6;
  // The surface tessellated and the reference are the same (level 6: within the last table's distance of the
  // exact limit), so the distances are the tessellation's own.
  const SubdivPatches ref(cage, o6, false);
  const SubdivPatches& sp = ref;
  std::printf("cage: a cube refined %d times, %zu quads (%zu irregular: at the 8 valence-3 vertices)\n\n", quick ? 1 : 2,
              sp.num_faces(), sp.irregular_faces());

  // ---- Limit evaluations per second, one thread ----
  {
    const size_t n = quick ? 20000 : 2000000;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<std::array<double, 3>> pts(n);
    for (auto& p : pts) p = {std::floor(U(rng) * sp.num_faces()), U(rng), U(rng)};
    const FarPatchEvaluator far(cage, o6);
    std::printf("| evaluator (P, Du, Dv) | evaluations | seconds | M evaluations/s |\n|---|---|---|---|\n");
    double sink = 0;
    double t0 = now();
    for (const auto& p : pts) {
      LimitSample s;
      const double st[2] = {p[1], p[2]};
      sp.evaluate(static_cast<size_t>(p[0]), st, s);
      sink += s.P[0];
    }
    double t1 = now();
    std::printf("| Bfr::Surface (texmap) | %zu | %.3f | %.2f |\n", n, t1 - t0, n / (t1 - t0) / 1e6);
    t0 = now();
    for (const auto& p : pts) {
      LimitSample s;
      far.evaluate(static_cast<int>(p[0]), p[1], p[2], s);
      sink += s.P[0];
    }
    t1 = now();
    std::printf("| Far::PatchTable + PatchMap | %zu | %.3f | %.2f |\n\n", n, t1 - t0, n / (t1 - t0) / 1e6);
    if (sink == 42) std::printf(" ");
  }

  // ---- Rate and tolerance against Far's uniform refinement ----
  std::printf("| method | triangles out (a quad counts 2) | seconds | M triangles/s | largest distance to the limit | texmap: rates+error / points / mesh s |\n|---|---|---|---|---|---|\n");
  const PatchAtlas atlas = layout_atlas(sp.num_faces(), 8192, 2);
  for (int level = 1; level <= (quick ? 2 : 5); ++level) {
    const int rate = 1 << level;
    TessellateOptions to;
    to.rate = rate;
    to.atlas = &atlas;
    to.derivatives = to.frames = false;  // as `texmap patch -o X.obj`
    double t0 = now();
    const PatchTessellation t = tessellate_patches(sp, to, "cube");
    double t1 = now();
    std::printf("| texmap --rate %d | %zu | %.3f | %.2f | %.2e | %.3f / %.3f / %.3f |\n", rate, t.report.faces_out, t1 - t0,
                t.report.faces_out / (t1 - t0) / 1e6, test::facet_distance(ref, t, atlas), t.report.seconds_rates,
                t.report.seconds_points, t.report.seconds_mesh);
    to.quads = true;
    t0 = now();
    const PatchTessellation tq = tessellate_patches(sp, to, "cube");
    t1 = now();
    std::printf("| texmap --rate %d --quads (x2 = triangles' worth) | %zu | %.3f | %.2f | %.2e | %.3f / %.3f / %.3f |\n", rate,
                2 * tq.report.faces_out, t1 - t0, 2 * tq.report.faces_out / (t1 - t0) / 1e6, test::facet_distance(ref, tq, atlas),
                tq.report.seconds_rates, tq.report.seconds_points, tq.report.seconds_mesh);
    t0 = now();
    const UniformRefinement u = far_uniform(cage, SubdivOptions{}, level, false);
    t1 = now();
    const size_t tris = 2 * (u.offs.size() - 1);
    std::printf("| Far uniform level %d (control points) | %zu | %.3f | %.2f | %.2e | |\n", level, tris, t1 - t0, tris / (t1 - t0) / 1e6,
                far_distance(ref, u));
    t0 = now();
    const UniformRefinement ul = far_uniform(cage, SubdivOptions{}, level, true);
    t1 = now();
    std::printf("| Far uniform level %d + limit positions | %zu | %.3f | %.2f | %.2e | |\n", level, tris, t1 - t0, tris / (t1 - t0) / 1e6,
                far_distance(ref, ul));
  }
  for (bool quads : {false, true})
    for (double tol : {1e-2, 3e-3, 1e-3, 3e-4, 1e-4}) {
      if (quick && tol < 1e-3) break;
      TessellateOptions to;
      to.tolerance = tol;
      to.atlas = &atlas;
      to.quads = quads;
      to.derivatives = to.frames = false;
      const double t0 = now();
      const PatchTessellation t = tessellate_patches(sp, to, "cube");
      const double t1 = now();
      size_t tris = 0;  // triangles' worth: a quad counts 2
      for (auto f : t.mesh.om.faces()) tris += t.mesh.om.valence(f) - 2;
      std::printf("| texmap --tolerance %g%s (%d rounds, rates %d..%d) | %zu | %.3f | %.2f | %.2e | %.3f / %.3f / %.3f |\n", tol,
                  quads ? " --quads" : "", t.report.rounds, t.report.min_edge_rate, t.report.max_edge_rate, tris, t1 - t0,
                  tris / (t1 - t0) / 1e6, test::facet_distance(ref, t, atlas),
                  t.report.seconds_rates, t.report.seconds_points, t.report.seconds_mesh);
    }

  // ---- --approx-level: setup time and distance of the surface itself from the level-8 limit ----
  {
    SubdivOptions o8;
    o8.approx_level_smooth = 8;
    const SubdivPatches exact(cage, o8, false);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(0, 1);
    std::printf("\n| --approx-level | setup seconds | largest distance from level 8 (20k random points) |\n|---|---|---|\n");
    for (int lv : {1, 2, 3, 4, 6}) {
      SubdivOptions ol;
      ol.approx_level_smooth = lv;
      const double t0 = now();
      const SubdivPatches s(cage, ol, false);
      const double t1 = now();
      double worst = 0;
      for (int i = 0; i < 20000; ++i) {
        const size_t f = static_cast<size_t>(U(rng) * s.num_faces());
        const double st[2] = {U(rng), U(rng)};
        LimitSample a, b;
        s.evaluate(f, st, a);
        exact.evaluate(f, st, b);
        worst = std::max(worst, (a.P - b.P).norm());
      }
      std::printf("| %d | %.4f | %.2e |\n", lv, t1 - t0, worst);
    }
  }
  return 0;
}
