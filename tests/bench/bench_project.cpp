// Projection benchmark: corners per second for every surface x O-mapping on a generated mesh of about N triangles
// (default 2 million), on one thread and on all cores (oneTBB); and the --max-uv-error table (E, faces added, time,
// largest remaining error as reported, and an independent dense-sampling check).
// Usage: texmap_bench_project [--triangles N] [--csv PREFIX]   (writes PREFIX_speed.csv and PREFIX_refine.csv)
#include "mapping/project/project_mesh.h"
#include "tests/support/map_point.h"
#include "cli/malloc_tunables.h"
#include "tests/support/shapes.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

using namespace texmap;

namespace {

double seconds_of(const std::function<void()>& fn, int repeat) {
  double best = 1e300;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// Largest |linear - exact| over random points of every triangle (u not measured on triangles at a pole).
double dense_error(const Mesh& m, const ProjectReport& r) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  double worst = 0;
  for (auto f : m.om.faces()) {
    OpenMesh::HalfedgeHandle hs[3];
    int n = 0;
    for (auto h : m.om.fh_range(f)) {
      if (n < 3) hs[n] = h;
      ++n;
    }
    if (n != 3) continue;
    bool pole = false;
    for (auto h : hs) {
      const Vec3d q = m.om.point(m.om.to_vertex_handle(h));
      pole |= std::hypot(q[0], q[1]) == 0;
    }
    for (int s = 0; s < 16; ++s) {
      double a = U(rng), b = U(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const double w[3] = {a, b, 1 - a - b};
      Vec3d p(0, 0, 0);
      Vec2d lin(0, 0);
      for (int i = 0; i < 3; ++i) p += w[i] * m.om.point(m.om.to_vertex_handle(hs[i])), lin += w[i] * m.om.texcoord2D(hs[i]);
      SurfaceUV ex;
      if (!map_point(r.surface, Via::Surface, p, Vec3d(0, 0, 1), r.centroid, 0, ex)) continue;
      double du = ex.u - lin[0];
      du -= std::nearbyint(du);
      worst = std::max({worst, pole ? 0.0 : std::abs(du), std::abs(ex.v - lin[1])});
    }
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);  // as the texmap CLI does
  long triangles = 2000000;
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--triangles")) triangles = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--csv")) csv = argv[i + 1];
  }
  const int seg = std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles)))));
  const Mesh base = shapes::uv_sphere(seg, seg / 2 + 1, 1.0, Vec3d(0, 0, 0), true);
  size_t corners = 0;
  for (auto f : base.om.faces()) corners += base.om.valence(f);
  const int cores = tbb::info::default_concurrency();
  std::printf("mesh: %zu vertices, %zu triangles, %zu corners; %d cores\n\n", base.om.n_vertices(), base.om.n_faces(), corners, cores);
  std::printf("| surface | via | 1 thread: s | Mcorners/s | %d threads: s | Mcorners/s | speed-up |\n|---|---|---|---|---|---|---|\n", cores);
  FILE* out = csv.empty() ? nullptr : std::fopen((csv + "_speed.csv").c_str(), "w");
  if (out) std::fprintf(out, "surface,via,seconds_1,mcorners_1,seconds_n,mcorners_n,threads\n");
  const int repeat = triangles > 500000 ? 2 : 3;
  for (std::string k : {"plane", "cylinder", "sphere", "box", "torus"})
    for (Via via : {Via::Normal, Via::Centroid, Via::Surface}) {
      ProjectOptions o;
      o.onto = k;
      o.via = via;
      double t[2];
      for (int pass = 0; pass < 2; ++pass) {
        tbb::global_control gc(tbb::global_control::max_allowed_parallelism, pass == 0 ? 1 : cores);
        t[pass] = seconds_of([&] {
          Mesh m = base;
          project_mesh(m, o);
        }, repeat);
      }
      // The copy of the mesh is part of each timing; measure it alone and take it out.
      const double copy = seconds_of([&] { Mesh m = base; }, repeat);
      for (double& x : t) x = std::max(1e-9, x - copy);
      std::printf("| %s | %s | %.3f | %.1f | %.3f | %.1f | %.2f |\n", k.c_str(), to_string(via), t[0], corners / t[0] / 1e6, t[1],
                  corners / t[1] / 1e6, t[0] / t[1]);
      if (out)
        std::fprintf(out, "%s,%s,%.5f,%.3f,%.5f,%.3f,%d\n", k.c_str(), to_string(via), t[0], corners / t[0] / 1e6, t[1],
                     corners / t[1] / 1e6, cores);
    }
  if (out) std::fclose(out);

  // --max-uv-error on a coarse sphere, central projection.
  std::printf("\n--max-uv-error, sphere --via surface on a 12 x 6 lat-long sphere (%zu triangles):\n\n", shapes::uv_sphere(12, 6, 1, Vec3d(0, 0, 0), true).om.n_faces());
  std::printf("| E | faces after | faces added | rounds | seconds | largest remaining (reported) | dense check |\n|---|---|---|---|---|---|---|\n");
  FILE* rout = csv.empty() ? nullptr : std::fopen((csv + "_refine.csv").c_str(), "w");
  if (rout) std::fprintf(rout, "max_uv_error,faces_after,faces_added,rounds,seconds,reported,dense\n");
  for (double E : {0.0, 0.02, 0.01, 0.005, 0.002, 0.001, 0.0005}) {
    const Mesh coarse = shapes::uv_sphere(12, 6, 1.0, Vec3d(0, 0, 0), true);
    ProjectOptions o;
    o.onto = "sphere";
    o.via = Via::Surface;
    o.max_uv_error = E;
    Mesh m;
    ProjectReport r;
    const double s = seconds_of([&] {
      m = coarse;
      r = project_mesh(m, o);
    }, 1);
    const double dense = dense_error(m, r);
    std::printf("| %g | %zu | %zu | %d | %.4f | %.5f | %.5f |\n", E, r.faces_after, r.faces_after - r.faces_before, r.refine_rounds,
                s, E > 0 ? r.max_uv_error : NAN, dense);
    if (rout) std::fprintf(rout, "%g,%zu,%zu,%d,%.5f,%.6f,%.6f\n", E, r.faces_after, r.faces_after - r.faces_before, r.refine_rounds, s, r.max_uv_error, dense);
  }
  if (rout) std::fclose(rout);
  return 0;
}
