#include "texture.h"

#include "mesh/diagnostics.h"
#include "mesh/udim.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace texmap {

Wrap wrap_from_string(const std::string& s) {
  if (s == "periodic") return Wrap::Periodic;
  if (s == "clamp") return Wrap::Clamp;
  if (s == "mirror") return Wrap::Mirror;
  if (s == "black") return Wrap::Black;
  throw UsageError("unknown wrap mode '" + s + "' (periodic, clamp, mirror, black)");
}
const char* to_string(Wrap w) {
  switch (w) {
    case Wrap::Periodic: return "periodic";
    case Wrap::Clamp: return "clamp";
    case Wrap::Mirror: return "mirror";
    case Wrap::Black: return "black";
  }
  return "?";
}
Filter filter_from_string(const std::string& s) {
  if (s == "nearest") return Filter::Nearest;
  if (s == "bilinear") return Filter::Bilinear;
  if (s == "trilinear") return Filter::Trilinear;
  if (s == "sat") return Filter::SAT;
  if (s == "ewa") return Filter::EWA;
  throw UsageError("unknown filter '" + s + "' (nearest, bilinear, trilinear, sat, ewa)");
}
const char* to_string(Filter f) {
  switch (f) {
    case Filter::Nearest: return "nearest";
    case Filter::Bilinear: return "bilinear";
    case Filter::Trilinear: return "trilinear";
    case Filter::SAT: return "sat";
    case Filter::EWA: return "ewa";
  }
  return "?";
}

Texture::Texture(Image img, WrapMode wrap) : base_(std::move(img)), wrap_(wrap) {
  if (base_.width <= 0 || base_.height <= 0 || base_.channels <= 0 || base_.channels > 4)
    throw UsageError("a texture needs at least one texel and 1 to 4 channels");
}

const std::vector<Image>& Texture::pyramid() const {
  std::call_once(pyramid_once_, [this] { pyramid_ = build_pyramid(base_); });
  return pyramid_;
}
const SummedAreaTable& Texture::sat() const {
  std::call_once(sat_once_, [this] { sat_ = SummedAreaTable(base_); });
  return sat_;
}

float Texture::texel(const Image& img, long x, long y, int c) const {
  const long xi = wrap_index(x, img.width, wrap_.u), yi = wrap_index(y, img.height, wrap_.v);
  if (xi < 0 || yi < 0) return 0.f;
  return img.at(static_cast<int>(xi), static_cast<int>(yi), c);
}

void Texture::nearest(double u, double v, float* out) const {
  const long x = static_cast<long>(std::floor(u * base_.width)), y = static_cast<long>(std::floor(v * base_.height));
  for (int c = 0; c < base_.channels; ++c) out[c] = texel(base_, x, y, c);
}

void Texture::bilinear(int level, double u, double v, float* out) const {
  const Image& img = level == 0 ? base_ : pyramid()[level];
  // Texel centres at (i + 0.5) / n.
  const double x = u * img.width - 0.5, y = v * img.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const long x0 = static_cast<long>(fx), y0 = static_cast<long>(fy);
  const double tx = x - fx, ty = y - fy;
  for (int c = 0; c < img.channels; ++c) {
    const double a = texel(img, x0, y0, c), b = texel(img, x0 + 1, y0, c), d = texel(img, x0, y0 + 1, c),
                 e = texel(img, x0 + 1, y0 + 1, c);
    out[c] = static_cast<float>((1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * d + tx * e));
  }
}

void Texture::trilinear(double u, double v, const Footprint& fp, float* out) const {
  // Width in texels of the footprint's bounding box, larger side; level d = log2(width).
  const double wu = (std::abs(fp.dudx) + std::abs(fp.dudy)) * base_.width;
  const double wv = (std::abs(fp.dvdx) + std::abs(fp.dvdy)) * base_.height;
  const double width = std::max(wu, wv);
  const auto& levels = pyramid();
  const int last = static_cast<int>(levels.size()) - 1;
  if (!(width > 1)) return bilinear(0, u, v, out);
  const double d = std::min<double>(last, std::log2(width));
  const int l0 = static_cast<int>(std::floor(d));
  const double t = d - l0;
  if (l0 >= last) return bilinear(last, u, v, out);
  float a[4], b[4];
  bilinear(l0, u, v, a);
  bilinear(l0 + 1, u, v, b);
  for (int c = 0; c < base_.channels; ++c) out[c] = static_cast<float>((1 - t) * a[c] + t * b[c]);
}

