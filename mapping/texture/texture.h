// Texture lookup with anti-aliasing (seed: "Texture Mapping and Anti-Aliasing"): one map, its wrap modes, and the
// filters nearest, bilinear, trilinear mip-map, summed-area table and EWA (direct convolution with an elliptical
// Gaussian). The pyramid and the table are built on first use (thread-safe) and kept.
//
// A footprint is the pixel's parallelogram in texture space: centred at (u, v), spanned by the UV derivatives
// (du/dx, dv/dx) and (du/dy, dv/dy) of one pixel step, as pbrt-v4 and OpenImageIO take them.
#pragma once

#include "image.h"
#include "mip_pyramid.h"
#include "summed_area_table.h"
#include "wrap.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace texmap {

enum class Filter { Nearest, Bilinear, Trilinear, SAT, EWA };

// "nearest", "bilinear", "trilinear", "sat", "ewa"; throws UsageError otherwise.
Filter filter_from_string(const std::string& s);
const char* to_string(Filter f);

struct Footprint {
  double dudx = 0, dvdx = 0, dudy = 0, dvdy = 0;
};

class Texture {
 public:
  explicit Texture(Image img, WrapMode wrap = {});
  // UDIM tiles (mesh/udim.h): a lookup at (u, v) goes to tile 1001 + floor(u) + 10 floor(v), at (u, v) inside it,
  // each tile clamped at its edges so no filter blends across tiles; a tile not given reads `missing` in every
  // channel. Every tile must have the same channel count. width()/height() are the first tile's.
  Texture(std::vector<std::pair<int, Image>> tiles, float missing);
  bool tiled() const { return !tiles_.empty(); }
  const std::vector<int>& tile_ids() const { return tile_ids_; }

  int width() const { return base_.width; }
  int height() const { return base_.height; }
  int channels() const { return base_.channels; }
  WrapMode wrap() const { return wrap_; }
  double max_anisotropy = 16;   // EWA: longer axis at most this many times the shorter (the shorter is widened)
  double ewa_texels = 16;       // EWA: texels the ellipse should cover on its pyramid level (see ewa())

  // The filtered value at (u, v) over the footprint, one float per channel into out.
  void lookup(Filter f, double u, double v, const Footprint& fp, float* out) const;
  // The filters one by one (an untiled texture only; lookup() dispatches a tiled one to its tiles).

  void nearest(double u, double v, float* out) const;
  void bilinear(int level, double u, double v, float* out) const;
  void trilinear(double u, double v, const Footprint& fp, float* out) const;
  // Box average of the bilinear reconstruction over the footprint's bounding rectangle.
  void sat_box(double u, double v, const Footprint& fp, float* out) const;
  // Box average over the UV rectangle [u0, u1] x [v0, v1] (any size, across the seam as the wrap mode says).
  void box_average(double u0, double u1, double v0, double v1, float* out) const;
  void ewa(double u, double v, const Footprint& fp, float* out) const;

  const std::vector<Image>& pyramid() const;
  const SummedAreaTable& sat() const;
  const Image& image() const { return base_; }

 private:
  float texel(const Image& img, long x, long y, int c) const;
  void ewa_level(int level, double u, double v, double du0, double dv0, double du1, double dv1, float* out) const;

  Image base_;
  WrapMode wrap_;
  std::vector<int> tile_ids_;                     // ascending
  std::vector<std::unique_ptr<Texture>> tiles_;  // one per id
  float missing_ = 0;
  mutable std::once_flag pyramid_once_, sat_once_;
  mutable std::vector<Image> pyramid_;
  mutable SummedAreaTable sat_;
};

}  // namespace texmap
