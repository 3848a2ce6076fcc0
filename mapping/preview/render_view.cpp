#include "render_view.h"

#include "mesh/diagnostics.h"
#include "mesh/normals.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace texmap {
namespace {

struct Camera {
  Vec3d eye, r, u, f;  // right, up, forward
  double focal;        // pixels
  double cx, cy;
  Vec3d to_camera(const Vec3d& p) const {
    const Vec3d d = p - eye;
    return Vec3d(dot(d, r), dot(d, u), dot(d, f));
  }
};

Camera make_camera(const Mesh& mesh, Vec3d view, const Vec3d& world_up, int w, int h, double fov_deg) {
  Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (auto v : mesh.om.vertices()) lo.minimize(mesh.om.point(v)), hi.maximize(mesh.om.point(v));
  const Vec3d target = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * (hi - lo).norm(), 1e-300);
  if (!(view.norm() > 0)) throw UsageError(field("RenderOptions::views") + " must be a non-zero direction");
  view.normalize();
  const double half = 0.5 * fov_deg * M_PI / 180;
  Camera c;
  c.eye = target + view * (radius / std::sin(half) * 1.02);
  c.f = -view;
  const Vec3d wu = world_up.norm() > 0 ? world_up.normalized() : Vec3d(0, 0, 1);
  // Looking along the up axis: any other axis is up on the picture.
  const Vec3d up = std::abs(dot(c.f, wu)) > 0.99 ? (std::abs(wu[1]) > 0.9 ? Vec3d(0, 0, -1) : Vec3d(0, 1, 0)) : wu;
  c.r = cross(c.f, up).normalized();
  c.u = cross(c.r, c.f);
  c.focal = 0.5 * std::min(w, h) / std::tan(half);
  c.cx = 0.5 * w, c.cy = 0.5 * h;
  return c;
}

Vec3d checker(double u, double v, int cells) {
  const long a = static_cast<long>(std::floor(u * cells)), b = static_cast<long>(std::floor(v * cells));
  return ((a + b) & 1) ? Vec3d(0.22, 0.30, 0.45) : Vec3d(0.93, 0.93, 0.90);
}

