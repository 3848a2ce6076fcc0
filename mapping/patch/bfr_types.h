// Internal (OpenSubdiv types): texmap's scheme as OpenSubdiv's, and the parameterization of a face.
#pragma once

#include "mapping/patch/patch_set.h"

#include <opensubdiv/bfr/parameterization.h>

namespace texmap {

inline OpenSubdiv::Sdc::SchemeType sdc_scheme(PatchScheme s) {
  namespace Sdc = OpenSubdiv::Sdc;
  return s == PatchScheme::Loop ? Sdc::SCHEME_LOOP : s == PatchScheme::Bilinear ? Sdc::SCHEME_BILINEAR : Sdc::SCHEME_CATMARK;
}

inline OpenSubdiv::Bfr::Parameterization parameterization(PatchScheme s, int face_size) {
  return OpenSubdiv::Bfr::Parameterization(sdc_scheme(s), face_size);
}

}  // namespace texmap
