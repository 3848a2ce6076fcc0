#include "frame.h"

#include "mesh/diagnostics.h"

#include <cmath>

namespace texmap {

Frame make_frame(const Vec3d& center, const Vec3d& axis, const Vec3d& ref) {
  const double la = axis.norm();
  if (!(la > 0) || !std::isfinite(la)) throw UsageError(field("ProjectOptions::axis") + " must be a non-zero finite vector");
  Frame f;
  f.c = center;
  f.a = axis / la;
  const double lr0 = ref.norm();
  if (!(lr0 > 0) || !std::isfinite(lr0)) throw UsageError(field("ProjectOptions::ref") + " must be a non-zero finite vector");
  const Vec3d r = ref / lr0 - dot(ref / lr0, f.a) * f.a;
  const double lr = r.norm();
  if (lr < 1e-9) throw UsageError(field("ProjectOptions::ref") + " is parallel to " + field("ProjectOptions::axis") + "; give a reference direction across the axis");
  f.r = r / lr;
  f.s = cross(f.a, f.r);
  return f;
}

}  // namespace texmap
