// Reads a mesh, gives it sphere UVs, writes it; prints the UV range and the image module it found.
#include "mapping/project/project_mesh.h"
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  texmap::Warnings w;
  texmap::Mesh mesh = texmap::read_mesh(argv[1], w);
  texmap::ProjectOptions opt;
  opt.onto = "sphere";
  const texmap::ProjectReport r = texmap::project_mesh(mesh, opt);
  texmap::write_mesh(mesh, argv[2]);
  double lo = 1e300, hi = -1e300;
  for (auto h : mesh.om.halfedges())
    if (!mesh.om.is_boundary(h)) lo = std::min(lo, mesh.om.texcoord2D(h)[1]), hi = std::max(hi, mesh.om.texcoord2D(h)[1]);
  std::printf("faces %zu v %.17g %.17g pole_corners %zu\nmodule %s\n", mesh.om.n_faces(), lo, hi, r.pole_corners,
              texmap::image_module_path().c_str());
  return 0;
}
