#include "bake.h"

#include "mesh/udim.h"

#include "mapping/bump/normal_map.h"
#include "mapping/bump/surface_derivatives.h"
#include "mapping/bump/tangent_frames.h"
#include "mapping/ray/ray_engine.h"
#include "mesh/diagnostics.h"
#include "mesh/normals.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

namespace texmap {
namespace {

// A mesh's fan triangles with per-corner normals (the file's, per corner or per vertex, else angle-weighted vertex
// normals), UVs and colours where it has them.
struct Triangles {
  std::vector<Vec3d> points;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<Vec3d, 3>> normals;
  std::vector<std::array<Vec2d, 3>> uvs;
  std::vector<std::array<Vec4uc, 3>> colors;
  std::vector<std::array<Vec3d, 3>> tangents;  // tangent space: per corner, unit O_u (as texmap bump's frames)
  std::vector<double> sign;                    // tangent space: the bitangent sign per triangle
  double diagonal = 0;
};

Triangles triangles_of(const Mesh& m, bool want_uv, bool want_tangents = false) {
  const PolyMesh& om = m.om;
  Triangles t;
  t.points.reserve(om.n_vertices());
  Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (auto v : om.vertices()) t.points.push_back(om.point(v)), lo.minimize(om.point(v)), hi.maximize(om.point(v));
  t.diagonal = om.n_vertices() ? (hi - lo).norm() : 0;
  std::vector<Vec3d> vn;
  if (!m.attrs.corner_normals) {
    if (m.attrs.vertex_normals)
      for (auto v : om.vertices()) vn.push_back(om.normal(v));
    else
      vn = vertex_normals(om, NormalWeighting::Angle);
  }
  std::vector<CornerFrame> frames;
  std::vector<CornerTangent> mikk;
  if (want_tangents) {
    const FaceDerivatives fd = face_derivatives(om);
    frames = corner_frames(m, fd);
    mikk = corner_tangents(m, fd, frames);
  }
  for (auto f : om.faces()) {
    std::vector<OpenMesh::HalfedgeHandle> hs;
    for (auto h : om.fh_range(f)) hs.push_back(h);
    for (size_t k = 1; k + 1 < hs.size(); ++k) {
      const OpenMesh::HalfedgeHandle hh[3] = {hs[0], hs[k], hs[k + 1]};
      if (want_tangents) {
        // The frame texmap bump bakes normal maps in and decodes them with: N from the corner frame, T by
        // MikkTSpace's construction (tangent_frames.h), the sign of the first corner's face.
        std::array<Vec3d, 3> tg;
        for (int i = 0; i < 3; ++i) tg[i] = mikk[static_cast<size_t>(hh[i].idx())].T;
        t.tangents.push_back(tg);
        t.sign.push_back(mikk[static_cast<size_t>(hh[0].idx())].sign);
      }
      std::array<int, 3> tri;
      std::array<Vec3d, 3> n;
      std::array<Vec2d, 3> uv;
      std::array<Vec4uc, 3> col;
      for (int i = 0; i < 3; ++i) {
        const auto v = om.to_vertex_handle(hh[i]);
        tri[i] = v.idx();
        n[i] = want_tangents ? frames[static_cast<size_t>(hh[i].idx())].N
                             : m.attrs.corner_normals ? Vec3d(om.normal(hh[i])) : vn[static_cast<size_t>(v.idx())];
        const double l = n[i].norm();
        n[i] = l > 0 ? n[i] / l : Vec3d(0, 0, 0);
        if (want_uv) uv[i] = om.texcoord2D(hh[i]);
        if (m.attrs.vertex_colors) col[i] = om.color(v);
      }
      t.tris.push_back(tri);
      t.normals.push_back(n);
      if (want_uv) t.uvs.push_back(uv);
      if (m.attrs.vertex_colors) t.colors.push_back(col);
    }
  }
  return t;
}

// Van der Corput radical inverse in base 2.
double radical_inverse(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x55555555u) << 1) | ((i & 0xAAAAAAAAu) >> 1);
  i = ((i & 0x33333333u) << 2) | ((i & 0xCCCCCCCCu) >> 2);
  i = ((i & 0x0F0F0F0Fu) << 4) | ((i & 0xF0F0F0F0u) >> 4);
  i = ((i & 0x00FF00FFu) << 8) | ((i & 0xFF00FF00u) >> 8);
  return i * 2.3283064365386963e-10;
}
// A hash to a number in [0, 1) (the per-texel rotation of the AO point set: deterministic, uncorrelated texels).
double hash01(uint64_t x) {
  x ^= x >> 33, x *= 0xff51afd7ed558ccdULL, x ^= x >> 33, x *= 0xc4ceb9fe1a85ec53ULL, x ^= x >> 33;
  return (x >> 11) * 0x1.0p-53;
}

