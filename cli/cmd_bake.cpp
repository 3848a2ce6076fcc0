// texmap bake LOW --high HIGH -o PREFIX --maps normal,height,ao,position,color [--size N | --size WxH] ...
#include "cli_common.h"
#include "io_paths.h"
#include "texture_options.h"
#include "preview_options.h"
#include "report_json.h"

#include "mapping/bake/bake.h"
#include "mapping/texture/image.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_io.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <mutex>
#include <sstream>

namespace texmap::cli {
namespace {

struct BakeCli {
  std::string low, high, cage, high_map, preview, prefix, maps = "normal,height", size = "1024", space = "tangent", green = "up", report, wrap;
  int bits = 8;
  // --max-front, --max-rear, --cage-offset, --samples, --gutter, --ao-rays, --ao-distance and --seed, bound to the
  // library's options (and their defaults); the runner fills the maps, the size, the frames and the meshes.
  BakeOptions opt;
};

unsigned parse_maps(const std::string& text) {
  unsigned m = 0;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "height") m |= BakeHeight;
    else if (item == "normal") m |= BakeNormal;
    else if (item == "position") m |= BakePosition;
    else if (item == "ao") m |= BakeAO;
    else if (item == "color") m |= BakeColor;
    else throw UsageError("--maps: '" + excerpt(item, 40) + "' is not a map (height, normal, position, ao, color)");
  }
  if (!m) throw UsageError("--maps: give at least one of height, normal, position, ao, color");
  return m;
}

void parse_size(const std::string& text, int& w, int& h) {
  const size_t x = text.find('x');
  try {
    size_t used = 0;
    if (x == std::string::npos) {
      w = h = std::stoi(text, &used);
      if (used != text.size()) throw std::invalid_argument("");
    } else {
      w = std::stoi(text.substr(0, x), &used);
      if (used != x) throw std::invalid_argument("");
      h = std::stoi(text.substr(x + 1), &used);
      if (used != text.size() - x - 1) throw std::invalid_argument("");
    }
  } catch (const std::exception&) {
    throw UsageError("--size '" + excerpt(text, 40) + "': give N or WxH texels");
  }
  if (w < 1 || h < 1 || w > 16384 || h > 16384) throw UsageError("--size: 1 to 16384 texels a side");
}

// The file of each map: float EXR for height and position (values in object units), PNG for the others unless
// --bits 32 (EXR for all).
// `key` is a map's name, or "NAME.TILE" for a UDIM tile: PREFIX_NAME.TILE.ext.
std::string map_path(const std::string& prefix, const std::string& key, int bits) {
  const std::string name = key.substr(0, key.find('.'));
  const bool exr = bits == 32 || name == "height" || name == "position";
  return prefix + "_" + key + (exr ? ".exr" : ".png");
}

}  // namespace

