// Auto-fit: the intermediate surface that just encloses the mesh, from the options given (the frame and any
// pinned values) and the mesh for the rest.
#pragma once

#include "mapping/project_options.h"

namespace texmap {

// Throws UsageError for inconsistent options (zero radius, empty bounds, bad angle ranges).
Surface fit_surface(const PolyMesh& om, const ProjectOptions& opt, const Vec3d& centroid);

}  // namespace texmap
