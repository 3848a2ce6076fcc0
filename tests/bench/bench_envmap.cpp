// Environment-map benchmark: vertices per second for --bake uv and --bake color on a sphere of about N triangles,
// and lat-long lookups against OpenImageIO's environment() on the same map and directions: ns per lookup and RMS
// error (units of the map's deviation) against a supersampled reference (the mean of bilinear lookups over the
// footprint's disc of directions, 32 x 32 samples).
// Usage: texmap_bench_envmap [--triangles N] [--lookups N]
#include "cli/malloc_tunables.h"
#include "mapping/envmap/envmap_bake.h"
#include "tests/support/shapes.h"

#include <Imath/ImathVec.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

using namespace texmap;

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);
  long triangles = 200000;
  int lookups = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--triangles")) triangles = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--lookups")) lookups = std::atoi(argv[i + 1]);
  }
  // A 2048 x 1024 lat-long map of smooth noise plus a few sharp bands (something to alias).
  Image img;
  img.width = 2048, img.height = 1024, img.channels = 1;
  img.texels.resize(2048 * 1024);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> U(0, 1);
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 2048; ++x)
      img.at(x, y, 0) = 0.5f * U(rng) + 0.5f * static_cast<float>(((x / 32) + (y / 32)) % 2);
  double mean = 0, var = 0;
  for (float t : img.texels) mean += t;
  mean /= img.texels.size();
  for (float t : img.texels) var += (t - mean) * (t - mean);
  const double sd = std::sqrt(var / img.texels.size());
  const Environment env(img, EnvLayout::LatLong, LatLongConvention::OIIO, "bench");

  const int seg = std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles)))));
  const Mesh base = shapes::uv_sphere(seg, seg / 2 + 1, 1.0, Vec3d(0, 0, 0), true);
  std::printf("mesh: %zu vertices, %zu triangles; map 2048 x 1024 lat-long\n\n| bake | seconds | Mvertices/s |\n|---|---|---|\n",
              base.om.n_vertices(), base.om.n_faces());
  for (EnvBake b : {EnvBake::UV, EnvBake::Color}) {
    Mesh m = base;
    EnvBakeOptions o;
    o.eye = Vec3d(0.5, -3, 2);
    o.bake = b;
    const auto t0 = std::chrono::steady_clock::now();
    bake_environment(m, env, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("| %s | %.3f | %.2f |\n", b == EnvBake::UV ? "uv" : "color", s, base.om.n_vertices() / s / 1e6);
  }

  // Lookups: random directions, cone footprints of 0.5, 2 and 8 degrees.
  const std::string dir = std::filesystem::temp_directory_path().string();
  write_image(img, dir + "/texmap_env_src.exr");
  OIIO::ImageSpec config;
  config.attribute("maketx:filtername", "box");
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxEnvLatl, dir + "/texmap_env_src.exr", dir + "/texmap_env.exr", config)) {
    std::fprintf(stderr, "make_texture: %s\n", OIIO::geterror().c_str());
    return 1;
  }
  OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
  const OIIO::ustring file(dir + "/texmap_env.exr");
  std::printf("\n| cone | lookup | ns / lookup | RMS vs reference |\n|---|---|---|---|\n");
  std::normal_distribution<double> N(0, 1);
  for (double cone_deg : {0.5, 2.0, 8.0}) {
    const double cone = cone_deg * M_PI / 180;
    struct L {
      Vec3d R, a, b;
      double ref;
    };
    std::vector<L> ls;
    for (int i = 0; i < lookups; ++i) {
      L l;
      l.R = Vec3d(N(rng), N(rng), N(rng)).normalized();
      l.a = (std::abs(l.R[0]) < 0.9 ? cross(l.R, Vec3d(1, 0, 0)) : cross(l.R, Vec3d(0, 1, 0))).normalized();
      l.b = cross(l.R, l.a);
      // Reference: the mean of bilinear lookups over the disc of directions of radius cone/2.
      double s = 0;
      int n = 0;
      for (int j = 0; j < 32; ++j)
        for (int k = 0; k < 32; ++k) {
          const double x = (k + 0.5) / 32 * 2 - 1, y = (j + 0.5) / 32 * 2 - 1;
          if (x * x + y * y > 1) continue;
          const Vec3d d = (l.R + std::tan(cone / 2) * (x * l.a + y * l.b)).normalized();
          float v;
          env.lookup(d, 0, Filter::Bilinear, &v);
          s += v, ++n;
        }
      l.ref = s / n;
      ls.push_back(l);
    }
    OIIO::TextureOpt opt;
    opt.interpmode = OIIO::TextureOpt::InterpBilinear;
    for (int which = 0; which < 4; ++which) {
      const char* name = which == 0 ? "texmap ewa" : which == 1 ? "texmap trilinear" : which == 2 ? "OIIO environment trilinear" : "OIIO environment aniso";
      opt.mipmode = which == 3 ? OIIO::TextureOpt::MipModeAniso : OIIO::TextureOpt::MipModeTrilinear;
      std::vector<float> got(ls.size());
      auto run = [&] {
        for (size_t i = 0; i < ls.size(); ++i) {
          const L& l = ls[i];
          if (which < 2) {
            env.lookup(l.R, cone, which == 0 ? Filter::EWA : Filter::Trilinear, &got[i]);
          } else {
            const double w = std::tan(cone / 2) * 2;
            // maketx writes lat-long maps Y up (oiio:updirection "y"), where OpenImageIO's lookup is
            // s = atan2(-x, z)/2pi + 0.5, t = 0.5 - atan2(y, hypot(z, x))/pi; the Z-up "oiio" convention of texmap is
            // the same map with axes (x, y, z) -> (-y, z, x).
            auto swz = [](const Vec3d& v, double k) { return Imath::V3f(-v[1] * k, v[2] * k, v[0] * k); };
            const Imath::V3f R = swz(l.R, 1), dx = swz(l.a, w), dy = swz(l.b, w);
            ts->environment(file, opt, R, dx, dy, 1, &got[i]);
          }
        }
      };
      run();
      const auto t0 = std::chrono::steady_clock::now();
      for (int r = 0; r < 5; ++r) run();
      const double ns = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / (5.0 * ls.size()) * 1e9;
      double e = 0;
      for (size_t i = 0; i < ls.size(); ++i) e += (got[i] - ls[i].ref) * (got[i] - ls[i].ref);
      std::printf("| %g deg | %s | %.0f | %.4f |\n", cone_deg, name, ns, std::sqrt(e / ls.size()) / sd);
    }
  }
  OIIO::TextureSystem::destroy(ts);
  std::filesystem::remove(dir + "/texmap_env_src.exr");
  std::filesystem::remove(dir + "/texmap_env.exr");
  return 0;
}
