// Auto-fit: the intermediate surface that just encloses the mesh, from the options given (the frame and any
// pinned values) and the mesh for the rest.
#pragma once

#include "mapping/project/project_report.h"

#include <optional>

namespace texmap {

// The principal axis of the mesh's surface: the eigenvector of the largest eigenvalue of the area-weighted second
// moment of the surface about its area centroid (exact over each triangle of each face's fan). Its sign is fixed so
// that its largest component (by magnitude; the first of equal ones) is positive: a Y-up scan gets +Y.
Vec3d principal_axis(const PolyMesh& om);

// Throws UsageError for inconsistent options (zero radius, empty bounds, bad angle ranges). resolution: the mesh's
// coordinate_resolution when the caller has it already (computed here when the fit needs it and it is not given).
Surface fit_surface(const PolyMesh& om, const ProjectOptions& opt, const Vec3d& centroid,
                    std::optional<double> resolution = std::nullopt);

// The resolution of the input's coordinates: the spacing of the grid its numbers lie on (1e-6 for a file written with
// 6 decimals, float's ulp for float32 data), read from the numbers themselves.
double coordinate_resolution(const PolyMesh& om);

}  // namespace texmap
