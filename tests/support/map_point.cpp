#include "map_point.h"

#include "mapping/project/o_mapping.h"

#include <variant>

namespace texmap {

bool map_point(const Surface& s, Via via, const Vec3d& p, const Vec3d& n, const Vec3d& centroid, int side, SurfaceUV& out) {
  return std::visit(
      [&](const auto& x) {
        SurfacePoint q;
        double dist = 0;
        return map_exact(x, x.frame.local(centroid), via, p, n, FaceContext{side, -1}, q, out, dist);
      },
      s);
}

}  // namespace texmap
