// A right-handed orthonormal frame for intermediate surfaces: origin c, axis a (default +z), reference direction r
// (default +x) perpendicular to a, and s = a x r. Local coordinates of p: x = (p-c).r, y = (p-c).s, z = (p-c).a.
#pragma once

#include "mesh/mesh.h"

namespace texmap {

struct Frame {
  Vec3d c{0, 0, 0};
  Vec3d a{0, 0, 1};
  Vec3d r{1, 0, 0};
  Vec3d s{0, 1, 0};

  Vec3d local(const Vec3d& p) const {
    const Vec3d d = p - c;
    return Vec3d(dot(d, r), dot(d, s), dot(d, a));
  }
  Vec3d local_dir(const Vec3d& v) const { return Vec3d(dot(v, r), dot(v, s), dot(v, a)); }
  Vec3d world(const Vec3d& l) const { return c + l[0] * r + l[1] * s + l[2] * a; }
  Vec3d world_dir(const Vec3d& l) const { return l[0] * r + l[1] * s + l[2] * a; }
};

// Builds a frame from an axis and a reference direction. The reference is made perpendicular to the axis by
// removing its component along it; throws UsageError when the axis is zero or the reference is parallel to it.
Frame make_frame(const Vec3d& center, const Vec3d& axis, const Vec3d& ref);

}  // namespace texmap
