// An environment map: lat-long (in one of the named conventions) or a cube map, looked up by direction with a cone
// footprint (full angle, radians).
#pragma once

#include "mapping/envmap/cube_map.h"
#include "mapping/envmap/latlong.h"

#include <memory>
#include <string>

namespace texmap {

enum class EnvLayout { LatLong, CrossH, CrossV, Strip, Auto };
EnvLayout env_layout_from_string(const std::string& s);

class Environment {
 public:
  // `layout` Auto: 2:1 is lat-long, else a cube layout by aspect ratio.
  Environment(Image img, EnvLayout layout, LatLongConvention conv, const std::string& file);
  bool is_latlong() const { return static_cast<bool>(latlong_); }
  EnvLayout layout() const { return layout_; }
  int channels() const;
  LatLongConvention convention() const { return conv_; }
  // Lat-long: the footprint is the cone's width in v and, in u, stretched by 1/sin(polar angle) (clamped to the
  // whole map at the pole); u wraps periodically.
  void lookup(const Vec3d& d, double cone, Filter f, float* out) const;

 private:
  LatLongConvention conv_;
  EnvLayout layout_;
  std::unique_ptr<Texture> latlong_;
  std::unique_ptr<CubeMap> cube_;
};

}  // namespace texmap
