#include "report_json.h"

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
double deg(double r) { return r * 180.0 / M_PI; }

}  // namespace

std::string describe_surface(const Surface& s) {
  char b[512];
  if (auto* p = std::get_if<PlaneSurface>(&s))
    std::snprintf(b, sizeof b, "plane: --center %s --axis %s --ref %s --bounds %.9g:%.9g,%.9g:%.9g", str(p->frame.c).c_str(),
                  str(p->frame.a).c_str(), str(p->frame.r).c_str(), p->ul, p->ur, p->vl, p->vr);
  else if (auto* c = std::get_if<CylinderSurface>(&s))
    std::snprintf(b, sizeof b, "cylinder: --center %s --axis %s --ref %s --radius %.9g --height %.9g", str(c->frame.c).c_str(),
                  str(c->frame.a).c_str(), str(c->frame.r).c_str(), c->R, c->H);
  else if (auto* e = std::get_if<SphereSurface>(&s))
    std::snprintf(b, sizeof b, "sphere: --center %s --axis %s --ref %s --radius %.9g --theta %.9g:%.9g --phi %.9g:%.9g",
                  str(e->frame.c).c_str(), str(e->frame.a).c_str(), str(e->frame.r).c_str(), e->R, deg(e->t0), deg(e->t1),
                  deg(e->f0), deg(e->f1));
  else if (auto* x = std::get_if<BoxSurface>(&s))
    std::snprintf(b, sizeof b, "box: --center %s --axis %s --ref %s, local extent [%s] .. [%s]", str(x->frame.c).c_str(),
                  str(x->frame.a).c_str(), str(x->frame.r).c_str(), str(x->lo).c_str(), str(x->hi).c_str());
  return std::string("fitted ") + b;
}

nlohmann::json surface_json(const Surface& s) {
  nlohmann::json j;
  if (auto* p = std::get_if<PlaneSurface>(&s)) {
    j = frame_json(p->frame);
    j["kind"] = "plane";
    j["bounds"] = {p->ul, p->ur, p->vl, p->vr};
  } else if (auto* c = std::get_if<CylinderSurface>(&s)) {
    j = frame_json(c->frame);
    j["kind"] = "cylinder";
    j["radius"] = c->R;
    j["height"] = c->H;
  } else if (auto* e = std::get_if<SphereSurface>(&s)) {
    j = frame_json(e->frame);
    j["kind"] = "sphere";
    j["radius"] = e->R;
    j["theta_deg"] = {deg(e->t0), deg(e->t1)};
    j["phi_deg"] = {deg(e->f0), deg(e->f1)};
  } else if (auto* x = std::get_if<BoxSurface>(&s)) {
    j = frame_json(x->frame);
    j["kind"] = "box";
    j["local_min"] = vec(x->lo);
    j["local_max"] = vec(x->hi);
  }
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
