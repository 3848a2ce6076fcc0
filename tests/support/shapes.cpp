#include "shapes.h"

#include <cmath>
#include <vector>

namespace texmap::shapes {
namespace {
using VH = OpenMesh::VertexHandle;
}

Mesh uv_sphere(int segments, int rings, double radius, Vec3d c, bool triangles) {
  Mesh m;
  PolyMesh& om = m.om;
  std::vector<VH> v;
  const VH north = om.add_vertex(c + Vec3d(0, 0, radius));
  for (int i = 1; i < rings; ++i) {
    const double phi = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double th = 2 * M_PI * j / segments;
      v.push_back(om.add_vertex(c + radius * Vec3d(std::cos(th) * std::sin(phi), std::sin(th) * std::sin(phi), std::cos(phi))));
    }
  }
  const VH south = om.add_vertex(c + Vec3d(0, 0, -radius));
  auto at = [&](int ring, int j) { return v[(ring - 1) * segments + (j % segments)]; };
  for (int j = 0; j < segments; ++j) om.add_face(north, at(1, j), at(1, j + 1));
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (triangles) {
        om.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        om.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        om.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  for (int j = 0; j < segments; ++j) om.add_face(south, at(rings - 1, j + 1), at(rings - 1, j));
  return m;
}

Mesh cube(double h) {
  Mesh m;
  m.attrs.corner_uvs = true;
  m.attrs.corner_normals = true;
  request_attributes(m);
  PolyMesh& om = m.om;
  VH v[8];
  for (int i = 0; i < 8; ++i) v[i] = om.add_vertex(Vec3d(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h));
  // Faces (outward, counter-clockwise) with their normal and their cell in a 4x3 cross atlas.
  struct Side {
    int a, b, c, d;
    Vec3d n;
    int cu, cv;
  };
  const Side sides[6] = {{0, 2, 3, 1, {0, 0, -1}, 1, 0}, {4, 5, 7, 6, {0, 0, 1}, 1, 2}, {0, 1, 5, 4, {0, -1, 0}, 1, 1},
                         {2, 6, 7, 3, {0, 1, 0}, 3, 1},  {0, 4, 6, 2, {-1, 0, 0}, 0, 1}, {1, 3, 7, 5, {1, 0, 0}, 2, 1}};
  const Vec2d corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const Side& s : sides) {
    auto f = om.add_face({v[s.a], v[s.b], v[s.c], v[s.d]});
    int k = 0;
    for (auto he : om.fh_range(f)) {
      // fh_range starts at the face's halfedge, which points to the second vertex given; find the index.
      const VH to = om.to_vertex_handle(he);
      const int idx = to == v[s.a] ? 0 : to == v[s.b] ? 1 : to == v[s.c] ? 2 : 3;
      om.set_texcoord2D(he, Vec2d((s.cu + corner[idx][0]) / 4.0, (s.cv + corner[idx][1]) / 3.0));
      om.set_normal(he, s.n);
      ++k;
    }
  }
  return m;
}

Mesh cylinder(int segments, int stacks, double r, double height) {
  Mesh m;
  m.attrs.vertex_colors = true;
  request_attributes(m);
  PolyMesh& om = m.om;
  std::vector<VH> v;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = 2 * M_PI * j / segments;
      auto h = om.add_vertex(Vec3d(r * std::cos(th), r * std::sin(th), height * i / stacks));
      const unsigned char g = static_cast<unsigned char>(std::lround(255.0 * i / stacks));
      om.set_color(h, Vec4uc(255 - g, g, 128, 255));
      v.push_back(h);
    }
  auto at = [&](int i, int j) { return v[i * segments + (j % segments)]; };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < segments; ++j) om.add_face({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
  return m;
}

Mesh torus(int segments, int sides, double R, double r) {
  Mesh m;
  PolyMesh& om = m.om;
  std::vector<VH> v;
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      const double a = 2 * M_PI * i / segments, b = 2 * M_PI * j / sides;
      v.push_back(om.add_vertex(Vec3d((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b))));
    }
  auto at = [&](int i, int j) { return v[(i % segments) * sides + (j % sides)]; };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) om.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

Mesh grid(int nx, int ny, double sx, double sy) {
  Mesh m;
  m.attrs.corner_uvs = true;
  request_attributes(m);
  PolyMesh& om = m.om;
  std::vector<VH> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) v.push_back(om.add_vertex(Vec3d(sx * i / nx, sy * j / ny, 0)));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      auto f = om.add_face({v[j * (nx + 1) + i], v[j * (nx + 1) + i + 1], v[(j + 1) * (nx + 1) + i + 1], v[(j + 1) * (nx + 1) + i]});
      for (auto he : om.fh_range(f)) {
        const Vec3d& p = om.point(om.to_vertex_handle(he));
        om.set_texcoord2D(he, Vec2d(p[0] / sx, p[1] / sy));
      }
    }
  return m;
}

}  // namespace texmap::shapes
