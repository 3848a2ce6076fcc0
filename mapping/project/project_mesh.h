// The two-stage mapping over a mesh: every corner gets (u, v) = S(O(p)), with the periodic seam unwrapped per face
// from the angles themselves, poles and axis points given their face's mean u, misses handled as asked, and,
// with --max-uv-error, faces split on their own plane until linear interpolation is within the tolerance.
#pragma once

#include "mapping/project/project_report.h"

namespace texmap {

// Assigns corner UVs to `mesh` (replacing any it had) and returns what was done. With opt.max_uv_error > 0 the
// mesh may gain vertices and faces (on the original faces' planes; attributes interpolated).
// Throws MeshError for --on-miss error, UsageError for bad options.
ProjectReport project_mesh(Mesh& mesh, const ProjectOptions& opt);

}  // namespace texmap
