// Writes the sample meshes of data/ from closed forms: `texmap_make_samples DATA_DIR`.
#include "mapping/patch/bezier_patches.h"
#include "mapping/texture/image.h"
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  using namespace texmap;
  // texmap_make_samples --sphere TRIANGLES OUT [--turned]: a lat-long triangle sphere of about that many triangles,
  // no UVs (the input of the whole-job benchmark). --turned: turned 0.3 rad about x, then 0.7 about y, and moved off
  // the origin, as a scan lies in its file: no vertex on the z axis then, the axis passes through two faces.
  if ((argc == 4 || (argc == 5 && std::string(argv[4]) == "--turned")) && std::string(argv[1]) == "--sphere") {
    const long t = std::atol(argv[2]);
    const int seg = std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(t)))));
    try {
      Mesh m = shapes::uv_sphere(seg, seg / 2 + 1, 1.0, Vec3d(0, 0, 0), true);
      if (argc == 5) {
        const double ca = std::cos(0.3), sa = std::sin(0.3), cb = std::cos(0.7), sb = std::sin(0.7);
        for (auto v : m.om.vertices()) {
          Vec3d p = m.om.point(v);
          p = Vec3d(p[0], ca * p[1] - sa * p[2], sa * p[1] + ca * p[2]);
          p = Vec3d(cb * p[0] + sb * p[2], p[1], -sb * p[0] + cb * p[2]);
          m.om.set_point(v, p + Vec3d(0.123, -0.456, 0.789));
        }
      }
      write_mesh(m, argv[3]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "texmap_make_samples: %s\n", e.what());
      return 1;
    }
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: texmap_make_samples DATA_DIR | --sphere TRIANGLES OUT [--turned]\n");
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
    // A vase of bicubic Bezier patches (a surface of revolution: 2 profile segments x 4 quarter turns), its bottom
    // row collapsed onto the axis like the Utah teapot's: the .bpt sample.
    const double prof[2][4][2] = {{{0, 0}, {0.6, 0}, {0.9, 0.2}, {0.9, 0.6}}, {{0.9, 0.6}, {0.9, 1.0}, {0.35, 1.0}, {0.5, 1.5}}};
    const double k = 0.5522847498;  // the cubic quarter circle's control polygon: (1,0) (1,k) (k,1) (0,1)
    const double ring[4][2] = {{1, 0}, {1, k}, {k, 1}, {0, 1}};
    std::vector<BezierPatch> vase;
    for (int seg = 0; seg < 2; ++seg)
      for (int q = 0; q < 4; ++q) {
        BezierPatch p;
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) {
            const double r = prof[seg][i][0], z = prof[seg][i][1];
            double x = r * ring[j][0], y = r * ring[j][1];
            for (int t = 0; t < q; ++t) {  // exact quarter turns: (x, y) -> (-y, x)
              const double nx = -y;
              y = x, x = nx;
            }
            p.cp[i][j] = Vec3d(x + 0.0, y + 0.0, z);  // + 0.0: no negative zeros in the file
          }
        vase.push_back(p);
      }
    write_bpt(vase, dir + "/vase.bpt");
    // A cube cage with an infinitely sharp crease loop around its top face and one sharp corner (OpenSubdiv's OBJ
    // tags): the subdivision sample.
    Mesh cage = shapes::cube();
    cage.attrs.corner_normals = false;
    cage.attrs.vertex_normals = false;
    int top[4], n = 0;
    for (auto v : cage.om.vertices())
      if (cage.om.point(v)[2] > 0 && n < 4) top[n++] = v.idx();
    // Order the four top vertices around the face.
    for (auto f : cage.om.faces()) {
      int m = 0, ids[4];
      for (auto v : cage.om.fv_range(f)) ids[m++] = v.idx();
      bool all_top = m == 4;
      for (int i = 0; i < m; ++i) all_top = all_top && cage.om.point(OpenMesh::VertexHandle(ids[i]))[2] > 0;
      if (all_top)
        for (int i = 0; i < 4; ++i) top[i] = ids[i];
    }
    for (int i = 0; i < 4; ++i) {
      cage.sharpness.crease_edges.emplace_back(top[i], top[(i + 1) % 4]);
      cage.sharpness.crease_sharpness.push_back(10);
    }
    for (auto v : cage.om.vertices())
      if (cage.om.point(v)[2] < 0) {
        cage.sharpness.corner_vertices.push_back(v.idx());
        cage.sharpness.corner_sharpness.push_back(10);
        break;
      }
    write_mesh(cage, dir + "/creased_cube.obj");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texmap_make_samples: %s\n", e.what());
    return 1;
  }
  return 0;
}
