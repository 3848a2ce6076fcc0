#include "projection_cli.h"

#include "mesh/diagnostics.h"
#include "cli_common.h"
#include "mapping/project/project_mesh.h"
#include "mapping/project/surfaces/mesh_target.h"
#include "parse_values.h"
#include "report_json.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

namespace texmap::cli {

void add_projection_options(CLI::App& sub, ProjectionCli& c, bool onto_required, bool with_max_faces) {
  name_fields(sub, {{"ProjectOptions::onto", "--onto"}, {"ProjectOptions::axis", "--axis"}, {"ProjectOptions::axis_auto", "--axis auto"},
                    {"ProjectOptions::ref", "--ref"}, {"ProjectOptions::radius", "--radius"}, {"ProjectOptions::height", "--height"},
                    {"ProjectOptions::bounds", "--bounds"}, {"ProjectOptions::theta_deg", "--theta"}, {"ProjectOptions::phi_deg", "--phi"},
                    {"ProjectOptions::on_miss", "--on-miss"}, {"ProjectOptions::tube", "--tube"},
                    {"ProjectOptions::target", "--target"}, {"ProjectOptions::max_distance", "--max-distance"}});
  CLI::Option* onto =
      sub.add_option("--onto", c.onto, "Intermediate surface: " + surface_names())->check(CLI::IsMember(surface_name_list()));
  if (onto_required) onto->required();
  sub.add_option("--via", c.via, "O-mapping")->capture_default_str()->check(CLI::IsMember({"normal", "centroid", "surface"}));
  sub.add_option("--center", c.center, "X,Y,Z: sphere centre, cylinder base centre, plane origin, box centre (default: fitted)");
  sub.add_option("--axis", c.axis,
                 "X,Y,Z: the surface's axis (plane normal); or 'auto': the principal axis of the mesh's surface (area-"
                 "weighted PCA, sign making its largest component positive: a Y-up scan gets 0,1,0); the axis chosen is "
                 "printed as --axis X,Y,Z")->capture_default_str();
  sub.add_option("--ref", c.ref, "X,Y,Z: reference direction, u = 0 (made perpendicular to the axis)")->capture_default_str();
  sub.add_option("--radius", c.radius, "Sphere or cylinder radius, object units (default: fitted)");
  sub.add_option("--height", c.height, "Cylinder height along the axis, object units (default: fitted)");
  sub.add_option("--tube", c.tube, "Torus tube radius, object units (default: just enclosing the mesh; --radius is the core circle's)");
  sub.add_option("--target", c.target, "--onto mesh: the mesh with UVs to transfer them from (a cage, a retopology)");
  sub.add_option("--max-distance", c.opt.max_distance,
                 "--onto mesh: the reach of every query, object units (default: the target's bounding-box diagonal); beyond it, a miss")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  sub.add_option("--target-seams", c.target_seams,
                 "--onto mesh: a face landing across a UV seam of the target is cut along it (split), or evaluated on one "
                 "side by that side's extension and counted (extend)")
      ->capture_default_str()->check(CLI::IsMember({"split", "extend"}));
  sub.add_option("--bounds", c.bounds, "UL:UR,VL:VR plane bounds in object units (default: the mesh's extent)");
  sub.add_option("--centroid", c.centroid, "X,Y,Z for --via centroid (default: volume centroid if closed, else area centroid)");
  sub.add_option("--theta", c.theta, "T0:T1 sphere part, degrees around the axis (default 0:360)");
  sub.add_option("--phi", c.phi, "F0:F1 sphere part, degrees from the +axis pole (default 0:180)");
  sub.add_option("--normals", c.normals, "Normals for --via normal: the input's (else angle-weighted), or computed")
      ->capture_default_str()->check(CLI::IsMember({"input", "angle", "area", "face"}));
  sub.add_option("--on-miss", c.on_miss, "When the line misses the surface: fall back to --via surface, fail, or keep the input's UV")
      ->capture_default_str()->check(CLI::IsMember({"surface", "error", "keep"}));
  sub.add_option("--max-uv-error", c.opt.max_uv_error,
                  "Split faces (on their own plane) until linear UV interpolation is within E of the exact mapping, UV units "
                  "(default 0: no splitting)")->check(CLI::NonNegativeNumber);
  if (with_max_faces)
    sub.add_option("--max-faces", c.opt.max_faces, "Stop splitting at this many faces (with a warning)")->capture_default_str();
  sub.add_option("--max-rounds", c.opt.max_rounds,
                 with_max_faces ? "Stop --max-uv-error splitting after this many rounds (with a warning)"
                                : "Stop refining (this command's, and --max-uv-error's) after this many rounds (with a warning)")
      ->capture_default_str()->check(CLI::Range(1, 1000));
}

ProjectOptions to_options(const ProjectionCli& c) {
  ProjectOptions o = c.opt;
  o.onto = c.onto;
  const auto kind = surface_index(c.onto);
  if (!kind) throw UsageError("--onto '" + c.onto + "' is not a surface (" + surface_names() + ")");
  const std::map<std::string, Via> vias = {{"normal", Via::Normal}, {"centroid", Via::Centroid}, {"surface", Via::Surface}};
  o.via = vias.at(c.via);
  if (!c.center.empty()) o.center = parse_vec3(c.center, "--center");
  if (c.axis == "auto") o.axis_auto = true;
  else o.axis = parse_vec3(c.axis, "--axis");
  o.ref = parse_vec3(c.ref, "--ref");
  // A given radius or height must be a positive finite number: nan, -1 and 0 are usage errors, never "fitted".
  auto positive = [](const std::string& text, const char* option) {
    double x = 0;
    try {
      size_t used = 0;
      x = std::stod(text, &used);
      if (used != text.size()) x = NAN;
    } catch (const std::exception&) {
      x = NAN;
    }
    if (!(x > 0) || !std::isfinite(x))
      throw UsageError(std::string(option) + " '" + excerpt(text, 40) + "' must be a positive finite number (object units)");
    return x;
  };
  if (!c.radius.empty()) o.radius = positive(c.radius, "--radius");
  if (!c.height.empty()) o.height = positive(c.height, "--height");
  if (!c.bounds.empty()) o.bounds = parse_bounds(c.bounds, "--bounds");
  if (!c.centroid.empty()) o.centroid = parse_vec3(c.centroid, "--centroid");
  if (!c.theta.empty()) o.theta_deg = parse_range(c.theta, "--theta");
  if (!c.phi.empty()) o.phi_deg = parse_range(c.phi, "--phi");
  if (!c.tube.empty()) o.tube = positive(c.tube, "--tube");
  // Each surface says which options it reads: any other given is a usage error naming the surfaces that read it.
  const unsigned accepts = surface_accepts(*kind);
  const std::pair<bool, std::pair<unsigned, const char*>> given[] = {
      {o.radius.has_value(), {PinRadius, "--radius"}}, {o.height.has_value(), {PinHeight, "--height"}},
      {o.bounds.has_value(), {PinBounds, "--bounds"}},  {o.theta_deg.has_value(), {PinTheta, "--theta"}},
      {o.phi_deg.has_value(), {PinPhi, "--phi"}},       {o.tube.has_value(), {PinTube, "--tube"}},
      {!c.target.empty(), {PinTarget, "--target"}},     {c.opt.max_distance > 0, {PinTarget, "--max-distance"}}};
  for (const auto& [is_given, pin] : given)
    if (is_given && !(accepts & pin.first))
      throw UsageError(std::string(pin.second) + " applies to --onto " + surface_names(pin.first) + " only");
  if ((accepts & PinTarget) && c.target.empty()) throw UsageError("--onto " + c.onto + " needs --target MESH (a mesh with UVs)");
  if (!c.target.empty()) {
    Warnings w;
    const Mesh target = read_mesh_staged(c.target, w);
    print_warnings(w);
    o.target = MeshTarget::build(target);
  }
  o.split_target_seams = c.target_seams == "split";
  const std::map<std::string, NormalSource> ns = {{"input", NormalSource::Input}, {"angle", NormalSource::Angle},
                                                  {"area", NormalSource::Area}, {"face", NormalSource::Face}};
  o.normals = ns.at(c.normals);
  const std::map<std::string, OnMiss> om = {{"surface", OnMiss::Surface}, {"error", OnMiss::Error}, {"keep", OnMiss::Keep}};
  o.on_miss = om.at(c.on_miss);
  return o;
}

void print_projection_warnings(const ProjectReport& rep, const ProjectOptions& opt) {
  print_warnings(rep.warnings);
  if (rep.misses) {
    std::string what = rep.misses_mapped_by_surface ? "mapped along the surface's normal instead (--on-miss surface)"
                                                    : "their UVs were kept (--on-miss keep)";
    print_info("warning: " + std::to_string(rep.misses) + " point(s) missed the surface along --via " + to_string(opt.via) +
               "; " + what);
  }
  if (rep.misses_kept && rep.misses_mapped_by_surface)
    print_info("warning: " + std::to_string(rep.misses_kept) + " point(s) were out of reach of the surface too (--max-distance); their UVs were kept");
  if (rep.target_seam_faces_split)
    print_info(std::to_string(rep.target_seam_faces_split) + " face(s) cut along the target's UV seams (--target-seams split)");
  if (rep.target_seam_faces)
    print_info(std::to_string(rep.target_seam_faces) + " face(s) lie across the target's UV seams and were evaluated on one side "
               "(the side their centre lands on, extended across the seam)" +
               (opt.split_target_seams ? std::string(": the seam crosses them more than once") : std::string(" (--target-seams extend)")));
  if (rep.outside) print_info(std::to_string(rep.outside) + " corner(s) lie outside the surface's [0,1] range (not clamped)");
  if (rep.box_faces_outside_cell)
    print_info("warning: " + std::to_string(rep.box_faces_outside_cell) + " face(s) have corners outside their box side's cell "
               "(their lines along --via " + to_string(opt.via) + " land past the side's edge; --via surface keeps every face inside)");
  if (rep.refine_capped) {
    const std::string limit = rep.stop_reason == "face limit"
                                  ? "stopped by the face limit (--max-faces " + std::to_string(opt.max_faces) + "): raise --max-faces"
                                  : "stopped by the round limit (--max-rounds " + std::to_string(opt.max_rounds) + "): raise --max-rounds";
    print_info("warning: --max-uv-error " + std::to_string(opt.max_uv_error) + " not reached (largest remaining error " +
               std::to_string(rep.max_uv_error) + ", " + std::to_string(rep.faces_after) + " faces); " + limit);
  }
}


WrapMode ensure_uvs(Mesh& mesh, const ProjectionCli& c, const std::string& input, nlohmann::json& report) {
  if (c.onto.empty()) {
    if (!mesh.attrs.corner_uvs)
      throw UsageError("'" + input + "' has no UVs: give --onto " + surface_names() + " to assign them");
    return WrapMode{Wrap::Clamp, Wrap::Clamp};
  }
  const ProjectOptions po = to_options(c);
  const ProjectReport pr = project_mesh(mesh, po);
  print_info(describe_surface(pr.surface));
  print_projection_warnings(pr, po);
  report["projection"] = project_report_json(pr, po);
  return WrapMode{u_period(pr.surface) > 0 ? Wrap::Periodic : Wrap::Clamp, v_period(pr.surface) > 0 ? Wrap::Periodic : Wrap::Clamp};
}

}  // namespace texmap::cli
