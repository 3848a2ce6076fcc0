#include "patch_set.h"

#include "mapping/patch/bfr_types.h"

#include <cmath>

namespace texmap {

namespace Bfr = OpenSubdiv::Bfr;

const char* to_string(PatchScheme s) {
  switch (s) {
    case PatchScheme::Catmark: return "catmark";
    case PatchScheme::Loop: return "loop";
    case PatchScheme::Bilinear: return "bilinear";
  }
  return "?";
}

Vec3d LimitSample::unit_normal() const {
  const Vec3d n = cross(Du, Dv);
  const double l = n.norm();
  return (l > 0 && std::isfinite(l)) ? n / l : Vec3d(0, 0, 0);
}


void domain_corner(PatchScheme scheme, int face_size, int k, double st[2]) {
  parameterization(scheme, face_size).GetVertexCoord(k, st);
}

}  // namespace texmap