void Texture::box_average(double u0, double u1, double v0, double v1, float* out) const {
  const double a = std::min(u0, u1) * base_.width, b = std::max(u0, u1) * base_.width;
  const double c = std::min(v0, v1) * base_.height, d = std::max(v0, v1) * base_.height;
  const double area = (b - a) * (d - c);
  if (!(area > 1e-12)) return bilinear(0, 0.5 * (u0 + u1), 0.5 * (v0 + v1), out);
  double s[4];
  sat().box_integral(a, b, c, d, wrap_, s);
  for (int k = 0; k < base_.channels; ++k) out[k] = static_cast<float>(s[k] / area);
}

void Texture::sat_box(double u, double v, const Footprint& fp, float* out) const {
  const double hu = 0.5 * (std::abs(fp.dudx) + std::abs(fp.dudy)), hv = 0.5 * (std::abs(fp.dvdx) + std::abs(fp.dvdy));
  // A side below a texel is widened to one texel: the box of the reconstruction is never narrower than a texel.
  const double mu = 0.5 / base_.width, mv = 0.5 / base_.height;
  box_average(u - std::max(hu, mu), u + std::max(hu, mu), v - std::max(hv, mv), v + std::max(hv, mv), out);
}

// ---- EWA (after pbrt-v4's MIPMap::EWA, with the Gaussian evaluated directly) ----
void Texture::ewa_level(int level, double u, double v, double du0, double dv0, double du1, double dv1, float* out) const {
  const auto& levels = pyramid();
  level = std::clamp(level, 0, static_cast<int>(levels.size()) - 1);
  const Image& img = levels[level];
  // To texel coordinates of this level (centres at integers).
  const double s = u * img.width - 0.5, t = v * img.height - 0.5;
  du0 *= img.width, du1 *= img.width, dv0 *= img.height, dv1 *= img.height;
  // Ellipse coefficients A x^2 + B x y + C y^2 = F of the footprint, plus a texel of reconstruction width.
  double A = dv0 * dv0 + dv1 * dv1 + 1, B = -2 * (du0 * dv0 + du1 * dv1), C = du0 * du0 + du1 * du1 + 1;
  const double invF = 1 / (A * C - B * B * 0.25);
  A *= invF, B *= invF, C *= invF;
  const double det = -B * B + 4 * A * C, invDet = 1 / det;
  const double vSqrt = std::sqrt(A * det);
  const long t0 = static_cast<long>(std::ceil(t - 2 * invDet * vSqrt)), t1 = static_cast<long>(std::floor(t + 2 * invDet * vSqrt));
  // Gaussian exp(-2 r^2) - exp(-2), truncated at r^2 = 1 (pbrt's choice), from a table: exp() per texel would cost
  // more than the rest of the loop.
  static const std::array<float, 1025> lut = [] {
    std::array<float, 1025> table{};
    for (int i = 0; i <= 1024; ++i) table[i] = static_cast<float>(std::exp(-2.0 * i / 1024.0) - std::exp(-2.0));
    return table;
  }();
  double sum[4] = {0, 0, 0, 0}, wsum = 0;
  const int ch = img.channels;
  for (long it = t0; it <= t1; ++it) {
    const double tt = it - t;
    // The texels of this row inside the ellipse: A ss^2 + (B tt) ss + (C tt^2 - 1) < 0.
    const double bq = B * tt, cq = C * tt * tt - 1;
    const double disc = bq * bq - 4 * A * cq;
    if (!(disc > 0)) continue;
    const double sq = std::sqrt(disc);
    const long is0 = static_cast<long>(std::ceil(s + (-bq - sq) / (2 * A)));
    const long is1 = static_cast<long>(std::floor(s + (-bq + sq) / (2 * A)));
    const long yi = wrap_index(it, img.height, wrap_.v);
    if (yi < 0) continue;
    const float* row = img.texels.data() + static_cast<size_t>(yi) * img.width * ch;
    const bool inside = is0 >= 0 && is1 < img.width;
    for (long is = is0; is <= is1; ++is) {
      const double ss = is - s;
      const double r2 = A * ss * ss + bq * ss + C * tt * tt;
      if (!(r2 < 1)) continue;
      const double w = lut[static_cast<int>(std::max(0.0, r2) * 1024)];
      const long xi = inside ? is : wrap_index(is, img.width, wrap_.u);
      wsum += w;
      if (xi < 0) continue;  // black
      const float* px = row + xi * ch;
      for (int c = 0; c < ch; ++c) sum[c] += w * px[c];
    }
  }
  for (int c = 0; c < img.channels; ++c) out[c] = static_cast<float>(wsum > 0 ? sum[c] / wsum : 0);
}

