#include "io_paths.h"

#include "cli_common.h"

#include "mapping/texture/image.h"
#include "mapping/texture/udim_texture.h"
#include "mesh/udim.h"
#include "mesh/gltf_scene.h"
#include "mesh/mesh_io.h"

#include <nlohmann/json.hpp>
#include <filesystem>

namespace texmap::cli {
namespace fs = std::filesystem;

IoPlan& IoPlan::read(const std::string& option, const std::string& path) {
  if (path.empty() || path == "-") return *this;
  if (is_udim_pattern(path)) {  // a UDIM map: each tile file is an input
    for (const auto& [tile, file] : udim_tile_files(path)) read(option + " (tile " + std::to_string(tile) + ")", file);
    return *this;
  }
  const bool first = inputs_.empty();
  Entry e{option, path};
  e.first = first;
  inputs_.push_back(e);
  if (is_gltf_path(path))
    for (const std::string& r : gltf_resources(path)) {
      Entry res{option + " (a file it refers to)", r};
      res.first = first;
      inputs_.push_back(res);
    }
  return *this;
}

IoPlan& IoPlan::reads(const std::string& option, const std::vector<std::string>& paths) {
  for (const auto& p : paths) read(option, p);
  return *this;
}

IoPlan& IoPlan::write_mesh(const std::string& option, const std::string& path, unsigned adds, const WriteOptions& w,
                           bool in_place) {
  if (path.empty()) return *this;
  outputs_.push_back({option, path, Entry::Mesh, adds, in_place, w.drop_attributes});
  const std::string bin = gltf_buffer_path(path);
  if (!bin.empty()) outputs_.push_back({option + " (its buffer)", bin, Entry::Sidecar, 0, in_place, false});
  return *this;
}

IoPlan& IoPlan::write_image(const std::string& option, const std::string& path) {
  if (!path.empty()) outputs_.push_back({option, path, Entry::Image});
  return *this;
}

IoPlan& IoPlan::write_json(const std::string& option, const std::string& path) {
  if (!path.empty() && path != "-") outputs_.push_back({option, path, Entry::Json});
  return *this;
}

namespace {

std::string named(const std::string& option, const std::string& path) { return option + " '" + path + "'"; }

void check_writable_place(const std::string& option, const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw MeshError(path, "cannot write " + option + ": it is a folder; give a file name");
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) throw MeshError(path, "cannot write " + option + ": folder '" + dir.string() + "' does not exist");
  const auto st = fs::status(path, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st))
    throw MeshError(path, "cannot write " + option + ": not a regular file (a FIFO, device or socket); texmap writes files only");
}

void check_mesh_format(const std::string& option, const std::string& path, unsigned adds, bool drop) {
  const MeshFormat f = format_of(path);  // UsageError for an unknown extension
  if ((f != MeshFormat::OFF && f != MeshFormat::STL) || drop) return;
  std::string what;
  if (adds & kAddsUVs) what = "texture coordinates";
  else if (adds & kAddsNormals) what = "normals";
  else if (adds & kAddsColors) what = "vertex colours";
  if (!what.empty())
    throw MeshError(path, "cannot write " + option + ": " + format_name(f) + " holds geometry only and this command writes " +
                              what + " (write .obj, .ply or .drc, or pass --drop-attributes)");
}

}  // namespace

void IoPlan::check() const {
  // Collisions first: they are the usage error that matters most (an input about to be destroyed).
  for (const Entry& o : outputs_)
    for (size_t i = 0; i < inputs_.size(); ++i) {
      const Entry& in = inputs_[i];
      if (!same_file(in.path, o.path)) continue;
      if (o.in_place && in.first) continue;  // --in-place: the mesh output (and its .bin) may replace the mesh input's
      throw UsageError(named(o.option, o.path) + " is the same file as the input " + named(in.option, in.path) +
                       (o.kind == Entry::Mesh && i == 0 ? "; pass --in-place to replace it" : ": it would be overwritten"));
    }
  for (size_t i = 0; i < outputs_.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (same_file(outputs_[i].path, outputs_[j].path))
        throw UsageError(named(outputs_[i].option, outputs_[i].path) + " and " + named(outputs_[j].option, outputs_[j].path) +
                         " are the same file: one output would overwrite the other");
  for (const Entry& o : outputs_) {
    check_writable_place(o.option, o.path);
    if (o.kind == Entry::Mesh) check_mesh_format(o.option, o.path, o.adds, o.drop_attributes);
    if (o.kind == Entry::Image && !is_writable_image(o.path))
      throw UsageError(named(o.option, o.path) + ": not an image format texmap writes (" + writable_image_list() + ")");
  }
  if (globals().plan_only) {
    for (const Entry& in : inputs_) globals().planned.push_back({in.option, in.path, false});
    for (const Entry& o : outputs_) globals().planned.push_back({o.option, o.path, true});
    throw PlanOnly{};
  }
  // The report may now be written whatever happens next (a failure gets one too, with its exit code and message).
  for (const Entry& o : outputs_)
    if (o.kind == Entry::Json && o.option == "--report" && !o.path.empty()) globals().report_path = o.path;
}

}  // namespace texmap::cli
