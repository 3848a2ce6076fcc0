#include "environment.h"

#include "mesh/diagnostics.h"

#include <cmath>

namespace texmap {

EnvLayout env_layout_from_string(const std::string& s) {
  if (s == "latlong") return EnvLayout::LatLong;
  if (s == "cross-h") return EnvLayout::CrossH;
  if (s == "cross-v") return EnvLayout::CrossV;
  if (s == "strip") return EnvLayout::Strip;
  if (s == "auto") return EnvLayout::Auto;
  throw UsageError("unknown layout '" + s + "' (latlong, cross-h, cross-v, strip, auto)");
}

Environment::Environment(Image img, EnvLayout layout, LatLongConvention conv, const std::string& file) : conv_(conv), layout_(layout) {
  if (layout_ == EnvLayout::Auto) {
    if (img.width == 2 * img.height) {
      layout_ = EnvLayout::LatLong;
    } else {
      const CubeLayout c = detect_cube_layout(img.width, img.height, file);
      layout_ = c == CubeLayout::CrossH ? EnvLayout::CrossH : c == CubeLayout::CrossV ? EnvLayout::CrossV : EnvLayout::Strip;
    }
  }
  if (layout_ == EnvLayout::LatLong) {
    latlong_ = std::make_unique<Texture>(std::move(img), WrapMode{Wrap::Periodic, Wrap::Clamp});
  } else {
    const CubeLayout c = layout_ == EnvLayout::CrossH ? CubeLayout::CrossH : layout_ == EnvLayout::CrossV ? CubeLayout::CrossV : CubeLayout::Strip;
    const int need_w = c == CubeLayout::CrossH ? 4 : c == CubeLayout::CrossV ? 3 : 6;
    const int need_h = c == CubeLayout::CrossH ? 3 : c == CubeLayout::CrossV ? 4 : 1;
    if (img.width * need_h != img.height * need_w)
      throw MeshError(file, std::string("a ") + to_string(c) + " cube map must be " + std::to_string(need_w) + ":" +
                                std::to_string(need_h) + ", this one is " + std::to_string(img.width) + " x " + std::to_string(img.height));
    cube_ = std::make_unique<CubeMap>(img, c);
  }
}

int Environment::channels() const { return latlong_ ? latlong_->channels() : cube_->channels(); }

void Environment::lookup(const Vec3d& d, double cone, Filter f, float* out) const {
  if (cube_) return cube_->lookup(d, cone, f, out);
  const double len = d.norm();
  if (!(len > 0)) {
    for (int c = 0; c < channels(); ++c) out[c] = 0;
    return;
  }
  const Vec3d w = d / len;
  const Vec2d uv = latlong_uv(w, conv_);
  // Polar angle from the up axis: the u footprint grows as 1 / sin of it, clamped to one full turn.
  const double s = std::max(0.0, std::sqrt(std::max(0.0, 1 - std::pow(dot(w, latlong_up(conv_)), 2))));
  const double dv = cone / M_PI;
  const double du = std::min(1.0, cone / (2 * M_PI) / std::max(s, 1e-9));
  latlong_->lookup(f, uv[0], uv[1], Footprint{du, 0, 0, dv}, out);
}

}  // namespace texmap
