#include "uv_layout.h"

#include "mapping/uv_quality.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_stats.h"
#include "tiny_font.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texmap {

const float kFlippedRGB[3] = {0.90f, 0.05f, 0.05f};
const float kSeamRGB[3] = {0.0f, 0.85f, 1.0f};

Vec3d stretch_colour(double s) {
  // log2 scale from 1 (t = 0) to 4 and more (t = 1), viridis-like: dark violet -> teal -> yellow (no red: red is flipped).
  if (!std::isfinite(s)) return Vec3d(0.5, 0.5, 0.5);
  const double t = std::clamp(std::log2(std::max(s, 1.0)) / 2.0, 0.0, 1.0);
  const Vec3d a(0.27, 0.00, 0.33), b(0.13, 0.57, 0.55), c(0.99, 0.91, 0.14);
  return t < 0.5 ? a + (b - a) * (t / 0.5) : b + (c - b) * ((t - 0.5) / 0.5);
}

namespace {

void put(Image& img, int x, int y, const float* rgb) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  for (int c = 0; c < 3; ++c) img.at(x, y, c) = rgb[c];
}

void fill_triangle(Image& img, int size, const Vec2d* t, const float* rgb) {
  double sx[3], sy[3];
  for (int i = 0; i < 3; ++i) sx[i] = t[i][0] * size, sy[i] = t[i][1] * size;
  const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
  if (area == 0) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({sx[0], sx[1], sx[2]}))));
  const int x1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({sx[0], sx[1], sx[2]}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({sy[0], sy[1], sy[2]}))));
  const int y1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double e0 = (sx[1] - sx[0]) * (py - sy[0]) - (sy[1] - sy[0]) * (px - sx[0]);
      const double e1 = (sx[2] - sx[1]) * (py - sy[1]) - (sy[2] - sy[1]) * (px - sx[1]);
      const double e2 = (sx[0] - sx[2]) * (py - sy[2]) - (sy[0] - sy[2]) * (px - sx[2]);
      if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0)) put(img, x, y, rgb);
    }
}

void line(Image& img, int size, Vec2d a, Vec2d b, const float* rgb) {
  const double ax = a[0] * size, ay = a[1] * size, bx = b[0] * size, by = b[1] * size;
  const int n = static_cast<int>(std::ceil(std::max(std::abs(bx - ax), std::abs(by - ay)))) + 1;
  if (n > 4 * size) return;  // far outside the square
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const int x = static_cast<int>(std::floor(ax + t * (bx - ax))), y = static_cast<int>(std::floor(ay + t * (by - ay)));
    if (x >= 0 && x < size && y >= 0 && y < size) put(img, x, y, rgb);
  }
}

}  // namespace

Image render_uv_layout(const Mesh& mesh, const UVLayoutOptions& opt) {
  if (!mesh.attrs.corner_uvs) throw MeshError(mesh.source, "the mesh has no UVs to draw (run texmap project first)");
  if (opt.size < 16) throw UsageError("the UV layout needs at least 16 pixels");
  const int S = opt.size, legend = 150;
  const PolyMesh& om = mesh.om;
  Image img;
  img.width = S + legend, img.height = S, img.channels = 3;
  img.texels.assign(static_cast<size_t>(img.width) * S * 3, 0.12f);
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = 0.97f;  // the unit square: white
  const std::vector<double> stretch = face_l2_stretch(mesh);
  std::vector<OpenMesh::HalfedgeHandle> hs;
  // Flipped faces are drawn after the others, so the few that are flipped are not hidden under their neighbours.
  for (int pass = 0; pass < 2; ++pass)
  for (auto f : om.faces()) {
    const bool flipped = uv_signed_area(om, f) < 0;
    if (flipped != (pass == 1)) continue;
    const Vec3d col = stretch_colour(stretch[f.idx()]);
    const float rgb[3] = {static_cast<float>(col[0]), static_cast<float>(col[1]), static_cast<float>(col[2])};
    hs.clear();
    for (auto h : om.fh_range(f)) hs.push_back(h);
    for (size_t k = 1; k + 1 < hs.size(); ++k) {
      const Vec2d t[3] = {om.texcoord2D(hs[0]), om.texcoord2D(hs[k]), om.texcoord2D(hs[k + 1])};
      fill_triangle(img, S, t, flipped ? kFlippedRGB : rgb);
    }
  }
  // Edges: each side of every edge in its own face's UVs; seams (sides that disagree) and boundaries in cyan.
  const float dark[3] = {0.08f, 0.08f, 0.10f};
  for (int pass = 0; pass < 2; ++pass)
    for (auto e : om.edges()) {
      bool seam = om.is_boundary(e);
      if (!seam) {
        const auto h0 = om.halfedge_handle(e, 0), h1 = om.halfedge_handle(e, 1);
        seam = om.texcoord2D(h0) != om.texcoord2D(om.prev_halfedge_handle(h1)) ||
               om.texcoord2D(om.prev_halfedge_handle(h0)) != om.texcoord2D(h1);
      }
      if (seam != (pass == 1)) continue;  // seams drawn last, on top
      for (int side = 0; side < 2; ++side) {
        const auto h = om.halfedge_handle(e, side);
        if (om.is_boundary(h)) continue;
        line(img, S, om.texcoord2D(om.prev_halfedge_handle(h)), om.texcoord2D(h), seam ? kSeamRGB : dark);
      }
    }
  // Legend: the stretch scale from 1 to 4+, then the flipped and seam swatches.
  const float white[3] = {0.95f, 0.95f, 0.95f};
  const int bx = S + 20, bw = 24, by0 = S / 2 - 10, by1 = S - 40;
  for (int y = by0; y <= by1; ++y) {
    const double s = std::pow(2.0, 2.0 * (y - by0) / std::max(1, by1 - by0));
    const Vec3d c = stretch_colour(s);
    const float rgb[3] = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
    for (int x = bx; x < bx + bw; ++x) put(img, x, y, rgb);
  }
  for (double s : {1.0, 1.41, 2.0, 2.83, 4.0}) {
    const int y = by0 + static_cast<int>(std::lround(std::log2(s) / 2.0 * (by1 - by0)));
    char label[16];
    std::snprintf(label, sizeof label, s >= 4 ? "%.1f+" : "%.1f", s);
    draw_text(img, bx + bw + 6, y - 3, label, white, 1);
  }
  draw_text(img, bx - 4, by1 + 14, "L2 STRETCH", white, 1);
  for (int y = 40; y < 56; ++y)
    for (int x = bx; x < bx + bw; ++x) put(img, x, y, kFlippedRGB);
  draw_text(img, bx + bw + 6, 44, "FLIPPED", white, 1);
  for (int y = 20; y < 24; ++y)
    for (int x = bx; x < bx + bw; ++x) put(img, x, y, kSeamRGB);
  draw_text(img, bx + bw + 6, 19, "SEAM", white, 1);
  return img;
}

}  // namespace texmap