struct Accum {
  double h = 0, ao = 0;
  Vec3d n{0, 0, 0}, p{0, 0, 0}, c{0, 0, 0};
  double alpha = 0;
  int hits = 0, misses = 0;
  Vec3d low_n{0, 0, 0}, low_p{0, 0, 0};
};  // one texel's samples, summed

}  // namespace

std::map<std::string, Image> bake_maps(const Mesh& low, const Mesh& high, const BakeOptions& opt, BakeReport& rep) {
  if (!low.attrs.corner_uvs)
    throw MeshError(low.source, "the low mesh has no UVs to bake onto (give it UVs first, e.g. with " + field("ProjectOptions::onto") + ")");
  if (high.om.n_faces() == 0) throw MeshError(high.source, "the high mesh has no faces");
  if (opt.width < 1 || opt.height < 1 || opt.width > 16384 || opt.height > 16384)
    throw UsageError(field("BakeOptions::width") + " and height must be 1..16384");
  if (opt.samples < 1 || opt.samples > 16) throw UsageError(field("BakeOptions::samples") + " must be 1..16");
  if (opt.ao_rays < 1 || opt.ao_rays > 65536) throw UsageError(field("BakeOptions::ao_rays") + " must be 1..65536");
  if (opt.gutter < 0 || opt.gutter > 1024) throw UsageError(field("BakeOptions::gutter") + " must be 0..1024");
  if (!(opt.maps & (BakeHeight | BakeNormal | BakePosition | BakeAO | BakeColor))) throw UsageError(field("BakeOptions::maps") + ": no map asked for");
  if ((opt.maps & BakeColor) && !opt.high_map && !high.attrs.vertex_colors)
    throw MeshError(high.source, "the high mesh has no vertex colours to bake (" + field("BakeOptions::maps") + " color; or give " +
                                     field("BakeOptions::high_map") + ")");
  if (opt.high_map && !high.attrs.corner_uvs)
    throw MeshError(high.source, "the high mesh has no UVs to read " + field("BakeOptions::high_map") + " at");
  const Triangles lo = triangles_of(low, true, opt.tangent_space && (opt.maps & BakeNormal));
  const Triangles hi = triangles_of(high, opt.high_map != nullptr);
  Triangles cage;
  if (opt.cage) {
    // The cage: the low mesh's topology (the same faces on the same vertices), moved.
    const PolyMesh& cm = opt.cage->om;
    if (cm.n_vertices() != low.om.n_vertices() || cm.n_faces() != low.om.n_faces())
      throw MeshError(opt.cage->source, "the cage must have the low mesh's topology (" + std::to_string(low.om.n_vertices()) + " vertices, " +
                                            std::to_string(low.om.n_faces()) + " faces); it has " + std::to_string(cm.n_vertices()) +
                                            " vertices and " + std::to_string(cm.n_faces()) + " faces");
    cage = triangles_of(*opt.cage, false);
    if (cage.tris.size() != lo.tris.size()) throw MeshError(opt.cage->source, "the cage must have the low mesh's topology");
    for (size_t t = 0; t < cage.tris.size(); ++t)
      if (cage.tris[t] != lo.tris[t])
        throw MeshError(opt.cage->source, "the cage must have the low mesh's topology: its fan triangle " + std::to_string(t) + " has other vertices");
  }
  const double diag = std::max(lo.diagonal, hi.diagonal);
  rep.max_front = opt.max_front > 0 ? opt.max_front : 0.05 * diag;
  rep.max_rear = opt.max_rear > 0 ? opt.max_rear : 0.05 * diag;
  rep.cage_offset = opt.cage_offset >= 0 ? opt.cage_offset : rep.max_front;
  rep.ao_distance = opt.ao_distance > 0 ? opt.ao_distance : 0.1 * hi.diagonal;
  const RayEngine engine(hi.points, hi.tris);
  const int W = opt.width, H = opt.height;
  const size_t nt = static_cast<size_t>(W) * H;

  // ---- UDIM tiles: a triangle belongs to the tile of its UV centroid, 1001 + u_tile + 10 v_tile (u_tile 0..9,
  // v_tile >= 0); one set of images per tile. Triangles reaching out of their tile, or into no tile, are counted.
  // Along a wrapped axis there is one tile: a triangle is moved by whole periods to put its centroid in 0..1 and is
  // rasterized there and at every period over that reaches the map (a face across the seam: both edges of the map).
  struct Placed {
    size_t t;
    double du, dv;             // subtracted from its UVs: the tile's corner, or the whole periods of a wrapped axis
    int ku0, ku1, kv0, kv1;    // the periods it is rasterized at (0, 0 along an axis that does not wrap)
  };
  std::map<int, std::vector<Placed>> tiles;
  for (size_t t = 0; t < lo.tris.size(); ++t) {
    const Vec2d c = (lo.uvs[t][0] + lo.uvs[t][1] + lo.uvs[t][2]) / 3.0;
    const int tile = udim_tile(c[0], c[1], opt.wrap);
    if (tile < 0) {
      ++rep.uv_outside;
      continue;
    }
    Placed pl{t, std::floor(c[0]), std::floor(c[1]), 0, 0, 0, 0};
    bool outside = false;
    // The periods k with the triangle's extent [lo + k, hi + k] meeting 0..1 (at most 5 of them; more is counted).
    auto periods = [&](int axis, double d, int& k0, int& k1) {
      double a = std::numeric_limits<double>::infinity(), b = -a;
      for (int i = 0; i < 3; ++i) a = std::min(a, lo.uvs[t][i][axis] - d), b = std::max(b, lo.uvs[t][i][axis] - d);
      const double f0 = std::ceil(-b - 1e-12), f1 = std::floor(1 - a + 1e-12);
      k0 = static_cast<int>(std::max(-2.0, f0)), k1 = static_cast<int>(std::min(2.0, f1));
      outside |= f0 < -2 || f1 > 2;
    };
    if (opt.wrap.u) periods(0, pl.du, pl.ku0, pl.ku1);
    if (opt.wrap.v) periods(1, pl.dv, pl.kv0, pl.kv1);
    for (int i = 0; i < 3; ++i)
      outside |= (!opt.wrap.u && (lo.uvs[t][i][0] < pl.du - 1e-9 || lo.uvs[t][i][0] > pl.du + 1 + 1e-9)) ||
                 (!opt.wrap.v && (lo.uvs[t][i][1] < pl.dv - 1e-9 || lo.uvs[t][i][1] > pl.dv + 1 + 1e-9));
    rep.uv_outside += outside;
    tiles[tile].push_back(pl);
  }
  if (tiles.empty()) tiles[1001];  // nothing to bake: the maps of the first tile, all background
  const bool single = tiles.size() == 1 && tiles.begin()->first == 1001;
  std::map<std::string, Image> all;
  double all_hmin = std::numeric_limits<double>::infinity(), all_hmax = -all_hmin;
  for (const auto& [tile, placed] : tiles) {
    rep.tiles.push_back(tile);
    // ---- The UV layout, rasterized at texel centres: the triangle owning each texel (the last one wins where UVs
    // overlap, as in any renderer's bake), the period it was rasterized at, and the triangle's affine map from texel
    // position (at period 0) to barycentrics.
    struct Raster {
      double ax, bx, cx, ay, by, cy;  // b1 = ax x + bx y + cx, b2 = ay x + by y + cy (pixel units)
    };
    struct Owner {
      int t = -1;
      int8_t ku = 0, kv = 0;  // the texel is the triangle's at (x - ku W, y - kv H)
    };
    std::vector<Owner> owner(nt);
    std::vector<Raster> raster(lo.tris.size());
    std::vector<char> overlapping(lo.tris.size(), 0);
    for (const Placed& pl : placed) {
      const size_t t = pl.t;
      double sx[3], sy[3];
      for (int i = 0; i < 3; ++i) sx[i] = (lo.uvs[t][i][0] - pl.du) * W, sy[i] = (lo.uvs[t][i][1] - pl.dv) * H;
      const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
      if (area == 0 || !std::isfinite(area)) continue;
      rep.mirrored_faces += area < 0;
      // b1, b2 of (x, y): solve (x, y) - s0 = b1 (s1 - s0) + b2 (s2 - s0).
      const double e1x = sx[1] - sx[0], e1y = sy[1] - sy[0], e2x = sx[2] - sx[0], e2y = sy[2] - sy[0];
      Raster& r = raster[t];
      r.ax = e2y / area, r.bx = -e2x / area, r.cx = -(r.ax * sx[0] + r.bx * sy[0]);
      r.ay = -e1y / area, r.by = e1x / area, r.cy = -(r.ay * sx[0] + r.by * sy[0]);
      for (int kv = pl.kv0; kv <= pl.kv1; ++kv)
        for (int ku = pl.ku0; ku <= pl.ku1; ++ku) {
          const double ox = static_cast<double>(ku) * W, oy = static_cast<double>(kv) * H;
          const int x0 = std::max(0, static_cast<int>(std::floor(std::min({sx[0], sx[1], sx[2]}) + ox)));
          const int x1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({sx[0], sx[1], sx[2]}) + ox)));
          const int y0 = std::max(0, static_cast<int>(std::floor(std::min({sy[0], sy[1], sy[2]}) + oy)));
          const int y1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({sy[0], sy[1], sy[2]}) + oy)));
          for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
              const double px = x + 0.5 - ox, py = y + 0.5 - oy;
              const double b1 = r.ax * px + r.bx * py + r.cx, b2 = r.ay * px + r.by * py + r.cy, b0 = 1 - b1 - b2;
              if (b0 < -1e-12 || b1 < -1e-12 || b2 < -1e-12) continue;
              Owner& own = owner[static_cast<size_t>(y) * W + x];
              if (own.t >= 0 && b0 > 1e-9 && b1 > 1e-9 && b2 > 1e-9) {
                // Overlapping UVs: the texel is inside both triangles (not on an edge they share). The later one
                // wins; both are counted.
                const Raster& q = raster[static_cast<size_t>(own.t)];
                const double qx = x + 0.5 - static_cast<double>(own.ku) * W, qy = y + 0.5 - static_cast<double>(own.kv) * H;
                const double c1 = q.ax * qx + q.bx * qy + q.cx, c2 = q.ay * qx + q.by * qy + q.cy;
                if (c1 > 1e-9 && c2 > 1e-9 && 1 - c1 - c2 > 1e-9) {
                  ++rep.overlapping_texels;
                  overlapping[static_cast<size_t>(own.t)] = overlapping[t] = 1;
                }
              }
              own = Owner{static_cast<int>(t), static_cast<int8_t>(ku), static_cast<int8_t>(kv)};
            }
        }
    }

    for (char c : overlapping) rep.overlapping_faces += c;
    // ---- The images, and per texel: N x N rays (parallel over rows), written straight into them.
    std::map<std::string, Image> out;
    auto make = [&](const char* name, int channels) {
      Image& im = out[name];
      im.width = W, im.height = H, im.channels = channels;
      im.texels.assign(nt * static_cast<size_t>(channels), 0.0f);
      return &im;
    };
    Image* ih = (opt.maps & BakeHeight) ? make("height", 1) : nullptr;
    Image* in = (opt.maps & BakeNormal) ? make("normal", 3) : nullptr;
    Image* ip = (opt.maps & BakePosition) ? make("position", 3) : nullptr;
    Image* ia = (opt.maps & BakeAO) ? make("ao", 1) : nullptr;
    Image* ic = (opt.maps & BakeColor) ? make("color", 4) : nullptr;
    std::vector<char> filled(nt, 0);  // 1: a texel of the layout (hit or not)
    struct Stats {
      size_t covered = 0, hits = 0, misses = 0;
      double hmin = std::numeric_limits<double>::infinity(), hmax = -std::numeric_limits<double>::infinity();
    };
    tbb::combinable<Stats> stats;
    std::atomic<size_t> rows_done{0};
    const int N = opt.samples;
    const double eps = 1e-7 * diag;
    tbb::parallel_for(tbb::blocked_range<int>(0, H, 1), [&](const tbb::blocked_range<int>& rows) {
      Stats& st = stats.local();
      for (int y = rows.begin(); y < rows.end(); ++y) {
        for (int x = 0; x < W; ++x) {
          const size_t idx = static_cast<size_t>(y) * W + x;
          const int t = owner[idx].t;
          if (t < 0) continue;
          const double ox = static_cast<double>(owner[idx].ku) * W, oy = static_cast<double>(owner[idx].kv) * H;
          const Raster& r = raster[static_cast<size_t>(t)];
          Accum a;
          for (int sy = 0; sy < N; ++sy)
            for (int sx = 0; sx < N; ++sx) {
              const double px = x + (sx + 0.5) / N - ox, py = y + (sy + 0.5) / N - oy;
              const double b1 = r.ax * px + r.bx * py + r.cx, b2 = r.ay * px + r.by * py + r.cy, b0 = 1 - b1 - b2;
              const auto& tri = lo.tris[static_cast<size_t>(t)];
              const auto& tn = lo.normals[static_cast<size_t>(t)];
              const Vec3d P = b0 * lo.points[tri[0]] + b1 * lo.points[tri[1]] + b2 * lo.points[tri[2]];
              Vec3d Nl = b0 * tn[0] + b1 * tn[1] + b2 * tn[2];
              const double nl = Nl.norm();
              if (!(nl > 0)) {
                ++a.misses;
                continue;
              }
              Nl /= nl;
              a.low_n += Nl, a.low_p += P;
              // The ray: from the cage point toward the low point (--cage), else from the low point pushed out by the cage
              // offset, inward along the normal; its first hit within max_front in front and max_rear behind.
              Vec3d o = P + rep.cage_offset * Nl, dir = -Nl;
              double front = rep.cage_offset;  // distance from o to P along dir
              if (opt.cage) {
                const auto& ct = cage.tris[static_cast<size_t>(t)];
                const Vec3d C = b0 * cage.points[ct[0]] + b1 * cage.points[ct[1]] + b2 * cage.points[ct[2]];
                const double len = (P - C).norm();
                if (len > 1e-12 * diag) o = C, dir = (P - C) / len, front = len;
                else o = P, front = 0;
              }
              RayHit h;
              if (!engine.nearest_hit(o, dir, 0, front + rep.max_rear, h) || front - h.t > rep.max_front) {
                ++a.misses;
                continue;
              }
              ++a.hits;
              a.h += dot(h.point - P, Nl);
              a.p += h.point;
              const auto& hn = hi.normals[static_cast<size_t>(h.triangle)];
              Vec3d Nh = (1 - h.b1 - h.b2) * hn[0] + h.b1 * hn[1] + h.b2 * hn[2];
              const double hl = Nh.norm();
              Nh = hl > 0 ? Nh / hl : Nl;
              if (opt.tangent_space && (opt.maps & BakeNormal)) {
                // Solve [T B N] t = N_high for the frame the decoder interpolates (unnormalized N and T, B = sign N x T).
                const auto& tt = lo.tangents[static_cast<size_t>(t)];
                const Vec3d n_un = b0 * tn[0] + b1 * tn[1] + b2 * tn[2];
                const Vec3d tg = b0 * tt[0] + b1 * tt[1] + b2 * tt[2];
                const Vec3d bt = lo.sign[static_cast<size_t>(t)] * cross(n_un, tg);
                const double det = dot(tg, cross(bt, n_un));
                Vec3d ts(0, 0, 1);
                if (std::abs(det) > 1e-300 && std::isfinite(det)) {
                  ts = Vec3d(dot(Nh, cross(bt, n_un)), dot(tg, cross(Nh, n_un)), dot(tg, cross(bt, Nh))) / det;
                  const double tl = ts.norm();
                  ts = tl > 0 ? ts / tl : Vec3d(0, 0, 1);
                }
                if (!opt.green_up) ts[1] = -ts[1];
                a.n += ts;
              } else {
                a.n += Nh;
              }
              if ((opt.maps & BakeColor) && opt.high_map) {
                // The high mesh's texture at the hit's UV, filtered over one low texel's footprint carried onto the high
                // mesh's UVs: d(uv_high)/dx = grad(uv_high) . dP/dx on the hit triangle (dP/dx from the low triangle's texel map).
                const auto& ht = hi.tris[static_cast<size_t>(h.triangle)];
                const auto& hu = hi.uvs[static_cast<size_t>(h.triangle)];
                const double w[3] = {1 - h.b1 - h.b2, h.b1, h.b2};
                const Vec2d uvh = w[0] * hu[0] + w[1] * hu[1] + w[2] * hu[2];
                const Vec3d q0 = hi.points[ht[0]], e1 = hi.points[ht[1]] - q0, e2 = hi.points[ht[2]] - q0;
                const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det = g11 * g22 - g12 * g12;
                Footprint fp;
                if (det > 0) {
                  const Vec3d db1 = (g22 * e1 - g12 * e2) / det, db2 = (g11 * e2 - g12 * e1) / det;
                  const Vec2d d1 = hu[1] - hu[0], d2 = hu[2] - hu[0];
                  const Vec3d gu = d1[0] * db1 + d2[0] * db2, gv = d1[1] * db1 + d2[1] * db2;
                  const Vec3d dPdx = r.ax * (lo.points[tri[1]] - lo.points[tri[0]]) + r.ay * (lo.points[tri[2]] - lo.points[tri[0]]);
                  const Vec3d dPdy = r.bx * (lo.points[tri[1]] - lo.points[tri[0]]) + r.by * (lo.points[tri[2]] - lo.points[tri[0]]);
                  fp.dudx = dot(gu, dPdx) / N, fp.dvdx = dot(gv, dPdx) / N, fp.dudy = dot(gu, dPdy) / N, fp.dvdy = dot(gv, dPdy) / N;
                }
                float texel_px[4] = {1, 1, 1, 1};
                opt.high_map->lookup(opt.high_map_filter, uvh[0], uvh[1], fp, texel_px);
                const int ch = opt.high_map->channels();
                if (ch >= 3) a.c += Vec3d(texel_px[0], texel_px[1], texel_px[2]);
                else a.c += Vec3d(texel_px[0], texel_px[0], texel_px[0]);
                a.alpha += ch == 4 ? texel_px[3] : ch == 2 ? texel_px[1] : 1.0;
              } else if (opt.maps & BakeColor) {
                const auto& hc = hi.colors[static_cast<size_t>(h.triangle)];
                const double w[3] = {1 - h.b1 - h.b2, h.b1, h.b2};
                for (int i = 0; i < 3; ++i) {
                  a.c += w[i] * Vec3d(hc[i][0], hc[i][1], hc[i][2]) / 255.0;
                  a.alpha += w[i] * hc[i][3] / 255.0;
                }
              }
              if (opt.maps & BakeAO) {
                // Cosine-weighted hemisphere about the high normal: a Hammersley set rotated per texel (deterministic).
                const auto& ht = hi.tris[static_cast<size_t>(h.triangle)];
                Vec3d g = cross(hi.points[ht[1]] - hi.points[ht[0]], hi.points[ht[2]] - hi.points[ht[0]]);
                g = g.norm() > 0 ? g / g.norm() : Nh;
                if (dot(g, Nh) < 0) g = -g;
                const Vec3d start = h.point + eps * g;
                const Vec3d e1 = (std::abs(Nh[0]) < 0.9 ? cross(Nh, Vec3d(1, 0, 0)) : cross(Nh, Vec3d(0, 1, 0))).normalized();
                const Vec3d e2 = cross(Nh, e1);
                const double rot_u = hash01(opt.seed * 0x9E3779B97F4A7C15ULL + idx * 131 + static_cast<uint64_t>(sy * N + sx));
                const double rot_v = hash01(opt.seed * 0xC2B2AE3D27D4EB4FULL + idx * 137 + static_cast<uint64_t>(sy * N + sx));
                int open = 0;
                for (int k = 0; k < opt.ao_rays; ++k) {
                  double u = (k + 0.5) / opt.ao_rays + rot_u, v = radical_inverse(static_cast<uint32_t>(k)) + rot_v;
                  u -= std::floor(u), v -= std::floor(v);
                  const double rr = std::sqrt(u), phi = 2 * M_PI * v;
                  Vec3d d = rr * std::cos(phi) * e1 + rr * std::sin(phi) * e2 + std::sqrt(std::max(0.0, 1 - u)) * Nh;
                  // A direction of the interpolated normal's hemisphere below the triangle's own plane would enter the
                  // surface at once (every ray near the horizon of a coarse convex mesh): mirrored above the plane.
                  const double below = dot(d, g);
                  if (below < 0) d -= 2 * below * g;
                  RayHit oh;
                  open += !engine.nearest_hit(start, d, 0, rep.ao_distance, oh);
                }
                a.ao += static_cast<double>(open) / opt.ao_rays;
              }
            }
          // Hits averaged; a texel of the layout without a hit keeps the low mesh's own values (height 0, its normal and
          // point, AO 1, white).
          filled[idx] = 1;
          ++st.covered;
          if (a.hits == 0) {
            ++st.misses;
            const Vec3d n = opt.tangent_space ? Vec3d(0, 0, 1) : a.low_n.norm() > 0 ? a.low_n / a.low_n.norm() : Vec3d(0, 0, 1);
            const Vec3d p = a.low_p / std::max(1, a.misses);
            if (in)
              for (int c = 0; c < 3; ++c) in->texels[idx * 3 + c] = static_cast<float>(0.5 * n[c] + 0.5);
            if (ip)
              for (int c = 0; c < 3; ++c) ip->texels[idx * 3 + c] = static_cast<float>(p[c]);
            if (ia) ia->texels[idx] = 1.0f;
            if (ic)
              for (int c = 0; c < 4; ++c) ic->texels[idx * 4 + c] = 1.0f;
            continue;
          }
          ++st.hits;
          const double k = 1.0 / a.hits;
          if (ih) ih->texels[idx] = static_cast<float>(a.h * k);
          st.hmin = std::min(st.hmin, a.h * k), st.hmax = std::max(st.hmax, a.h * k);
          if (in) {
            const Vec3d n = a.n.norm() > 0 ? a.n / a.n.norm() : Vec3d(0, 0, 1);
            for (int c = 0; c < 3; ++c) in->texels[idx * 3 + c] = static_cast<float>(0.5 * n[c] + 0.5);
          }
          if (ip)
            for (int c = 0; c < 3; ++c) ip->texels[idx * 3 + c] = static_cast<float>(a.p[c] * k);
          if (ia) ia->texels[idx] = static_cast<float>(a.ao * k);
          if (ic) {
            for (int c = 0; c < 3; ++c) ic->texels[idx * 4 + c] = static_cast<float>(a.c[c] * k);
            ic->texels[idx * 4 + 3] = static_cast<float>(a.alpha * k);
          }
        }
        const size_t done = ++rows_done;
        if (opt.progress && done % 16 == 0) opt.progress(done, static_cast<size_t>(H));
      }
    });
    double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin;
    stats.combine_each([&](const Stats& st) {
      rep.texels_covered += st.covered, rep.hits += st.hits, rep.misses += st.misses;
      hmin = std::min(hmin, st.hmin), hmax = std::max(hmax, st.hmax);
    });
    all_hmin = std::min(all_hmin, hmin), all_hmax = std::max(all_hmax, hmax);
    // Gutter: each pass fills empty texels next to filled ones with the mean of their filled neighbours (normals
    // renormalized after decoding); across the map's edge along a wrapped axis.
    const auto neighbour = [&](int xx, int yy) -> long {
      if (opt.wrap.u) xx = (xx + W) % W;
      if (opt.wrap.v) yy = (yy + H) % H;
      return xx < 0 || yy < 0 || xx >= W || yy >= H ? -1 : static_cast<long>(yy) * W + xx;
    };
    for (int pass = 0; pass < opt.gutter; ++pass) {
      std::vector<size_t> add;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const size_t idx = static_cast<size_t>(y) * W + x;
          if (filled[idx]) continue;
          bool any = false;
          for (int dy = -1; dy <= 1 && !any; ++dy)
            for (int dx = -1; dx <= 1 && !any; ++dx) {
              const long j = neighbour(x + dx, y + dy);
              any = j >= 0 && filled[static_cast<size_t>(j)];
            }
          if (any) add.push_back(idx);
        }
      if (add.empty()) break;
      for (auto& [name, im] : out) {
        const int C = im.channels;
        std::vector<float> vals(add.size() * static_cast<size_t>(C), 0.0f);
        for (size_t a = 0; a < add.size(); ++a) {
          const int x = static_cast<int>(add[a] % W), y = static_cast<int>(add[a] / W);
          int n = 0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const long jj = neighbour(x + dx, y + dy);
              if (jj < 0 || !filled[static_cast<size_t>(jj)]) continue;
              const size_t j = static_cast<size_t>(jj);
              for (int c = 0; c < C; ++c) vals[a * C + c] += im.texels[j * C + c];
              ++n;
            }
          for (int c = 0; c < C; ++c) vals[a * C + c] /= static_cast<float>(n);
          if (name == "normal") {
            Vec3d v(2.0 * vals[a * C] - 1, 2.0 * vals[a * C + 1] - 1, 2.0 * vals[a * C + 2] - 1);
            v = v.norm() > 0 ? v / v.norm() : Vec3d(0, 0, 1);
            for (int c = 0; c < 3; ++c) vals[a * C + c] = static_cast<float>(0.5 * v[c] + 0.5);
          }
        }
        for (size_t a = 0; a < add.size(); ++a)
          for (int c = 0; c < C; ++c) im.texels[add[a] * C + c] = vals[a * C + c];
      }
      for (size_t idx : add) filled[idx] = 1;
      rep.texels_dilated += add.size();
    }
  for (auto& [name, im] : out) all[single ? name : name + "." + std::to_string(tile)] = std::move(im);
  }
  rep.height_min = rep.hits ? all_hmin : 0, rep.height_max = rep.hits ? all_hmax : 0;
  if (opt.progress) opt.progress(static_cast<size_t>(H), static_cast<size_t>(H));
  return all;
}

}  // namespace texmap
