// texmap info MESH [--json FILE|-]
#include "cli_common.h"
#include "io_paths.h"

#include "mesh/file_facts.h"
#include "mesh/gltf_scene.h"
#include "mesh/udim.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_stats.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <functional>
#include <optional>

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
    j["uv"]["udim_tiles"] = udim_tiles(mesh);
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
    const std::vector<int> tiles = udim_tiles(mesh);
    std::string list;
    for (int t : tiles) list += (list.empty() ? "" : " ") + std::to_string(t);
    std::printf("UDIM tiles      %s\n", list.c_str());
  }
}

// A glTF scene: its nodes (as a tree), meshes and primitives, materials, images.
nlohmann::json scene_json(const GltfScene& scene) {
  const GltfSceneSummary s = scene.summary();
  nlohmann::json j;
  nlohmann::json nodes = nlohmann::json::array();
  for (const GltfNode& n : s.nodes)
    nodes.push_back({{"name", n.name}, {"mesh", n.mesh}, {"children", n.children}, {"transformed", n.has_matrix}});
  j["nodes"] = nodes;
  j["roots"] = s.roots;
  nlohmann::json prims = nlohmann::json::array();
  for (const GltfPrimitive& p : scene.primitives())
    prims.push_back({{"mesh", p.mesh}, {"primitive", p.primitive}, {"name", p.mesh_name}, {"nodes", p.nodes},
                     {"material", p.material_name}, {"attributes", p.attributes}, {"vertices", p.vertices},
                     {"triangles", p.triangles}, {"draco", p.draco}, {"instances", p.world.size()}});
  j["primitives"] = prims;
  j["meshes"] = s.meshes;
  j["skipped_primitives"] = s.skipped_primitives;
  j["materials"] = s.materials;
  j["images"] = s.images;
  j["extensions_used"] = s.extensions_used;
  return j;
}

void print_scene(const GltfScene& scene) {
  const GltfSceneSummary s = scene.summary();
  std::printf("scene           %zu nodes, %zu meshes, %zu triangle primitives, %zu materials, %zu images\n", s.nodes.size(),
              s.meshes, scene.primitives().size(), s.materials.size(), s.images.size());
  std::function<void(int, int)> tree = [&](int n, int depth) {
    const GltfNode& node = s.nodes[static_cast<size_t>(n)];
    std::printf("  %*s%s%s%s\n", 2 * depth, "", node.name.c_str(), node.has_matrix ? " (transformed)" : "",
                node.mesh >= 0 ? (" -> mesh " + std::to_string(node.mesh)).c_str() : "");
    for (int c : node.children) tree(c, depth + 1);
  };
  for (int r : s.roots) tree(r, 1);
  for (const GltfPrimitive& p : scene.primitives()) {
    std::string attrs;
    for (const auto& a : p.attributes) attrs += (attrs.empty() ? "" : " ") + a;
    std::printf("  %s: %zu vertices, %zu triangles, material %s, %s%s\n", p.label().c_str(), p.vertices, p.triangles,
                p.material_name.empty() ? "(none)" : ("'" + p.material_name + "'").c_str(), attrs.c_str(), p.draco ? ", Draco" : "");
  }
  for (const auto& m : s.materials) std::printf("  material '%s'\n", m.c_str());
  for (const auto& i : s.images) std::printf("  image %s\n", i.c_str());
  if (s.skipped_primitives) std::printf("  %zu point/line primitives (kept, not mapped)\n", s.skipped_primitives);
}

}  // namespace

Runner add_info_command(CLI::App& app) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Print what a mesh holds: counts, extent, attributes, topology, UV health");
  sub->add_option("mesh", opt->input, "Mesh to read (.obj .ply .off .stl .drc .gltf .glb: a scene is described too, its meshes counted together in world space)")->required();
  sub->add_option("--json", opt->json, "Write the same facts as JSON to FILE ('-' for stdout) instead of text");
  return [opt]() {
    IoPlan().read("mesh", opt->input).write_json("--json", opt->json).check();
    Warnings w;
    // A glTF scene is read once: described as a scene, and measured as one mesh in world space.
    std::optional<GltfScene> scene;
    if (is_gltf_path(opt->input)) scene = GltfScene::read(opt->input, w);
    if (scene && scene->primitives().empty()) throw MeshError(opt->input, "the scene holds no triangle primitives");
    MeshSoup soup = scene ? scene->world_soup(w) : read_soup(opt->input, w);
    const FileFacts facts = file_facts(soup);  // the file as read, before the repair
    Mesh mesh = build_mesh(std::move(soup), w);
    print_warnings(w);
    const MeshStats s = compute_stats(mesh);
    if (!opt->json.empty()) {
      nlohmann::json j = stats_json(mesh, s);
      if (scene) j["scene"] = scene_json(*scene);
      j["file_as_read"] = file_json(facts, s);
      nlohmann::json warn = nlohmann::json::array();
      for (auto& d : w.items) warn.push_back(d.str());
      j["warnings"] = warn;
      write_report(j, opt->json);
    } else {
      print_text(mesh, s);
      print_file_text(facts, s);
      if (scene) print_scene(*scene);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
