#include "patch_set.h"

#include <opensubdiv/bfr/parameterization.h>

#include <cmath>

namespace texmap {

namespace Bfr = OpenSubdiv::Bfr;
namespace Sdc = OpenSubdiv::Sdc;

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

static Bfr::Parameterization parameterization(PatchScheme scheme, int n) {
  const Sdc::SchemeType t = scheme == PatchScheme::Loop       ? Sdc::SCHEME_LOOP
                            : scheme == PatchScheme::Bilinear ? Sdc::SCHEME_BILINEAR
                                                              : Sdc::SCHEME_CATMARK;
  return Bfr::Parameterization(t, n);
}

void domain_corner(PatchScheme scheme, int face_size, int k, double st[2]) {
  parameterization(scheme, face_size).GetVertexCoord(k, st);
}

}  // namespace texmap
