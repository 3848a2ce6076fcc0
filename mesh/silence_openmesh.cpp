#include "silence_openmesh.h"

#include <OpenMesh/Core/System/omstream.hh>

namespace texmap {
void silence_openmesh() {
  omlog().disable();
  omout().disable();
  omerr().disable();
}
}  // namespace texmap
