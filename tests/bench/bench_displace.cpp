// Displacement against an exact reference: cases whose displaced surface is known in closed form, adaptive
// (--tolerance) against uniform subdivision (--uniform, the Blender "simple subdivision + Displace" baseline).
// Prints faces out, time, peak memory and the measured largest and RMS distance to the exact surface (dense random
// sampling of every output triangle; the vertical distance, an upper bound of the true distance).
// A sphere is not among the cases: new points lie on the input's facets, so against the displaced *sphere* the
// input's own faceting (0.04 for a 16 x 8 sphere) would dominate every row.
// Usage: texmap_bench_displace [--quick]
#include "cli/malloc_tunables.h"
#include "mapping/displace/displace.h"
#include "tests/support/child_process.h"
#include "tests/support/shapes.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>

using namespace texmap;

namespace {

struct Result {
  size_t faces = 0;
  double seconds = 0, max_err = 0, rms_err = 0;
  long peak_kb = 0;
  int ok = 0;
};

double bump_h(double x, double y) {
  auto w = [](double d) { return d - std::nearbyint(d); };
  const double dx = w(x - 0.5), dy = w(y - 0.5);
  return std::exp(-(dx * dx + dy * dy) / (2 * 0.08 * 0.08));
}
double plane_h(double x, double y) { return bump_h(x, y) + 0.2 * std::sin(2 * M_PI * 3 * x); }
Texture make_map(int w, int h, const std::function<double(double, double)>& f, WrapMode wrap) {
  Image img;
  img.width = w, img.height = h, img.channels = 1;
  img.texels.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y, 0) = static_cast<float>(f((x + 0.5) / w, (y + 0.5) / h));
  return Texture(img, wrap);
}

Result run_case(int which, double tol, int level) {
  auto height = [which](double x, double y) { return which == 0 ? bump_h(x, y) : plane_h(x, y); };
  return test::run_in_child<Result>([&] {
    Result r;
    const double a = 0.05;
    const Texture tex = make_map(2048, 2048, height, {Wrap::Periodic, Wrap::Periodic});
    Mesh m = shapes::grid(2, 2);
    DisplaceOptions o;
    o.scale = a;
    o.tolerance = tol;
    o.uniform = level;
    o.filter = Filter::Bilinear;
    o.max_faces = 20000000;
    const auto t0 = std::chrono::steady_clock::now();
    displace_mesh(m, tex, o);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.faces = m.om.n_faces();
    // Dense sampling against the closed form.
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> U(0, 1);
    double sum = 0;
    size_t n = 0;
    const int per = std::max(2, static_cast<int>(200000 / std::max<size_t>(1, r.faces)));
    for (auto f : m.om.faces()) {
      Vec3d p[3];
      int k = 0;
      for (auto v : m.om.fv_range(f))
        if (k < 3) p[k++] = m.om.point(v);
      for (int s = 0; s < per; ++s) {
        double b1 = U(rng), b2 = U(rng);
        if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
        const Vec3d q = (1 - b1 - b2) * p[0] + b1 * p[1] + b2 * p[2];
        // Vertical distance to the exact displaced surface (an upper bound of the true distance).
        const double e = std::abs(q[2] - a * height(q[0], q[1]));
        r.max_err = std::max(r.max_err, e);
        sum += e * e;
        ++n;
      }
    }
    r.rms_err = std::sqrt(sum / n);
    return r;
  });
}

}  // namespace

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);
  const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
  for (int c = 0; c < 2; ++c) {
    std::printf("\n## %s\n\n| mode | faces out | seconds | peak MB | largest error | RMS error |\n|---|---|---|---|---|---|\n",
                c == 0 ? "unit plane (2 x 2 quads), d = 0.05 x a Gaussian bump (sigma 0.08), 2048^2 float map"
                       : "unit plane (2 x 2 quads), d = 0.05 x (Gaussian bump + 0.2 sin(6 pi x)), 2048^2 float map");
    for (double T : quick ? std::vector<double>{1e-2} : std::vector<double>{1e-2, 3e-3, 1e-3, 3e-4}) {
      const Result r = run_case(c, T, -1);
      std::printf("| tolerance %g | %zu | %.3f | %.0f | %.2e | %.2e |\n", T, r.faces, r.seconds, r.peak_kb / 1024.0, r.max_err, r.rms_err);
      std::fflush(stdout);
    }
    for (int L = 1; L <= (quick ? 2 : 6); ++L) {
      const Result r = run_case(c, 0, L);
      std::printf("| uniform %d | %zu | %.3f | %.0f | %.2e | %.2e |\n", L, r.faces, r.seconds, r.peak_kb / 1024.0, r.max_err, r.rms_err);
      std::fflush(stdout);
    }
  }
  return 0;
}
