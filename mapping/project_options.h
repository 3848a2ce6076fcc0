// Options and report of the two-stage mapping (u, v) = S(O(p)) over a mesh.
#pragma once

#include "mapping/surfaces/box.h"
#include "mapping/surfaces/cylinder.h"
#include "mapping/surfaces/plane.h"
#include "mapping/surfaces/sphere.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <variant>

namespace texmap {

enum class SurfaceKind { Plane, Cylinder, Sphere, Box };
enum class Via { Normal, Centroid, Surface };
enum class OnMiss { Surface, Error, Keep };
enum class NormalSource { Input, Angle, Area, Face };

const char* to_string(SurfaceKind k);
const char* to_string(Via v);

struct ProjectOptions {
  SurfaceKind onto = SurfaceKind::Sphere;
  Via via = Via::Surface;
  std::optional<Vec3d> center;                 // sphere centre, cylinder base centre, plane origin, box centre
  Vec3d axis{0, 0, 1};
  bool axis_auto = false;                      // --axis auto: the principal axis of the surface (principal_axis())
  Vec3d ref{1, 0, 0};
  std::optional<double> radius, height;
  std::optional<std::array<double, 4>> bounds;  // plane: ul, ur, vl, vr in object units
  std::optional<Vec3d> centroid;               // for --via centroid (default: the mesh's centroid)
  std::optional<std::array<double, 2>> theta_deg, phi_deg;  // sphere part, degrees
  NormalSource normals = NormalSource::Input;
  OnMiss on_miss = OnMiss::Surface;
  double max_uv_error = 0;                     // 0: no refinement
  size_t max_faces = 20000000;                 // refinement stops at this many faces
  int max_rounds = 40;                         // refinement rounds at most (--max-rounds)
  std::function<void(int round, size_t faces)> progress;  // called after every refinement round (may be empty)
};

using Surface = std::variant<PlaneSurface, CylinderSurface, SphereSurface, BoxSurface>;

struct ProjectReport {
  Surface surface;             // the fitted surface, every value pinned
  Vec3d centroid{0, 0, 0};
  bool centroid_is_volume = false;
  std::string normals_used;    // "input", "input (per corner)", "angle", "area", "face"
  size_t samples = 0;          // points projected (vertices, or corners where normals are per corner)
  size_t corners = 0;
  size_t misses = 0;           // O-mapping found no intersection (counted whatever --on-miss did)
  size_t misses_mapped_by_surface = 0;  // of those, mapped along the surface's normal (--on-miss surface)
  size_t outside = 0;          // corners whose (u, v) lies outside [0,1]^2 (outside the part / the bounds)
  size_t pole_corners = 0;     // corners with no defined angle (pole, axis), given the mean u of their face
  size_t seam_faces = 0;       // faces whose corners were unwrapped across the periodic seam
  size_t axis_faces_split = 0; // faces around the axis (no corner on it) split at the axis point, which became a pole
  size_t hole_tags_dropped = 0;
  size_t box_faces_outside_cell = 0;  // box: faces with a corner outside their side's cell (--via normal, centroid) // subdivision hole tags dropped because splitting renumbered the faces
  size_t zero_normals = 0;     // samples with a zero normal under --via normal (treated as misses)
  // --max-uv-error
  size_t faces_before = 0, faces_after = 0;
  int refine_rounds = 0;
  double max_uv_error = 0;     // largest remaining error of linear interpolation (UV units), when measured
  bool refine_capped = false;  // stopped by max_faces or max_rounds before reaching the tolerance
  std::string stop_reason;     // "tolerance reached", "face limit" (max_faces), "round limit" (max_rounds); "" if no refinement
};

}  // namespace texmap
