#include "report_json.h"

#include "cli_common.h"
#include "mesh/diagnostics.h"

#include <nlohmann/json.hpp>
#include <cstdio>

namespace texmap::cli {
namespace {

nlohmann::json vec(const Vec3d& v) { return {v[0], v[1], v[2]}; }
std::string str(const Vec3d& v) {
  char b[128];
  std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g", v[0], v[1], v[2]);
  return b;
}
nlohmann::json frame_json(const Frame& f) { return {{"center", vec(f.c)}, {"axis", vec(f.a)}, {"ref", vec(f.r)}}; }

}  // namespace

// Both from the surface's own fields (surfaces/*.h): nothing here names a surface.
std::string describe_surface(const Surface& s) {
  const Frame& f = surface_frame(s);
  std::string out = std::string("fitted ") + surface_name(s) + ":";
  if (!std::holds_alternative<MeshSurface>(s))
    out += " --center " + str(f.c) + " --axis " + str(f.a) + " --ref " + str(f.r);
  char b[64];
  for (const SurfaceField& x : surface_fields(s)) {
    std::string val = x.text;
    for (size_t i = 0; i < x.values.size(); ++i) {
      std::snprintf(b, sizeof b, "%.9g", x.values[i]);
      val += (i ? std::string(1, x.sep) : std::string()) + b;
    }
    out += x.option ? " " + translate_fields(field(x.option)) + " " + val : ", " + x.key + " " + val;
  }
  return out;
}

nlohmann::json surface_json(const Surface& s) {
  nlohmann::json j;
  if (!std::holds_alternative<MeshSurface>(s)) j = frame_json(surface_frame(s));
  j["kind"] = surface_name(s);
  for (const SurfaceField& x : surface_fields(s)) {
    if (!x.text.empty()) j[x.key] = x.text;
    else if (x.values.size() == 1) j[x.key] = x.values[0];
    else j[x.key] = x.values;
  }
  j["periodic"] = {{"u", u_period(s) > 0}, {"v", v_period(s) > 0}};
  return j;
}

nlohmann::json project_report_json(const ProjectReport& r, const ProjectOptions& opt) {
  nlohmann::json j;
  j["surface"] = surface_json(r.surface);
  j["via"] = to_string(opt.via);
  j["centroid"] = vec(r.centroid);
  j["centroid_kind"] = opt.centroid ? "given" : (r.centroid_is_volume ? "volume" : "area");
  j["normals"] = r.normals_used;
  j["samples"] = r.samples;
  j["corners"] = r.corners;
  j["misses"] = r.misses;
  j["misses_mapped_by_surface"] = r.misses_mapped_by_surface;
  j["axis_faces_split"] = r.axis_faces_split;
  j["hole_tags_dropped"] = r.hole_tags_dropped;
  if (std::holds_alternative<BoxSurface>(r.surface)) j["box_faces_outside_cell"] = r.box_faces_outside_cell;
  if (std::holds_alternative<MeshSurface>(r.surface)) {
    j["hits"] = r.samples - r.misses;
    j["target_seam_faces"] = r.target_seam_faces;
    j["target_seam_faces_split"] = r.target_seam_faces_split;
    j["target_seams"] = opt.split_target_seams ? "split" : "extend";
  }
  j["misses_kept"] = r.misses_kept;
  j["distance_to_surface"] = {{"max", r.distance_max}, {"mean", r.distance_mean}};
  j["zero_normals"] = r.zero_normals;
  j["outside"] = r.outside;
  j["pole_corners"] = r.pole_corners;
  j["seam_faces"] = r.seam_faces;
  if (opt.max_uv_error > 0)
    j["refine"] = {{"max_uv_error", opt.max_uv_error}, {"faces_before", r.faces_before}, {"faces_after", r.faces_after},
                   {"faces_added", r.faces_after - r.faces_before}, {"rounds", r.refine_rounds},
                   {"largest_remaining_error", r.max_uv_error}, {"reached", !r.refine_capped},
                   {"stop_reason", r.stop_reason}, {"max_rounds", opt.max_rounds}, {"max_faces", opt.max_faces}};
  return j;
}

nlohmann::json uv_quality_json(const UVQuality& q) {
  return {{"flipped_faces", q.flipped_faces},
          {"zero_area_faces", q.zero_area_faces},
          {"l2_stretch", q.l2_stretch},
          {"l2_stretch_median", q.l2_stretch_median},
          {"l2_stretch_p95", q.l2_stretch_p95},
          {"linf_stretch", q.linf_stretch},
          {"mean_angle_distortion_deg", q.mean_angle_distortion_deg},
          {"area_distortion", q.area_distortion},
          {"seam_length", q.seam_length},
          {"coverage", q.coverage}};
}

nlohmann::json displace_report_json(const DisplaceReport& r, bool uniform) {
  return {{"tolerance", r.tolerance},
          {"tolerance_reached", uniform ? nlohmann::json() : nlohmann::json(r.tolerance_reached)},
          {"stop_reason", r.stop_reason},
          {"estimated_largest_error", r.estimated_error},
          {"faces_in", r.faces_in},
          {"faces_out", r.faces_out},
          {"vertices_out", r.vertices_out},
          {"rounds", r.rounds},
          {"seam_positions", r.seam_positions},
          {"largest_seam_gap", r.seam_gap},
          {"flipped_faces", r.flipped_faces}};
}

}  // namespace texmap::cli
