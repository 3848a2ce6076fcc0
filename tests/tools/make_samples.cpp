// Writes the sample meshes of data/ from closed forms: `texmap_make_samples DATA_DIR`.
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  using namespace texmap;
  // texmap_make_samples --sphere TRIANGLES OUT: a lat-long triangle sphere of about that many triangles, no UVs
  // (the input of the whole-job benchmark).
  if (argc == 4 && std::string(argv[1]) == "--sphere") {
    const long t = std::atol(argv[2]);
    const int seg = std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(t)))));
    try {
      write_mesh(shapes::uv_sphere(seg, seg / 2 + 1, 1.0, Vec3d(0, 0, 0), true), argv[3]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "texmap_make_samples: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: texmap_make_samples DATA_DIR | --sphere TRIANGLES OUT\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    write_mesh(shapes::cube(), dir + "/cube.obj");
    write_mesh(shapes::uv_sphere(32, 16), dir + "/sphere.obj");
    write_mesh(shapes::cylinder(32, 6), dir + "/cylinder.ply", [] { WriteOptions o; o.ply_ascii = true; return o; }());
    write_mesh(shapes::torus(24, 12), dir + "/torus.off");
    // A height map: round bumps on a grid with soft ripples, 16-bit PNG (data, no colour transform).
    Image h;
    h.width = h.height = 128, h.channels = 1;
    h.texels.resize(128 * 128);
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x) {
        const double u = (x + 0.5) / 128, v = (y + 0.5) / 128;
        const double cu = u * 4 - std::floor(u * 4) - 0.5, cv = v * 4 - std::floor(v * 4) - 0.5;
        const double bump = std::exp(-(cu * cu + cv * cv) / (2 * 0.12 * 0.12));
        h.at(x, y, 0) = static_cast<float>(0.15 + 0.7 * bump + 0.15 * 0.5 * (1 + std::sin(2 * M_PI * 12 * u)));
      }
    write_image(h, dir + "/height.png", true);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texmap_make_samples: %s\n", e.what());
    return 1;
  }
  return 0;
}
