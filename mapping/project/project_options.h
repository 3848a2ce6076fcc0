// Options of the two-stage mapping (u, v) = S(O(p)) over a mesh. The surfaces themselves are in surfaces/ (the list
// in surfaces/registry.h); the report is in project_report.h.
#pragma once

#include "mapping/refine/refine_loop.h"
#include "mesh/mesh.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace texmap {

class MeshTarget;  // a mesh with UVs as the intermediate surface (surfaces/mesh_target.h)

enum class Via { Normal, Centroid, Surface };
enum class OnMiss { Surface, Error, Keep };
enum class NormalSource { Input, Angle, Area, Face };

const char* to_string(Via v);

struct ProjectOptions {
  std::string onto = "sphere";                 // a surface name of surfaces/registry.h: plane, cylinder, sphere, box, torus, mesh
  Via via = Via::Surface;
  std::optional<Vec3d> center;                 // sphere centre, cylinder base centre, plane origin, box and torus centre
  Vec3d axis{0, 0, 1};
  bool axis_auto = false;                      // --axis auto: the principal axis of the surface (principal_axis())
  Vec3d ref{1, 0, 0};
  std::optional<double> radius, height;        // radius: sphere, cylinder, torus (its core circle)
  std::optional<double> tube;                  // torus: the tube's radius
  std::optional<std::array<double, 4>> bounds;  // plane: ul, ur, vl, vr in object units
  std::optional<Vec3d> centroid;               // for --via centroid (default: the mesh's centroid)
  std::optional<std::array<double, 2>> theta_deg, phi_deg;  // sphere part, degrees
  std::shared_ptr<const MeshTarget> target;    // --onto mesh: the target with UVs
  double max_distance = 0;                     // --onto mesh: every query's reach (0: the target's bounding-box diagonal)
  bool split_target_seams = true;              // --onto mesh: cut faces along the target's seams (else extend and count)
  NormalSource normals = NormalSource::Input;
  OnMiss on_miss = OnMiss::Surface;
  double max_uv_error = 0;                     // 0: no refinement
  size_t max_faces = 20000000;                 // refinement stops at this many faces
  int max_rounds = kDefaultMaxRounds;          // refinement rounds at most (--max-rounds)
  std::function<void(int round, size_t faces)> progress;  // called after every refinement round (may be empty)
};

}  // namespace texmap
