// Texture filtering: speed against accuracy, every filter of texmap and OpenImageIO's TextureSystem (trilinear and
// anisotropic) on the same maps and lookups. Prints ns per lookup and RMS / max error in units of the map's
// standard deviation, against references computed by dense supersampling of the bilinear reconstruction:
//   box   = the plain average over the footprint parallelogram (the "rectangle" reference),
//   gauss = the elliptical Gaussian exp(-2 r^2) over the footprint ellipse (the "ellipse" reference).
// Usage: texmap_bench_texture [--size N] [--lookups N] [--csv FILE]
#include "cli/malloc_tunables.h"
#include "mapping/texture/texture.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

using namespace texmap;

namespace {

struct Case {
  std::string name;
  double major_texels, minor_texels;  // footprint axes in texels
  std::vector<double> angles_deg;
  bool seam = false;                  // centres within the footprint of u = 0 (periodic)
  int lookups;
};

struct Lookup {
  double u, v;
  Footprint fp;
};

Image noise_map(int n) {
  Image img;
  img.width = img.height = n, img.channels = 1;
  img.texels.resize(static_cast<size_t>(n) * n);
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> U(0, 1);
  for (float& t : img.texels) t = U(rng);
  return img;
}
Image checker_map(int n, int cell) {
  Image img;
  img.width = img.height = n, img.channels = 1;
  img.texels.resize(static_cast<size_t>(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) img.at(x, y, 0) = ((x / cell + y / cell) % 2) ? 1.f : 0.f;
  return img;
}

// Dense references over the bilinear reconstruction: k x k samples in footprint coordinates (a, b) in [-1/2, 1/2]^2
// (box) or the unit disc with Gaussian weights (gauss), p = c + a dx + b dy.
void references(const Texture& t, const Lookup& l, double& box, double& gauss) {
  const double len = std::max(std::hypot(l.fp.dudx, l.fp.dvdx), std::hypot(l.fp.dudy, l.fp.dvdy)) * t.width();
  const int k = std::clamp(static_cast<int>(4 * len), 48, 1024);
  double sb = 0, sg = 0, wg = 0;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const double a = (i + 0.5) / k - 0.5, b = (j + 0.5) / k - 0.5;
      float x;
      t.bilinear(0, l.u + a * l.fp.dudx + b * l.fp.dudy, l.v + a * l.fp.dvdx + b * l.fp.dvdy, &x);
      sb += x;
      // Ellipse: the unit disc in (2a, 2b), i.e. the footprint's inscribed ellipse ... scaled to the axes dx, dy.
      const double A = 2 * a, B = 2 * b, r2 = A * A + B * B;
      if (r2 < 1) {
        float y;
        t.bilinear(0, l.u + A * l.fp.dudx + B * l.fp.dudy, l.v + A * l.fp.dvdx + B * l.fp.dvdy, &y);
        const double w = std::exp(-2 * r2) - std::exp(-2.0);
        sg += w * y;
        wg += w;
      }
    }
  box = sb / (static_cast<double>(k) * k);
  gauss = sg / wg;
}

}  // namespace

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);
  int n = 4096, base_lookups = 2000;
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--size")) n = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--lookups")) base_lookups = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--csv")) csv = argv[i + 1];
  }
  const int few = std::max(4, base_lookups / 100);
  const std::vector<Case> cases = {
      {"tiny (0.5 texel)", 0.5, 0.5, {0}, false, base_lookups},
      {"isotropic 4", 4, 4, {0}, false, base_lookups},
      {"isotropic 64", 64, 64, {0}, false, base_lookups / 4},
      {"isotropic 1024", 1024, 1024, {0}, false, few},
      {"aniso 1:8 (32 x 4)", 32, 4, {0, 30, 60}, false, base_lookups / 4},
      {"aniso 1:32 (128 x 4)", 128, 4, {0, 30, 60}, false, base_lookups / 8},
      {"across the u seam (16)", 16, 16, {0}, true, base_lookups / 4},
  };
  FILE* out = csv.empty() ? nullptr : std::fopen(csv.c_str(), "w");
  if (out) std::fprintf(out, "map,case,filter,ns,rms_box,max_box,rms_gauss,max_gauss\n");
  const std::string dir = std::filesystem::temp_directory_path().string();
  OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
  ts->attribute("max_memory_MB", 2048.0f);
  for (int map = 0; map < 2; ++map) {
    const char* map_name = map == 0 ? "noise" : "checker";
    const Image img = map == 0 ? noise_map(n) : checker_map(n, 64);
    double mean = 0, var = 0;
    for (float x : img.texels) mean += x;
    mean /= img.texels.size();
    for (float x : img.texels) var += (x - mean) * (x - mean);
    const double sd = std::sqrt(var / img.texels.size());
    const Texture tex(img, {Wrap::Periodic, Wrap::Periodic});
    tex.pyramid();
    tex.sat();
    // OpenImageIO's tiled, mip-mapped texture of the same map (the file's top row is v = 1).
    const std::string tx = dir + "/texmap_bench_" + map_name + ".exr";
    {
      Image flipped = img;
      write_image(flipped, dir + "/texmap_bench_src.exr");
      OIIO::ImageSpec config;
      config.attribute("maketx:filtername", "box");
      config.attribute("maketx:highlightcomp", 0);
      config.attribute("wrapmodes", "periodic,periodic");
      if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, dir + "/texmap_bench_src.exr", tx, config)) {
        std::fprintf(stderr, "make_texture failed: %s\n", OIIO::geterror().c_str());
        return 1;
      }
    }
    const OIIO::ustring txu(tx);
    std::printf("\n## %s map, %d x %d (standard deviation %.4f)\n\n", map_name, n, n, sd);
    std::printf("| footprint | filter | ns / lookup | RMS vs box | max vs box | RMS vs gauss | max vs gauss |\n|---|---|---|---|---|---|---|\n");
    for (const Case& c : cases) {
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> U(0, 1);
      std::vector<Lookup> ls;
      for (int i = 0; i < c.lookups; ++i) {
        const double ang = c.angles_deg[i % c.angles_deg.size()] * M_PI / 180;
        const double M = c.major_texels / n, m = c.minor_texels / n;
        Lookup l;
        l.u = c.seam ? (U(rng) - 0.5) * M : U(rng);
        l.v = U(rng);
        l.fp = {M * std::cos(ang), M * std::sin(ang), -m * std::sin(ang), m * std::cos(ang)};
        ls.push_back(l);
      }
      std::vector<double> rb(ls.size()), rg(ls.size());
      for (size_t i = 0; i < ls.size(); ++i) references(tex, ls[i], rb[i], rg[i]);
      struct F {
        const char* name;
        std::function<float(const Lookup&)> fn;
      };
      OIIO::TextureOpt tri, ani;
      for (OIIO::TextureOpt* o : {&tri, &ani}) {
        o->swrap = o->twrap = OIIO::TextureOpt::WrapPeriodic;
        o->interpmode = OIIO::TextureOpt::InterpBilinear;
      }
      tri.mipmode = OIIO::TextureOpt::MipModeTrilinear;
      ani.mipmode = OIIO::TextureOpt::MipModeAniso;
      ani.anisotropic = 32;
      auto oiio = [&](OIIO::TextureOpt& o, const Lookup& l) {
        float r = 0;
        ts->texture(txu, o, static_cast<float>(l.u), static_cast<float>(1 - l.v), static_cast<float>(l.fp.dudx),
                    static_cast<float>(-l.fp.dvdx), static_cast<float>(l.fp.dudy), static_cast<float>(-l.fp.dvdy), 1, &r);
        return r;
      };
      const std::vector<F> filters = {
          {"nearest", [&](const Lookup& l) { float r; tex.lookup(Filter::Nearest, l.u, l.v, l.fp, &r); return r; }},
          {"bilinear", [&](const Lookup& l) { float r; tex.lookup(Filter::Bilinear, l.u, l.v, l.fp, &r); return r; }},
          {"trilinear", [&](const Lookup& l) { float r; tex.lookup(Filter::Trilinear, l.u, l.v, l.fp, &r); return r; }},
          {"sat", [&](const Lookup& l) { float r; tex.lookup(Filter::SAT, l.u, l.v, l.fp, &r); return r; }},
          {"ewa", [&](const Lookup& l) { float r; tex.lookup(Filter::EWA, l.u, l.v, l.fp, &r); return r; }},
          {"OIIO trilinear", [&](const Lookup& l) { return oiio(tri, l); }},
          {"OIIO aniso 32", [&](const Lookup& l) { return oiio(ani, l); }},
      };
      for (const F& f : filters) {
        std::vector<float> got(ls.size());
        for (size_t i = 0; i < ls.size(); ++i) got[i] = f.fn(ls[i]);  // warm caches
        // Time enough repetitions for at least ~50 ms.
        int reps = 1;
        double secs = 0;
        while (true) {
          const auto t0 = std::chrono::steady_clock::now();
          for (int r = 0; r < reps; ++r)
            for (size_t i = 0; i < ls.size(); ++i) got[i] = f.fn(ls[i]);
          secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (secs > 0.05 || reps > 1000) break;
          reps *= 4;
        }
        const double ns = secs / (static_cast<double>(reps) * ls.size()) * 1e9;
        double sb = 0, mb = 0, sg = 0, mg = 0;
        for (size_t i = 0; i < ls.size(); ++i) {
          const double eb = (got[i] - rb[i]) / sd, eg = (got[i] - rg[i]) / sd;
          sb += eb * eb, sg += eg * eg;
          mb = std::max(mb, std::abs(eb)), mg = std::max(mg, std::abs(eg));
        }
        sb = std::sqrt(sb / ls.size()), sg = std::sqrt(sg / ls.size());
        std::printf("| %s | %s | %.0f | %.4f | %.4f | %.4f | %.4f |\n", c.name.c_str(), f.name, ns, sb, mb, sg, mg);
        if (out) std::fprintf(out, "%s,%s,%s,%.1f,%.6f,%.6f,%.6f,%.6f\n", map_name, c.name.c_str(), f.name, ns, sb, mb, sg, mg);
        std::fflush(stdout);
      }
    }
    std::filesystem::remove(tx);
  }
  std::filesystem::remove(dir + "/texmap_bench_src.exr");
  OIIO::TextureSystem::destroy(ts);
  if (out) std::fclose(out);
  return 0;
}