// Renders one view into the supersampled buffer region [x0, x0 + w) of a buffer `bw` wide.
void render_one(const Mesh& mesh, const RenderOptions& opt, const Vec3d& view, int x0, int w, int h, int bw,
                std::vector<Vec3d>& color, std::vector<float>& depth) {
  const PolyMesh& om = mesh.om;
  const Camera cam = make_camera(mesh, view, opt.up, w, h, opt.fov_deg);
  const Vec3d light = (-cam.f + 0.35 * cam.u + 0.25 * cam.r).normalized();
  const bool uvs = mesh.attrs.corner_uvs;
  const bool colors = opt.vertex_colors && mesh.attrs.vertex_colors;
  const bool normals = opt.mesh_normals && (mesh.attrs.corner_normals || mesh.attrs.vertex_normals);
  std::vector<OpenMesh::HalfedgeHandle> hs;
  for (auto fh : om.faces()) {
    const Vec3d n = newell_normal(om, fh);
    const double nl = n.norm();
    const Vec3d nu = nl > 0 ? n / nl : Vec3d(0, 0, 0);
    hs.clear();
    for (auto he : om.fh_range(fh)) hs.push_back(he);
    const Vec3d centre = om.point(om.to_vertex_handle(hs[0]));
    const bool back = dot(nu, cam.eye - centre) < 0;
    const double shade = 0.22 + 0.78 * std::abs(dot(nu, light));
    for (size_t k = 1; k + 1 < hs.size(); ++k) {
      const OpenMesh::HalfedgeHandle tri[3] = {hs[0], hs[k], hs[k + 1]};
      double sx[3], sy[3], iz[3];
      Vec2d tuv[3];
      Vec3d tcol[3], tn[3];
      bool ok = true;
      for (int i = 0; i < 3; ++i) {
        const Vec3d c = cam.to_camera(om.point(om.to_vertex_handle(tri[i])));
        if (!(c[2] > 1e-9 * cam.focal)) ok = false;  // behind the camera (cannot happen when framed)
        iz[i] = 1 / c[2];
        sx[i] = cam.cx + c[0] * iz[i] * cam.focal;
        sy[i] = cam.cy + c[1] * iz[i] * cam.focal;
        tuv[i] = uvs ? om.texcoord2D(tri[i]) : Vec2d(0, 0);
        if (colors) {
          const Vec4uc c8 = om.color(om.to_vertex_handle(tri[i]));
          tcol[i] = Vec3d(c8[0], c8[1], c8[2]) / 255.0;
        }
        if (normals) tn[i] = mesh.attrs.corner_normals ? om.normal(tri[i]) : om.normal(om.to_vertex_handle(tri[i]));
      }
      if (!ok) continue;
      const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
      if (!(std::abs(area) > 1e-12)) continue;
      const int bx0 = std::max(0, static_cast<int>(std::floor(std::min({sx[0], sx[1], sx[2]}))));
      const int bx1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({sx[0], sx[1], sx[2]}))));
      const int by0 = std::max(0, static_cast<int>(std::floor(std::min({sy[0], sy[1], sy[2]}))));
      const int by1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
      // Perspective-correct attributes at any screen point (also outside the triangle, for derivatives).
      auto interp = [&](double px, double py, double& z, Vec2d& uv, double* l) {
        const double l0 = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
        const double l1 = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
        const double l2 = 1 - l0 - l1;
        l[0] = l0, l[1] = l1, l[2] = l2;
        const double wsum = l0 * iz[0] + l1 * iz[1] + l2 * iz[2];
        z = 1 / wsum;
        uv = (l0 * iz[0] * tuv[0] + l1 * iz[1] * tuv[1] + l2 * iz[2] * tuv[2]) / wsum;
      };
      for (int py = by0; py <= by1; ++py)
        for (int px = bx0; px <= bx1; ++px) {
          const double cxp = px + 0.5, cyp = py + 0.5;
          double z, l[3];
          Vec2d uv;
          interp(cxp, cyp, z, uv, l);
          if (l[0] < 0 || l[1] < 0 || l[2] < 0) continue;
          const size_t idx = static_cast<size_t>(py) * bw + x0 + px;
          if (!(z < depth[idx])) continue;
          depth[idx] = static_cast<float>(z);
          Vec3d base(0.72, 0.72, 0.72);
          // Perspective-correct weights of the three corners, for colours and normals.
          const double w0 = l[0] * iz[0] * z, w1 = l[1] * iz[1] * z, w2 = l[2] * iz[2] * z;
          double px_shade = shade;
          if (normals) {
            const Vec3d ni = w0 * tn[0] + w1 * tn[1] + w2 * tn[2];
            const double len = ni.norm();
            if (len > 0) px_shade = 0.22 + 0.78 * std::abs(dot(ni / len, light));
          }
          if (colors) {
            base = w0 * tcol[0] + w1 * tcol[1] + w2 * tcol[2];
          } else if (uvs) {
            if (opt.texture) {
              double zx, zy, lx[3];
              Vec2d ux, uy;
              interp(cxp + 1, cyp, zx, ux, lx);
              interp(cxp, cyp + 1, zy, uy, lx);
              const Footprint fp{ux[0] - uv[0], ux[1] - uv[1], uy[0] - uv[0], uy[1] - uv[1]};
              float t[4] = {0, 0, 0, 1};
              opt.texture->lookup(opt.filter, uv[0], uv[1], fp, t);
              base = opt.texture->channels() >= 3 ? Vec3d(t[0], t[1], t[2]) : Vec3d(t[0], t[0], t[0]);
            } else {
              base = checker(uv[0], uv[1], opt.checker_cells);
            }
          }
          Vec3d c = base * px_shade;
          if (back) c = Vec3d(c[0], 0.45 * c[1], 0.45 * c[2]);
          color[idx] = c;
        }
    }
  }
}

}  // namespace

Image render_views(const Mesh& mesh, const RenderOptions& opt) {
  if (opt.width < 8 || opt.height < 8) throw UsageError(field("RenderOptions::size") + " must be at least 8x8");
  if (opt.views.empty()) throw UsageError("no view to render");
  if (mesh.om.n_vertices() == 0) throw MeshError(mesh.source, "nothing to render: the mesh has no vertices");
  const int ss = std::max(1, opt.supersample);
  const int n = static_cast<int>(opt.views.size());
  const int bw = opt.width * ss, bh = opt.height * ss;
  const Vec3d background(0.15, 0.16, 0.18);
  std::vector<Vec3d> color(static_cast<size_t>(bw) * bh, background);
  std::vector<float> depth(color.size(), std::numeric_limits<float>::infinity());
  for (int i = 0; i < n; ++i) {
    const int x0 = (opt.width * i / n) * ss, x1 = (opt.width * (i + 1) / n) * ss;
    render_one(mesh, opt, opt.views[i], x0, x1 - x0, bh, bw, color, depth);
  }
  Image img;
  img.width = opt.width, img.height = opt.height, img.channels = 3;
  img.texels.assign(static_cast<size_t>(opt.width) * opt.height * 3, 0.f);
  for (int y = 0; y < opt.height; ++y)
    for (int x = 0; x < opt.width; ++x) {
      Vec3d s(0, 0, 0);
      for (int j = 0; j < ss; ++j)
        for (int i = 0; i < ss; ++i) s += color[static_cast<size_t>(y * ss + j) * bw + x * ss + i];
      s /= ss * ss;
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<float>(std::clamp(s[c], 0.0, 1.0));
    }
  return img;
}

}  // namespace texmap
