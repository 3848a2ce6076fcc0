// The options of bicubic patch work, shared by `texmap patch` and the --limit mode of displace and bump: how the
// input becomes a PatchSet (a subdivision cage through OpenSubdiv, or a .bpt Bezier patch set), how it is
// tessellated (--rate or --tolerance), and where its UVs come from (--uv patch with the atlas, or face-varying).
#pragma once

#include "mapping/patch/patch_atlas.h"
#include "mapping/patch/subdiv_patches.h"
#include "mapping/patch/tessellate_patches.h"

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>

namespace CLI {
class App;
}

namespace texmap::cli {

struct PatchCli {
  // boundary and fvar: "" = the cage's own tag (t interpolateboundary, t facevaryinginterpolateboundary), else the
  // defaults edge-and-corner and corners-plus1; a value given on the command line wins over the tag.
  std::string scheme = "auto", boundary, fvar, uv = "patch";
  // --rate, --tolerance (0: not given), --min-rate, --max-rate, --max-rounds, --max-faces and --quads are bound to the
  // library's own options, so their defaults are its defaults; tessellate() fills the rest.
  TessellateOptions tess;
  bool rate_given = false;  // --rate was on the command line
  int atlas_size = 4096, gutter = 4;
  int udim = 0;  // --udim N: the atlas over N UDIM tiles across
  int approx_level = SubdivOptions{}.approx_level_smooth, approx_level_sharp = SubdivOptions{}.approx_level_sharp;
};

// For `texmap patch` (own_tolerance = true: --tolerance is a patch option; gutter_name "--gutter") and for
// --limit in displace (which has its own --tolerance) and bump (gutter_name "--atlas-gutter": bump's --gutter
// is the normal map's).
// max_faces_name: the option bounding the output ("" when the command has its own, e.g. displace's --max-faces).
void add_patch_options(CLI::App& sub, PatchCli& p, bool own_tolerance, const std::string& gutter_name,
                       const std::string& max_faces_name);

// The input as patches: a .bpt file as Bezier patches, any mesh as a subdivision cage.
struct LoadedPatches {
  std::unique_ptr<PatchSet> set;
  bool bezier = false;
  std::string kind;          // "catmark", "loop", "bilinear" or "bezier"
  size_t irregular_faces = 0; // subdivision: faces that are not a single regular patch
  size_t collapsed_edges = 0; // Bezier: edges collapsed to a point
  size_t creases = 0, corners = 0;  // subdivision: the cage's crease edges and sharp corners
  std::string boundary, fvar, creasing, triangles;  // subdivision: the options used
  std::string boundary_from, fvar_from;             // "command line", "the cage's tag" or "default"
  size_t holes = 0;  // t hole faces (not tessellated)
  FaceGroups groups;  // the cage's OBJ groups and materials, carried to each face's tessellation
  size_t cage_faces = 0;
};
LoadedPatches load_patches(const std::string& input, const PatchCli& p);

// What a tessellation keeps per corner besides UVs (each costs 48 bytes per halfedge).
struct KeepPerCorner {
  bool derivatives = false;  // Du, Dv (written to PLY)
  bool frames = false;       // O_u, O_v (bump --limit)
};
// Tessellates with the options (tolerance: the given one, for displace its own). `atlas` is filled for --uv patch.
PatchTessellation tessellate(const LoadedPatches& lp, const PatchCli& p, double tolerance, PatchAtlas& atlas,
                             const std::string& input, KeepPerCorner keep,
                             std::function<double(const Vec2d&, double, const LimitSample&)> displacement = {});

// The report's "patch" section (with every tile when --uv patch).
nlohmann::json patch_report_json(const LoadedPatches& lp, const PatchCli& p, const PatchAtlas& atlas,
                                 const TessellateReport& r);
// One line on stderr: faces in, triangles out, rates, largest error.
void print_patch_summary(const LoadedPatches& lp, const TessellateReport& r);

}  // namespace texmap::cli
