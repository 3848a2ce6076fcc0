// Writes the sample meshes of data/ from closed forms: `texmap_make_samples DATA_DIR`.
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: texmap_make_samples DATA_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  using namespace texmap;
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
