// Lat-long (equirectangular) conventions: direction <-> (u, v), v = 0 at the bottom row (texmap's convention).
//   blender  Z up:  u = 0.5 - atan2(y, x) / 2pi,                v = 1 - acos(z) / pi        (v = 1 at the top row)
//   oiio     Z up:  s = atan2(y, x) / 2pi + 0.5,                t = 0.5 - atan2(z, hypot(x, y)) / pi, t = 0 at the top
//                   row, so u = s, v = 1 - t
//   openexr  Y up:  longitude atan2(x, z) (0 along +Z, pi/2 along +X), latitude asin(y); the left column is longitude
//                   +pi and the top row latitude +pi/2: u = 0.5 - longitude / 2pi, v = 0.5 + latitude / pi
#pragma once

#include "mesh/mesh.h"

#include <string>

namespace texmap {

enum class LatLongConvention { Blender, OIIO, OpenEXR };

LatLongConvention latlong_from_string(const std::string& s);  // UsageError otherwise
const char* to_string(LatLongConvention c);

// (u, v) of a unit direction; *pole is set when the direction is along the up axis (u is then meaningless).
Vec2d latlong_uv(const Vec3d& d, LatLongConvention c, bool* pole = nullptr);
// The unit direction of (u, v).
Vec3d latlong_dir(const Vec2d& uv, LatLongConvention c);
// The up axis of a convention (+z or +y).
Vec3d latlong_up(LatLongConvention c);

}  // namespace texmap
