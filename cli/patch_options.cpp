#include "patch_options.h"

#include "cli_common.h"

#include "mapping/patch/bezier_patches.h"
#include "mapping/patch/subdiv_patches.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace texmap::cli {

void add_patch_options(CLI::App& sub, PatchCli& p, bool own_tolerance, const std::string& gutter_name,
                       const std::string& max_faces_name) {
  // Listed under their own heading in --help; in displace and bump they apply with --limit.
  const std::string group = sub.get_name() == "patch" ? "Patch options" : "Patch options (with --limit)";
  name_fields(sub, {{"TessellateOptions::rate", "--rate"}, {"TessellateOptions::min_rate", "--min-rate"},
                    {"TessellateOptions::max_rate", "--max-rate"}, {"TessellateOptions::face_varying_uv", "--uv face-varying"},
                    {"TessellateOptions::max_faces", max_faces_name.empty() ? "--max-faces" : max_faces_name},
                    {"SubdivOptions::scheme", "--scheme"}, {"SubdivOptions::boundary", "--boundary"}, {"SubdivOptions::fvar", "--fvar-linear"},
                    {"PatchAtlas::size", "--atlas-size"}, {"PatchAtlas::gutter", gutter_name},
                    {"PatchAtlas::udim", "--udim"}});
  const size_t first = sub.get_options().size();
  sub.add_option("--scheme", p.scheme,
                 "Subdivision scheme of a mesh cage: catmark (Catmull-Clark), loop (triangles only), bilinear, or auto "
                 "(loop when every face is a triangle, else catmark)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "catmark", "loop", "bilinear"}));
  sub.add_option("--boundary", p.boundary,
                 "Boundary interpolation (OpenSubdiv's VTX_BOUNDARY_*): edge-and-corner, edge-only or none (default: the "
                 "cage's 't interpolateboundary' tag, else edge-and-corner)")
      ->check(CLI::IsMember({"edge-only", "edge-and-corner", "none"}));
  sub.add_option("--fvar-linear", p.fvar,
                 "Face-varying UV interpolation for --uv face-varying (OpenSubdiv's FVAR_LINEAR_*): none (smooth everywhere), "
                 "corners-only, corners-plus1, corners-plus2, boundaries, all (bilinear) (default: the cage's "
                 "'t facevaryinginterpolateboundary' tag, else corners-plus1)")
      ->check(CLI::IsMember({"none", "corners-only", "corners-plus1", "corners-plus2", "boundaries", "all"}));
  sub.add_option("--uv", p.uv,
                 "patch: u = s, v = t of each face, placed into its own atlas tile; face-varying: the cage's own UVs "
                 "through OpenSubdiv's face-varying interpolation")
      ->capture_default_str()
      ->check(CLI::IsMember({"patch", "face-varying"}));
  CLI::Option* rate = sub.add_option("--rate", p.tess.rate, "Uniform tessellation rate: segments per edge (when no tolerance is given)")
                          ->capture_default_str()
                          ->check(CLI::Range(1, 4096))
                          ->each([&p](const std::string&) { p.rate_given = true; });
  if (own_tolerance) {
    CLI::Option* tol = sub.add_option("--tolerance", p.tess.tolerance,
                                      "Rates per edge from this largest distance between the tessellation and the surface, "
                                      "object units (flat regions stay coarse)")
                           ->check(CLI::PositiveNumber);
    rate->excludes(tol);
  }
  sub.add_flag("--quads", p.tess.quads,
               "Write Bfr's quads (a rate-r quad face gives r x r quads; transitions between rates stay triangles) "
               "instead of triangles");
  if (!max_faces_name.empty())
    sub.add_option(max_faces_name, p.tess.max_faces,
                   "Refuse a --rate, or stop raising rates for a tolerance (with a warning), beyond about this many output faces")
        ->capture_default_str();
  sub.add_option("--min-rate", p.tess.min_rate, "With a tolerance: the rate every edge starts from")->capture_default_str()->check(CLI::Range(1, 4096));
  sub.add_option("--max-rate", p.tess.max_rate, "With a tolerance: no edge or face interior beyond this rate")->capture_default_str()->check(CLI::Range(1, 4096));
  if (!sub.get_option_no_throw("--max-rounds"))  // (a command with its own refinement rounds keeps its option)
    sub.add_option("--max-rounds", p.tess.max_rounds, "With a tolerance: rounds of raising rates at most")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
  sub.add_option("--udim", p.udim,
                 "--uv patch: lay the atlas over N UDIM tiles across (1001 .. 1000+N, each --atlas-size square; 0 = one "
                 "unit square)")->capture_default_str()->check(CLI::Range(0, 10));
  sub.add_option("--atlas-size", p.atlas_size, "--uv patch: the atlas texture's size N (N x N texels) the tiles are laid out for")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 20));
  sub.add_option(gutter_name, p.gutter, "--uv patch: texels between atlas tiles (half of it at the border)")
      ->capture_default_str()
      ->check(CLI::Range(0, 4096));
  sub.add_option("--approx-level", p.approx_level,
                 "Bfr's approximation level of irregular faces (extraordinary vertices): higher is closer to the exact "
                 "limit surface (measured in the README) and slower to set up")
      ->capture_default_str()
      ->check(CLI::Range(1, 10));
  sub.add_option("--approx-level-sharp", p.approx_level_sharp, "The same for faces with semi-sharp creases")
      ->capture_default_str()
      ->check(CLI::Range(1, 10));
  const auto all = sub.get_options();
  for (size_t i = first; i < all.size(); ++i) all[i]->group(group);
}

