// Writes the sample meshes of data/ from closed forms: `texmap_make_samples DATA_DIR`.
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texmap_make_samples: %s\n", e.what());
    return 1;
  }
  return 0;
}
