#include "normal_map.h"

#include "mapping/bump/tangent_frames.h"

#include "mesh/diagnostics.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace texmap {
namespace {

struct TriCorner {
  Vec2d uv;
  Vec3d N, T, Ou, Ov;
};

Vec3d solve3(const Vec3d& c0, const Vec3d& c1, const Vec3d& c2, const Vec3d& rhs, bool& ok) {
  // Columns c0 c1 c2; Cramer's rule.
  const double det = dot(c0, cross(c1, c2));
  ok = std::abs(det) > 1e-300 && std::isfinite(det);
  if (!ok) return Vec3d(0, 0, 1);
  return Vec3d(dot(rhs, cross(c1, c2)), dot(c0, cross(rhs, c2)), dot(c0, cross(c1, rhs))) / det;
}

}  // namespace

Vec3d decode_tangent_normal(const Vec3d& t, const Vec3d N[3], const Vec3d T[3], double sign, const double bary[3], bool green_up) {
  const Vec3d n = bary[0] * N[0] + bary[1] * N[1] + bary[2] * N[2];
  const Vec3d tg = bary[0] * T[0] + bary[1] * T[1] + bary[2] * T[2];
  const Vec3d b = sign * cross(n, tg);
  const double ty = green_up ? t[1] : -t[1];
  const Vec3d w = t[0] * tg + ty * b + t[2] * n;
  const double l = w.norm();
  return l > 0 ? w / l : n;
}

Image bake_normal_map(const Mesh& mesh, const Texture& map, const BumpOptions& bump, const NormalMapOptions& opt,
                      NormalMapReport& report) {
  if (!mesh.attrs.corner_uvs) throw MeshError(mesh.source, "the mesh has no UVs (give it UVs first: " + field("ProjectOptions::onto") + ")");
  if (opt.size < 1 || opt.size > 32768) throw UsageError(field("NormalMapOptions::size") + " must be 1..32768");
  const PolyMesh& om = mesh.om;
  const int S = opt.size;
  const FaceDerivatives fd = face_derivatives(om);
  const std::vector<CornerFrame> frames = corner_frames(mesh, fd);
  const std::vector<CornerTangent> tangents = corner_tangents(mesh, fd, frames);
  std::vector<Vec3d> texel(static_cast<size_t>(S) * S, Vec3d(0, 0, 1));
  std::vector<char> filled(texel.size(), 0);
  // Fan triangles of every face.
  struct Tri {
    TriCorner c[3];
    double sign;
  };
  std::vector<Tri> tris;
  for (auto f : om.faces()) {
    std::vector<OpenMesh::HalfedgeHandle> hs;
    for (auto h : om.fh_range(f)) hs.push_back(h);
    for (size_t k = 1; k + 1 < hs.size(); ++k) {
      Tri t;
      bool ok = true;
      const OpenMesh::HalfedgeHandle hh[3] = {hs[0], hs[k], hs[k + 1]};
      for (int i = 0; i < 3; ++i) {
        const CornerFrame& cf = frames[hh[i].idx()];
        ok &= cf.valid;
        t.c[i].uv = om.texcoord2D(hh[i]);
        t.c[i].N = cf.N;
        t.c[i].Ou = cf.Ou, t.c[i].Ov = cf.Ov;
        t.c[i].T = tangents[static_cast<size_t>(hh[i].idx())].T;  // MikkTSpace's tangent (tangent_frames.h)
      }
      if (!ok) continue;  // no derivatives: left to the dilation / flat background
      t.sign = tangents[static_cast<size_t>(hh[0].idx())].sign;
      tris.push_back(t);
    }
  }
  const double hstep = 0.5 / S;  // half a normal-map texel (at least one texel of the height map: height_gradient)
  // Rasterize (serially per triangle; texels of different triangles do not overlap in a valid layout, and where they
  // do the later face wins, as in any renderer's bake).
  for (const Tri& t : tris) {
    for (int shift = -1; shift <= 1; ++shift) {  // faces past the periodic seam also cover the other edge of the map
      double sx[3], sy[3];
      for (int i = 0; i < 3; ++i) sx[i] = (t.c[i].uv[0] + shift) * S, sy[i] = t.c[i].uv[1] * S;
      const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
      if (area == 0) continue;
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min({sx[0], sx[1], sx[2]}))));
      const int x1 = std::min(S - 1, static_cast<int>(std::ceil(std::max({sx[0], sx[1], sx[2]}))));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min({sy[0], sy[1], sy[2]}))));
      const int y1 = std::min(S - 1, static_cast<int>(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
      if (x0 > x1 || y0 > y1) continue;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          double l[3];
          l[0] = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
          l[1] = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
          l[2] = 1 - l[0] - l[1];
          if (l[0] < -1e-12 || l[1] < -1e-12 || l[2] < -1e-12) continue;
          const Vec3d n = l[0] * t.c[0].N + l[1] * t.c[1].N + l[2] * t.c[2].N;
          const Vec3d tg = l[0] * t.c[0].T + l[1] * t.c[1].T + l[2] * t.c[2].T;
          const Vec3d ou = l[0] * t.c[0].Ou + l[1] * t.c[1].Ou + l[2] * t.c[2].Ou;
          const Vec3d ov = l[0] * t.c[0].Ov + l[1] * t.c[1].Ov + l[2] * t.c[2].Ov;
          const double nl = n.norm();
          if (!(nl > 0)) continue;
          const Vec2d uv = l[0] * t.c[0].uv + l[1] * t.c[1].uv + l[2] * t.c[2].uv;
          double Bu, Bv;
          height_gradient(map, bump, uv[0], uv[1], hstep, hstep, Bu, Bv);
          const Vec3d np = perturbed_normal(n / nl, ou, ov, Bu, Bv);
          // Solve [T B N] t = N' for the frame the decoder builds, then normalize t.
          const Vec3d b = t.sign * cross(n, tg);
          bool ok;
          Vec3d ts = solve3(tg, b, n, np, ok);
          const double tl = ts.norm();
          ts = ok && tl > 0 ? ts / tl : Vec3d(0, 0, 1);
          if (!opt.green_up) ts[1] = -ts[1];
          const size_t idx = static_cast<size_t>(y) * S + x;
          texel[idx] = ts;
          filled[idx] = 1;
        }
    }
  }
  for (char c : filled) report.texels_covered += c;
  // Gutter: each pass fills empty texels next to filled ones with the normalized mean of their filled neighbours.
  for (int pass = 0; pass < opt.gutter; ++pass) {
    std::vector<std::pair<size_t, Vec3d>> add;
    for (int y = 0; y < S; ++y)
      for (int x = 0; x < S; ++x) {
        const size_t idx = static_cast<size_t>(y) * S + x;
        if (filled[idx]) continue;
        Vec3d s(0, 0, 0);
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= S || yy >= S) continue;
            const size_t j = static_cast<size_t>(yy) * S + xx;
            if (filled[j]) s += texel[j], ++n;
          }
        if (n) add.emplace_back(idx, s.norm() > 0 ? s / s.norm() : Vec3d(0, 0, 1));
      }
    if (add.empty()) break;
    for (auto& [idx, val] : add) texel[idx] = val, filled[idx] = 1;
    report.texels_dilated += add.size();
  }
  Image img;
  img.width = img.height = S, img.channels = 3;
  img.texels.resize(static_cast<size_t>(S) * S * 3);
  for (size_t i = 0; i < texel.size(); ++i)
    for (int c = 0; c < 3; ++c) img.texels[i * 3 + c] = static_cast<float>(0.5 * texel[i][c] + 0.5);
  return img;
}

}  // namespace texmap
