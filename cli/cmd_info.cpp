// texmap info MESH [--json FILE|-]
#include "cli_common.h"
#include "io_paths.h"

#include "mesh/file_facts.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_stats.h"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace texmap::cli {
namespace {

struct InfoOptions {
  std::string input;
  std::string json;
};

nlohmann::json stats_json(const Mesh& mesh, const MeshStats& s) {
  nlohmann::json j;
  j["file"] = mesh.source;
  j["vertices"] = s.vertices;
  j["faces"] = s.faces;
  j["edges"] = s.edges;
  j["corners"] = s.corners;
  nlohmann::json by;
  for (auto [n, c] : s.faces_by_size) by[std::to_string(n)] = c;
  j["faces_by_size"] = by;
  j["bbox"] = {{"min", {s.bbox_min[0], s.bbox_min[1], s.bbox_min[2]}}, {"max", {s.bbox_max[0], s.bbox_max[1], s.bbox_max[2]}}};
  const AttributeSet& a = mesh.attrs;
  j["attributes"] = {{"corner_uvs", a.corner_uvs},   {"vertex_normals", a.vertex_normals}, {"corner_normals", a.corner_normals},
                     {"vertex_colors", a.vertex_colors}, {"color_alpha", a.color_alpha}};
  j["components"] = s.components;
  j["closed_components"] = s.closed_components;
  j["boundary_loops"] = s.boundary_loops;
  j["euler_characteristic"] = s.euler_characteristic;
  j["genus"] = s.genus;
  j["manifold"] = s.manifold;
  j["nonmanifold_vertices"] = s.nonmanifold_vertices;
  j["isolated_vertices"] = s.isolated_vertices;
  if (a.corner_uvs) {
    j["uv"] = {{"min", {s.uv_min[0], s.uv_min[1]}}, {"max", {s.uv_max[0], s.uv_max[1]}}, {"seam_edges", s.seam_edges},
               {"flipped_faces", s.flipped_uv_faces}, {"zero_area_faces", s.zero_uv_faces}};
  }
  return j;
}

nlohmann::json file_json(const FileFacts& f, const MeshStats& s) {
  return {{"as_read", {{"vertices", f.vertices}, {"faces", f.faces}, {"corners", f.corners},
                       {"isolated_vertices", f.isolated_vertices}, {"nonmanifold_edges", f.nonmanifold_edges},
                       {"nonmanifold_vertices", f.nonmanifold_vertices}, {"duplicate_faces", f.duplicate_faces},
                       {"faces_with_repeated_vertices", f.faces_with_repeats},
                       {"manifold", f.nonmanifold_edges == 0 && f.nonmanifold_vertices == 0}}},
          {"repair", {{"vertices_added", s.vertices > f.vertices ? s.vertices - f.vertices : 0},
                      {"faces_dropped", f.faces > s.faces ? f.faces - s.faces : 0}}}};
}

void print_file_text(const FileFacts& f, const MeshStats& s) {
  std::printf("as read         %zu vertices, %zu faces; %zu isolated vertices, %zu non-manifold edges, %zu non-manifold "
              "vertices, %zu duplicate faces, %zu faces repeating a vertex\n",
              f.vertices, f.faces, f.isolated_vertices, f.nonmanifold_edges, f.nonmanifold_vertices, f.duplicate_faces,
              f.faces_with_repeats);
  if (s.vertices != f.vertices || s.faces != f.faces)
    std::printf("repair          %zu vertices added (non-manifold faces given their own copies), %zu faces dropped; "
                "the counts above are after it\n",
                s.vertices > f.vertices ? s.vertices - f.vertices : 0, f.faces > s.faces ? f.faces - s.faces : 0);
}

void print_text(const Mesh& mesh, const MeshStats& s) {
  std::printf("file            %s\n", mesh.source.c_str());
  std::printf("vertices        %zu\n", s.vertices);
  std::printf("faces           %zu (", s.faces);
  bool first = true;
  for (auto [n, c] : s.faces_by_size) {
    const char* name = n == 3 ? "triangles" : n == 4 ? "quads" : nullptr;
    if (name) std::printf("%s%zu %s", first ? "" : ", ", c, name);
    else std::printf("%s%zu %zu-gons", first ? "" : ", ", c, n);
    first = false;
  }
  std::printf(")\n");
  std::printf("edges           %zu\ncorners         %zu\n", s.edges, s.corners);
  std::printf("bounding box    [%.9g, %.9g, %.9g] .. [%.9g, %.9g, %.9g]\n", s.bbox_min[0], s.bbox_min[1], s.bbox_min[2],
              s.bbox_max[0], s.bbox_max[1], s.bbox_max[2]);
  const AttributeSet& a = mesh.attrs;
  std::printf("attributes      positions%s%s%s%s\n", a.corner_uvs ? ", corner UVs" : "",
              a.vertex_normals ? ", vertex normals" : "", a.corner_normals ? ", corner normals" : "",
              a.vertex_colors ? (a.color_alpha ? ", vertex colours (RGBA)" : ", vertex colours (RGB)") : "");
  std::printf("components      %zu (%zu closed)\n", s.components, s.closed_components);
  std::printf("boundary loops  %zu\n", s.boundary_loops);
  std::printf("genus           %lld (Euler characteristic %lld)\n", s.genus, s.euler_characteristic);
  std::printf("manifold        %s", s.manifold ? "yes" : "no");
  if (!s.manifold) std::printf(" (%zu non-manifold vertices)", s.nonmanifold_vertices);
  std::printf("\n");
  if (s.isolated_vertices) std::printf("isolated        %zu vertices\n", s.isolated_vertices);
  if (a.corner_uvs) {
    std::printf("UV range        [%.9g, %.9g] .. [%.9g, %.9g]\n", s.uv_min[0], s.uv_min[1], s.uv_max[0], s.uv_max[1]);
    std::printf("UV seam edges   %zu\n", s.seam_edges);
    std::printf("UV flipped      %zu faces\nUV zero area    %zu faces\n", s.flipped_uv_faces, s.zero_uv_faces);
  }
}

}  // namespace

Runner add_info_command(CLI::App& app) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Print what a mesh holds: counts, extent, attributes, topology, UV health");
  sub->add_option("mesh", opt->input, "Mesh to read (.obj .ply .off .stl .drc)")->required();
  sub->add_option("--json", opt->json, "Write the same facts as JSON to FILE ('-' for stdout) instead of text");
  return [opt]() {
    IoPlan().read("mesh", opt->input).write_json("--json", opt->json).check();
    Warnings w;
    MeshSoup soup = read_soup(opt->input, w);
    const FileFacts facts = file_facts(soup);  // the file as read, before the repair
    Mesh mesh = build_mesh(std::move(soup), w);
    print_warnings(w);
    const MeshStats s = compute_stats(mesh);
    if (!opt->json.empty()) {
      nlohmann::json j = stats_json(mesh, s);
      j["file_as_read"] = file_json(facts, s);
      nlohmann::json warn = nlohmann::json::array();
      for (auto& d : w.items) warn.push_back(d.str());
      j["warnings"] = warn;
      write_report(j, opt->json);
    } else {
      print_text(mesh, s);
      print_file_text(facts, s);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