static bool is_bpt(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".bpt";
}

LoadedPatches load_patches(const std::string& input, const PatchCli& p) {
  LoadedPatches lp;
  if (is_bpt(input)) {
    if (p.uv == "face-varying") throw UsageError("--uv face-varying: " + input + " is a Bezier patch set and has no UVs (use --uv patch)");
    if (p.scheme != "auto") print_info("note: --scheme does not apply to Bezier patches (" + input + ")");
    auto b = std::make_unique<BezierPatches>(read_bpt(input));
    lp.collapsed_edges = b->collapsed_edges();
    lp.set = std::move(b);
    lp.bezier = true;
    lp.kind = "bezier";
    return lp;
  }
  Warnings w;
  // Faces repeating a vertex are accepted, as OpenSubdiv accepts them; Far gets the file's topology either way.
  Mesh cage = read_mesh_staged(input, w, BuildOptions{true});
  print_warnings(w);
  if (cage.attrs.vertex_colors) print_info("note: the cage's vertex colours are not carried to the limit surface");
  SubdivOptions o;
  o.scheme = parse_scheme(p.scheme);
  // OpenSubdiv's shape-format tags set the options the cage was made for; the command line wins over them.
  const SharpnessTags& tags = cage.sharpness;
  static const char* const kVtx[] = {"none", "edge-and-corner", "edge-only"};
  static const char* const kFVar[] = {"none", "corners-only", "corners-plus1", "corners-plus2", "boundaries", "all"};
  const std::string boundary = !p.boundary.empty() ? p.boundary : tags.vtx_boundary >= 0 ? kVtx[tags.vtx_boundary] : "edge-and-corner";
  const std::string fvar = !p.fvar.empty() ? p.fvar : tags.fvar_boundary >= 0 ? kFVar[tags.fvar_boundary] : "corners-plus1";
  auto from = [](bool given, bool tagged) { return given ? "command line" : tagged ? "the cage's tag" : "default"; };
  lp.boundary = boundary, lp.boundary_from = from(!p.boundary.empty(), tags.vtx_boundary >= 0);
  lp.fvar = fvar, lp.fvar_from = from(!p.fvar.empty(), tags.fvar_boundary >= 0);
  o.boundary = parse_boundary(boundary);
  o.fvar = parse_fvar_linear(fvar);
  o.creasing = tags.crease_method == 1 ? SubdivOptions::Creasing::Chaikin : SubdivOptions::Creasing::Uniform;
  o.triangles = tags.smooth_triangles == 1 ? SubdivOptions::Triangles::Smooth : SubdivOptions::Triangles::Catmark;
  lp.creasing = tags.crease_method == 1 ? "chaikin" : "normal";
  lp.triangles = tags.smooth_triangles == 1 ? "smooth" : "catmark";
  if (tags.smooth_triangles >= 0 && parse_scheme(p.scheme) == SubdivOptions::Scheme::Loop)
    print_info("note: 't smoothtriangles' applies to Catmull-Clark cages only (" + input + ")");
  o.hole_faces = tags.hole_faces;
  lp.holes = tags.hole_faces.size();
  o.approx_level_smooth = p.approx_level;
  o.approx_level_sharp = std::max(p.approx_level_sharp, p.approx_level);
  o.crease_edges = cage.sharpness.crease_edges;
  o.crease_sharpness = cage.sharpness.crease_sharpness;
  o.corner_vertices = cage.sharpness.corner_vertices;
  o.corner_sharpness = cage.sharpness.corner_sharpness;
  lp.creases = cage.sharpness.crease_edges.size();
  lp.corners = cage.sharpness.corner_vertices.size();
  lp.groups = cage.groups;
  lp.cage_faces = cage.om.n_faces();
  auto s = std::make_unique<SubdivPatches>(cage, o, p.uv == "face-varying");
  lp.irregular_faces = s->irregular_faces();
  lp.kind = to_string(s->scheme());
  lp.set = std::move(s);
  return lp;
}

