#include "latlong.h"

#include "mesh/diagnostics.h"

#include <cmath>

namespace texmap {

// A unit direction within this angle of the up axis has an azimuth made of rounding noise (normals summed from
// rounded positions carry ~1e-15): it counts as the pole, whose u comes from the face's other corners.
constexpr double kPoleEps = 1e-12;

LatLongConvention latlong_from_string(const std::string& s) {
  if (s == "blender") return LatLongConvention::Blender;
  if (s == "oiio") return LatLongConvention::OIIO;
  if (s == "openexr") return LatLongConvention::OpenEXR;
  throw UsageError("unknown lat-long convention '" + s + "' (blender, oiio, openexr)");
}
const char* to_string(LatLongConvention c) {
  switch (c) {
    case LatLongConvention::Blender: return "blender";
    case LatLongConvention::OIIO: return "oiio";
    case LatLongConvention::OpenEXR: return "openexr";
  }
  return "?";
}
Vec3d latlong_up(LatLongConvention c) { return c == LatLongConvention::OpenEXR ? Vec3d(0, 1, 0) : Vec3d(0, 0, 1); }

Vec2d latlong_uv(const Vec3d& d, LatLongConvention c, bool* pole) {
  switch (c) {
    case LatLongConvention::Blender: {
      const double rho = std::hypot(d[0], d[1]);
      if (pole) *pole = !(rho > kPoleEps);
      // acos(z) written as atan2(rho, z): accurate near the poles.
      return Vec2d(0.5 - std::atan2(d[1], d[0]) / (2 * M_PI), 1 - std::atan2(rho, d[2]) / M_PI);
    }
    case LatLongConvention::OIIO: {
      const double rho = std::hypot(d[0], d[1]);
      if (pole) *pole = !(rho > kPoleEps);
      const double s = std::atan2(d[1], d[0]) / (2 * M_PI) + 0.5, t = 0.5 - std::atan2(d[2], rho) / M_PI;
      return Vec2d(s, 1 - t);
    }
    case LatLongConvention::OpenEXR: {
      const double rho = std::hypot(d[0], d[2]);
      if (pole) *pole = !(rho > kPoleEps);
      const double lon = std::atan2(d[0], d[2]), lat = std::atan2(d[1], rho);
      return Vec2d(0.5 - lon / (2 * M_PI), 0.5 + lat / M_PI);
    }
  }
  return Vec2d(0, 0);
}

Vec3d latlong_dir(const Vec2d& uv, LatLongConvention c) {
  switch (c) {
    case LatLongConvention::Blender: {
      const double phi = 2 * M_PI * (0.5 - uv[0]), th = M_PI * (1 - uv[1]);
      return Vec3d(std::cos(phi) * std::sin(th), std::sin(phi) * std::sin(th), std::cos(th));
    }
    case LatLongConvention::OIIO: {
      const double phi = 2 * M_PI * (uv[0] - 0.5), lat = M_PI * (uv[1] - 0.5);
      return Vec3d(std::cos(phi) * std::cos(lat), std::sin(phi) * std::cos(lat), std::sin(lat));
    }
    case LatLongConvention::OpenEXR: {
      const double lon = 2 * M_PI * (0.5 - uv[0]), lat = M_PI * (uv[1] - 0.5);
      return Vec3d(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat));
    }
  }
  return Vec3d(0, 0, 1);
}

}  // namespace texmap