Runner add_bake_command(CLI::App& app) {
  auto c = std::make_shared<BakeCli>();
  CLI::App* sub = app.add_subcommand(
      "bake",
      "Bake height, normal, ambient-occlusion, position and colour maps from a detailed mesh onto a simple mesh's UVs.\n"
      "For every texel of LOW's UV layout (texel centres, --samples N x N per texel averaged) the low surface's point and interpolated normal give a\n"
      "ray from the cage (the low surface pushed out along its normal by --cage-offset, default --max-front, or the\n"
      "corresponding point of --cage FILE) inward; its first hit on the high mesh within --max-front in front of the low surface and --max-rear behind\n"
      "it is the texel's sample (defaults: 5% of the larger bounding-box diagonal each, printed). No hit: the texel\n"
      "keeps the low mesh's own value (height 0, its normal, its point, AO 1) and is counted.\n"
      "Maps (PREFIX_MAP.ext): height = signed distance along the low normal (float EXR, object units: texmap displace\n"
      "LOW --map PREFIX_height.exr --scale 1 --midlevel 0 rebuilds the high surface); normal = the high mesh's\n"
      "interpolated normal at the hit (t * 0.5 + 0.5), in the low mesh's tangent frames (--space tangent: MikkTSpace\n"
      "tangents, the bitangent sign of each face's UV orientation, decoded with the interpolated N and T as\n"
      "MikkTSpace renderers and texmap bump do) or in object space; position = the hit point (float EXR); ao =\n"
      "ambient occlusion over the hit's hemisphere (--ao-rays cosine-weighted rays, deterministic, occluded by the high\n"
      "mesh within --ao-distance); color = the high mesh's vertex colours at the hit, or its --high-map texture at\n"
      "the hit's UV. Charts are dilated by --gutter\n"
      "texels. UDIM: UVs beyond 0..1 in whole tiles give one image per tile, PREFIX_MAP.TILE.ext with TILE = 1001 +\n"
      "u_tile + 10 v_tile. Seams: UVs from texmap project --onto sphere, cylinder or torus repeat along u (torus: and v); bake\n"
      "them with --wrap periodic,clamp (torus: periodic) so the faces across the seam fill both edges of the map.");
  sub->add_option("low", c->low, "The simple mesh, with UVs")->required();
  sub->add_option("--high", c->high, "The detailed mesh (a sculpt, a scan)")->required();
  sub->add_option("-o,--output", c->prefix, "Prefix of the maps written: PREFIX_height.exr, PREFIX_normal.png, ...")->required();
  sub->add_option("--maps", c->maps, "Comma-separated: height, normal, position, ao, color")->capture_default_str();
  sub->add_option("--size", c->size, "N (N x N texels) or WxH")->capture_default_str();
  sub->add_option("--max-front", c->opt.max_front, "Reach in front of the low surface, object units (default 5% of the diagonal)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-rear", c->opt.max_rear, "Reach behind the low surface, object units (default 5% of the diagonal)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--cage-offset", c->opt.cage_offset, "Where rays start, in front of the low surface (default --max-front)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--cage", c->cage, "Rays from the corresponding point of this mesh (the low mesh's topology, moved) toward the low surface");
  sub->add_option("--high-map", c->high_map,
                 "color: the high mesh's texture (sampled at the hit's UV, EWA over one texel's footprint) instead of its vertex colours");
  sub->add_option("--space", c->space,
                 "Normal map space: tangent (MikkTSpace tangents of the low mesh, as texmap bump bakes normal maps) or object")
      ->capture_default_str()->check(CLI::IsMember({"object", "tangent"}));
  sub->add_option("--green", c->green, "Tangent-space green channel: up (OpenGL) or down (DirectX)")
      ->capture_default_str()->check(CLI::IsMember({"up", "down"}));
  sub->add_option("--samples", c->opt.samples, "N x N rays per texel, averaged")->capture_default_str()->check(CLI::Range(1, 16));
  sub->add_option("--gutter", c->opt.gutter, "Texels of dilation around every chart")->capture_default_str()->check(CLI::Range(0, 1024));
  sub->add_option("--wrap", c->wrap,
                 "periodic | clamp, or U_MODE,V_MODE: periodic = LOW's UVs repeat along that axis (as texmap project --onto sphere or "
                 "cylinder makes u, torus u and v: a face across the seam reaches past 0 or 1), so such faces bake on both edges "
                 "of the map, the gutter wraps and there are no UDIM tiles along it; clamp (default) = UVs beyond 0..1 are UDIM tiles");
  sub->add_option("--bits", c->bits, "8 or 16-bit PNG for normal, ao and color; 32 = float EXR for every map")
      ->capture_default_str()->check(CLI::IsMember({8, 16, 32}));
  sub->add_option("--ao-rays", c->opt.ao_rays, "Rays per sample for ao")->capture_default_str()->check(CLI::Range(1, 65536));
  sub->add_option("--ao-distance", c->opt.ao_distance, "Occlusion reach for ao, object units (default a tenth of the high mesh's diagonal)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--seed", c->opt.seed, "Seed of the ao rays' rotation")->capture_default_str();
  sub->add_option("--report", c->report, "Write a JSON report to FILE ('-' for stdout)");
  sub->add_option("--preview", c->preview, "Also render LOW wearing the colour map (else ao, else normal) to this PNG");
  name_fields(*sub, {{"BakeOptions::width", "--size"}, {"BakeOptions::samples", "--samples"}, {"BakeOptions::ao_rays", "--ao-rays"},
                     {"BakeOptions::gutter", "--gutter"}, {"BakeOptions::maps", "--maps"}, {"ProjectOptions::onto", "texmap project --onto"}});
  return [c]() {
    BakeOptions o = c->opt;
    o.maps = parse_maps(c->maps);
    parse_size(c->size, o.width, o.height);
    if (!c->cage.empty() && c->opt.cage_offset >= 0) throw UsageError("--cage and --cage-offset: give one");
    o.tangent_space = c->space == "tangent";
    o.green_up = c->green == "up";
    TextureCli wrap_text;
    wrap_text.wrap = c->wrap;
    const WrapMode wrap = parse_wrap(wrap_text, WrapMode{});  // the texture options' parser: one vocabulary
    for (Wrap w : {wrap.u, wrap.v})
      if (w != Wrap::Periodic && w != Wrap::Clamp) throw UsageError("--wrap '" + c->wrap + "': each of U_MODE,V_MODE is periodic or clamp for a UV layout");
    o.wrap = UvWrap{wrap.u == Wrap::Periodic, wrap.v == Wrap::Periodic};
    std::vector<std::pair<std::string, unsigned>> names = {{"height", BakeHeight}, {"normal", BakeNormal}, {"position", BakePosition},
                                                           {"ao", BakeAO}, {"color", BakeColor}};
    IoPlan plan;
    plan.read("low", c->low).read("--high", c->high).read("--cage", c->cage).read("--high-map", c->high_map).write_json("--report", c->report).write_image("--preview", c->preview);
    for (const auto& [name, bit] : names)
      if (o.maps & bit) plan.write_image("-o (" + name + ")", map_path(c->prefix, name, c->bits));
    plan.check();
    const auto t0 = std::chrono::steady_clock::now();
    Warnings w;
    const Mesh low = read_mesh_staged(c->low, w);
    const Mesh high = read_mesh_staged(c->high, w);
    Mesh cage;
    if (!c->cage.empty()) {
      cage = read_mesh_staged(c->cage, w);
      o.cage = &cage;
    }
    print_warnings(w);
    std::unique_ptr<Texture> high_map;
    if (!c->high_map.empty()) {
      if (!(o.maps & BakeColor)) throw UsageError("--high-map is the colour map's source: add color to --maps");
      high_map = read_map_staged_ptr(c->high_map, WrapMode{}, TextureCli{}, &high);
      o.high_map = high_map.get();
    }
    // UDIM: the tiles the UVs reach name the files; every one is checked against the inputs before the bake.
    const std::vector<int> tiles = udim_tiles(low, o.wrap);
    if (!(tiles.size() == 1 && tiles[0] == 1001)) {
      IoPlan tiled;
      tiled.read("low", c->low).read("--high", c->high).read("--cage", c->cage).read("--high-map", c->high_map).write_json("--report", c->report).write_image("--preview", c->preview);
      for (const auto& [name, bit] : names)
        if (o.maps & bit)
          for (int t : tiles) tiled.write_image("-o (" + name + " tile " + std::to_string(t) + ")", map_path(c->prefix, name + "." + std::to_string(t), c->bits));
      tiled.check();
    }
    const auto t1 = std::chrono::steady_clock::now();
    BakeReport rep;
    std::map<std::string, Image> images;
    {
      Stage stage("bake", static_cast<double>(o.height));
      std::mutex mu;
      o.progress = [&](size_t done, size_t) {
        std::lock_guard<std::mutex> lock(mu);
        stage.update(static_cast<double>(done));
      };
      images = bake_maps(low, high, o, rep);
    }
    const auto t2 = std::chrono::steady_clock::now();
    char buf[256];
    std::snprintf(buf, sizeof buf, "baked %dx%d: --max-front %.9g --max-rear %.9g --cage-offset %.9g; %zu texels hit, %zu missed",
                  o.width, o.height, rep.max_front, rep.max_rear, rep.cage_offset, rep.hits, rep.misses);
    print_info(buf);
    if (rep.misses)
      print_info("warning: " + std::to_string(rep.misses) + " texel(s) found no high surface within the reach: they keep the low mesh's values "
                 "(raise --max-front / --max-rear)");
    if (rep.overlapping_texels)
      print_info("warning: " + std::to_string(rep.overlapping_texels) + " texel(s) lie under the UVs of two low triangles (" +
                 std::to_string(rep.overlapping_faces) + " triangles overlap): each keeps the later triangle's sample");
    if (rep.uv_outside)
      print_info("warning: " + std::to_string(rep.uv_outside) + " low triangle(s) reach out of their UDIM tile (baked clipped to the tile of "
                 "their UV centroid) or lie in none (u below 0 or beyond 10, v below 0)" +
                 std::string(o.wrap.u ? "" : "; UVs that repeat across a seam (texmap project --onto sphere, cylinder, torus) bake whole with --wrap periodic,clamp"));
    if (rep.tiles.size() > 1 || (rep.tiles.size() == 1 && rep.tiles[0] != 1001)) {
      std::string list;
      for (int t : rep.tiles) list += (list.empty() ? "" : ", ") + std::to_string(t);
      print_info("UDIM tiles: " + list);
    }
    nlohmann::json files;
    for (const auto& [name, img] : images) {
      const std::string path = map_path(c->prefix, name, c->bits);  // name: MAP or MAP.TILE
      write_image(img, path, c->bits == 16);
      files[name] = path;
      print_info("wrote " + path);
    }
    if (!c->preview.empty()) {
      // LOW wearing the first of color, ao, normal that was baked (its first tile's image).
      std::string worn;
      for (const char* name : {"color", "ao", "normal"})
        if (worn.empty())
          for (const auto& [key, path] : files.items())
            if (key.rfind(name, 0) == 0) {
              worn = path.get<std::string>();
              break;
            }
      PreviewCli p;
      if (!worn.empty()) p.texture = worn;
      if (!c->wrap.empty()) p.tex.wrap = c->wrap;
      write_preview(low, c->preview, p);
    }
    const auto t3 = std::chrono::steady_clock::now();
    if (!c->report.empty()) {
      auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
      nlohmann::json j;
      j["low"] = c->low;
      j["high"] = c->high;
      j["files"] = files;
      j["tiles"] = rep.tiles;
      j["bake"] = {{"width", o.width}, {"height", o.height}, {"samples", o.samples}, {"max_front", rep.max_front},
                   {"max_rear", rep.max_rear}, {"cage_offset", rep.cage_offset}, {"texels_covered", rep.texels_covered},
                   {"hits", rep.hits}, {"misses", rep.misses}, {"texels_dilated", rep.texels_dilated}, {"gutter", o.gutter},
                   {"uv_outside_faces", rep.uv_outside}, {"mirrored_faces", rep.mirrored_faces}, {"overlapping_texels", rep.overlapping_texels},
                   {"overlapping_faces", rep.overlapping_faces}, {"space", c->space},
                   {"wrap", {o.wrap.u ? "periodic" : "clamp", o.wrap.v ? "periodic" : "clamp"}}};
      if (o.tangent_space) j["bake"]["green"] = c->green;
      if (o.maps & BakeAO) j["bake"]["ao"] = {{"rays", o.ao_rays}, {"distance", rep.ao_distance}, {"seed", o.seed}};
      if (o.maps & BakeHeight) {
        j["bake"]["height_range"] = {rep.height_min, rep.height_max};
        j["bake"]["rebuild"] = "texmap displace " + c->low + " --map " + map_path(c->prefix, "height", c->bits) + " --scale 1 --midlevel 0" +
                                (c->wrap.empty() ? std::string() : " --wrap " + c->wrap);
      }
      j["seconds"] = {{"read", sec(t0, t1)}, {"bake", sec(t1, t2)}, {"write", sec(t2, t3)}};
      write_report(j, c->report);
    }
    return kOk;
  };
}

}  // namespace texmap::cli