PatchTessellation tessellate(const LoadedPatches& lp, const PatchCli& p, double tolerance, PatchAtlas& atlas,
                             const std::string& input, KeepPerCorner keep,
                             std::function<double(const Vec2d&, double, const LimitSample&)> displacement) {
  TessellateOptions o = p.tess;
  o.tolerance = tolerance;
  if (tolerance > 0 && o.min_rate > o.max_rate) throw UsageError("--min-rate must not exceed --max-rate");
  o.face_varying_uv = p.uv == "face-varying";
  o.derivatives = keep.derivatives;
  o.frames = keep.frames;
  if (!o.face_varying_uv) {
    atlas = layout_atlas(lp.set->num_faces(), p.atlas_size, p.gutter, p.udim);
    o.atlas = &atlas;
  }
  o.displacement = std::move(displacement);
  Progress progress("tessellate", tolerance > 0 ? o.max_rounds : 0);
  o.progress = progress.callback();
  PatchTessellation t = tessellate_patches(*lp.set, o, input);
  progress.finish();
  // Each output face keeps its cage face's object, group, material and smoothing group.
  if (!lp.groups.empty() && lp.set->num_faces() == lp.cage_faces) {
    std::vector<uint32_t> origin(t.base_face.begin(), t.base_face.end());
    t.mesh.groups = FaceGroups::carried(lp.groups, origin);
  }
  return t;
}

nlohmann::json patch_report_json(const LoadedPatches& lp, const PatchCli& p, const PatchAtlas& atlas, const TessellateReport& r) {
  nlohmann::json j = {{"kind", lp.kind},
                      {"faces_in", r.faces_in},
                      {"faces_out", r.faces_out},
                      {"facets", p.tess.quads ? "quads" : "triangles"},
                      {"vertices_out", r.vertices_out},
                      {"mode", r.tolerance > 0 ? "tolerance" : "rate"},
                      {"rate", r.tolerance > 0 ? nlohmann::json() : nlohmann::json(p.tess.rate)},
                      {"tolerance", r.tolerance > 0 ? nlohmann::json(r.tolerance) : nlohmann::json()},
                      {"tolerance_reached", r.tolerance_reached},
                      {"stopped_at_max_faces", r.stopped_at_max_faces},
                      {"stop_reason", r.stop_reason},
                      {"largest_error_at_test_points", r.max_error},
                      {"rounds", r.rounds},
                      {"edge_rate", {{"min", r.min_edge_rate}, {"max", r.max_edge_rate}, {"mean", r.mean_edge_rate}}},
                      {"evaluations", r.evaluations},
                      {"seconds", {{"rates_and_error", r.seconds_rates}, {"points", r.seconds_points}, {"mesh", r.seconds_mesh}}},
                      {"degenerate_normals", r.degenerate_normals},
                      {"collapsed_facets_dropped", r.collapsed_facets},
                      {"uv", p.uv}};
  if (lp.bezier) {
    j["collapsed_edges"] = lp.collapsed_edges;
  } else {
    j["boundary"] = lp.boundary;
    j["boundary_from"] = lp.boundary_from;
    j["crease_method"] = lp.creasing;
    j["smooth_triangles"] = lp.triangles;
    j["hole_faces"] = lp.holes;
    j["faces_without_surface"] = r.faces_without_surface;  // holes, and boundary faces with --boundary none
    j["irregular_faces"] = lp.irregular_faces;
    j["crease_edges"] = lp.creases;
    j["sharp_corners"] = lp.corners;
    j["approx_level"] = p.approx_level;
    if (p.uv == "face-varying") j["fvar_linear"] = lp.fvar, j["fvar_linear_from"] = lp.fvar_from;
  }
  if (p.uv == "patch") {
    nlohmann::json tiles = nlohmann::json::array();
    for (size_t f = 0; f < atlas.tiles.size(); ++f) {
      const AtlasTile& t = atlas.tiles[f];
      tiles.push_back({{"face", f}, {"u0", t.u0}, {"v0", t.v0}, {"u1", t.u1}, {"v1", t.v1}});
    }
    j["atlas"] = {{"size", atlas.size}, {"gutter", atlas.gutter}, {"udim", atlas.udim}, {"columns", atlas.columns}, {"rows", atlas.rows},
                  {"tile_texels", atlas.tile_texels}, {"tiles", tiles}};
  }
  return j;
}

void print_patch_summary(const LoadedPatches& lp, const TessellateReport& r) {
  char b[256];
  std::snprintf(b, sizeof b, "%s: %zu faces -> %zu faces, %zu vertices; edge rates %d..%d (mean %.1f); largest error at test points %.3g%s",
                lp.kind.c_str(), r.faces_in, r.faces_out, r.vertices_out, r.min_edge_rate, r.max_edge_rate, r.mean_edge_rate,
                r.max_error, r.tolerance > 0 ? (r.tolerance_reached ? " (tolerance reached)"
                                 : r.stopped_at_max_faces ? " (tolerance NOT reached: stopped at the face limit)"
                                 : r.stop_reason == "round limit" ? " (tolerance NOT reached: stopped at --max-rounds)"
                                                          : " (tolerance NOT reached: raise --max-rate)")
                                : "");
  print_info(b);
  if (r.faces_without_surface)
    print_info(std::to_string(r.faces_without_surface) + " face(s) without a surface (holes" +
               (lp.boundary == "none" ? ", and boundary faces with --boundary none" : "") + ") left open");
  if (r.degenerate_normals) print_info("warning: " + std::to_string(r.degenerate_normals) + " vertex normal(s) undefined (degenerate derivatives)");
}

}  // namespace texmap::cli
