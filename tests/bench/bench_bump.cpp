// Bump benchmark: vertices per second for per-vertex bump normals and texels per second for a 2048 x 2048 normal
// map, on a sphere of about 100 000 triangles with sphere UVs and a 2048 x 1024 noise height map, per filter.
// Usage: texmap_bench_bump [--triangles N] [--size N]
#include "cli/malloc_tunables.h"
#include "mapping/bump/normal_map.h"
#include "mapping/project/project_mesh.h"
#include "tests/support/shapes.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

using namespace texmap;

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);
  long triangles = 100000;
  int size = 2048;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--triangles")) triangles = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--size")) size = std::atoi(argv[i + 1]);
  }
  const int seg = std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles)))));
  Mesh base = shapes::uv_sphere(seg, seg / 2 + 1, 1.0, Vec3d(0, 0, 0), true);
  ProjectOptions po;
  po.onto = "sphere";
  project_mesh(base, po);
  Image h;
  h.width = 2048, h.height = 1024, h.channels = 1;
  h.texels.resize(2048 * 1024);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(0, 1);
  for (float& t : h.texels) t = U(rng);
  const Texture map(h, {Wrap::Periodic, Wrap::Clamp});
  map.pyramid();
  map.sat();
  std::printf("mesh: %zu vertices, %zu triangles; normal map %d x %d\n\n", base.om.n_vertices(), base.om.n_faces(), size, size);
  std::printf("| filter | bump normals: s | Mvertices/s | normal map: s | Mtexels/s |\n|---|---|---|---|---|\n");
  for (Filter f : {Filter::Bilinear, Filter::Trilinear, Filter::SAT, Filter::EWA}) {
    BumpOptions o;
    o.scale = 0.01;
    o.filter = f;
    Mesh m = base;
    auto t0 = std::chrono::steady_clock::now();
    bump_normals(m, map, o);
    auto t1 = std::chrono::steady_clock::now();
    NormalMapOptions no;
    no.size = size;
    NormalMapReport nr;
    bake_normal_map(base, map, o, no, nr);
    auto t2 = std::chrono::steady_clock::now();
    const double a = std::chrono::duration<double>(t1 - t0).count(), b = std::chrono::duration<double>(t2 - t1).count();
    std::printf("| %s | %.3f | %.2f | %.3f | %.2f |\n", to_string(f), a, base.om.n_vertices() / a / 1e6, b,
                static_cast<double>(size) * size / b / 1e6);
  }
  return 0;
}