void Texture::ewa(double u, double v, const Footprint& fp, float* out) const {
  double du0 = fp.dudx, dv0 = fp.dvdx, du1 = fp.dudy, dv1 = fp.dvdy;
  if (du0 * du0 + dv0 * dv0 < du1 * du1 + dv1 * dv1) std::swap(du0, du1), std::swap(dv0, dv1);
  // Lengths in texels of level 0 (an isotropic measure: the larger side of the map).
  const double res = std::max(base_.width, base_.height);
  const double longer = std::hypot(du0, dv0) * res;
  double shorter = std::hypot(du1, dv1) * res;
  if (shorter * max_anisotropy < longer && shorter > 0) {
    // Clamp the eccentricity by widening the minor axis (pbrt-v4).
    const double scale = longer / (shorter * max_anisotropy);
    du1 *= scale, dv1 *= scale;
    shorter *= scale;
  }
  if (!(shorter > 0) || !(longer > 0)) return bilinear(0, u, v, out);
  const int nlevels = static_cast<int>(pyramid().size());
  // The pyramid level: pbrt-v4 takes the one where the minor axis spans one texel, which leaves a nearly isotropic
  // ellipse only a few coarse texels (measured: 0.10 of the map's deviation from the exact elliptical Gaussian on
  // 4-texel footprints). Here the level is the coarser of that one and the one where the ellipse covers about
  // ewa_texels texels (pi a b / 4^level = ewa_texels), so round footprints get enough texels and long thin ones
  // do not get more than pbrt gives them.
  const double by_area = 0.5 * std::log2(M_PI * longer * shorter / ewa_texels);
  const double lod = std::max(0.0, std::min(std::log2(shorter), by_area));
  const int l0 = static_cast<int>(std::floor(lod));
  if (l0 >= nlevels - 1) return bilinear(nlevels - 1, u, v, out);
  const double t = lod - l0;
  float a[4], b[4];
  ewa_level(l0, u, v, du0, dv0, du1, dv1, a);
  if (t == 0) {
    std::copy_n(a, base_.channels, out);
    return;
  }
  ewa_level(l0 + 1, u, v, du0, dv0, du1, dv1, b);
  for (int c = 0; c < base_.channels; ++c) out[c] = static_cast<float>((1 - t) * a[c] + t * b[c]);
}

Texture::Texture(std::vector<std::pair<int, Image>> tiles, float missing) : missing_(missing) {
  if (tiles.empty()) throw UsageError("a tiled texture needs at least one tile");
  std::sort(tiles.begin(), tiles.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const int channels = tiles.front().second.channels;
  base_.width = tiles.front().second.width, base_.height = tiles.front().second.height, base_.channels = channels;
  wrap_ = WrapMode{Wrap::Clamp, Wrap::Clamp};
  for (auto& [id, img] : tiles) {
    if (!tile_ids_.empty() && tile_ids_.back() == id) throw UsageError("UDIM tile " + std::to_string(id) + " given twice");
    if (img.channels != channels)
      throw UsageError("UDIM tile " + std::to_string(id) + " has " + std::to_string(img.channels) + " channels, tile " +
                       std::to_string(tile_ids_.empty() ? id : tile_ids_.front()) + " has " + std::to_string(channels));
    tile_ids_.push_back(id);
    tiles_.push_back(std::make_unique<Texture>(std::move(img), WrapMode{Wrap::Clamp, Wrap::Clamp}));
  }
}

void Texture::lookup(Filter f, double u, double v, const Footprint& fp, float* out) const {
  if (!tiles_.empty()) {
    const double fu = std::floor(u), fv = std::floor(v);
    const int id = udim_tile(u, v);
    const auto it = std::lower_bound(tile_ids_.begin(), tile_ids_.end(), id);
    if (id < 0 || it == tile_ids_.end() || *it != id) {
      for (int c = 0; c < base_.channels; ++c) out[c] = missing_;
      return;
    }
    return tiles_[static_cast<size_t>(it - tile_ids_.begin())]->lookup(f, u - fu, v - fv, fp, out);
  }
  switch (f) {
    case Filter::Nearest: return nearest(u, v, out);
    case Filter::Bilinear: return bilinear(0, u, v, out);
    case Filter::Trilinear: return trilinear(u, v, fp, out);
    case Filter::SAT: return sat_box(u, v, fp, out);
    case Filter::EWA: return ewa(u, v, fp, out);
  }
}

}  // namespace texmap
