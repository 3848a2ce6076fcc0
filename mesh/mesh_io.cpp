#include "mesh_io.h"

#include <algorithm>
#include <filesystem>

namespace texmap {

MeshFormat format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return MeshFormat::OBJ;
  if (ext == ".ply") return MeshFormat::PLY;
  if (ext == ".off") return MeshFormat::OFF;
  if (ext == ".stl") return MeshFormat::STL;
  if (ext == ".drc") return MeshFormat::DRC;
  if (ext == ".gltf" || ext == ".glb") return MeshFormat::GLTF;
  throw UsageError("'" + path + "': unknown mesh format '" + ext + "' (use .obj, .ply, .off, .stl, .drc, .gltf or .glb)");
}

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::OBJ: return "obj";
    case MeshFormat::PLY: return "ply";
    case MeshFormat::OFF: return "off";
    case MeshFormat::STL: return "stl";
    case MeshFormat::DRC: return "drc";
    case MeshFormat::GLTF: return "gltf";
  }
  return "?";
}

MeshSoup read_soup(const std::string& path, Warnings& warnings) {
  const MeshFormat f = format_of(path);
  // An empty file says so in every format (each reader's own words were about a missing header or a header too short).
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0 && !ec)
    throw MeshError(path, "the file is empty (0 bytes)");
  MeshSoup soup;
  switch (f) {
    case MeshFormat::OBJ: soup = read_obj_soup(path, warnings); break;
    case MeshFormat::PLY: soup = read_ply_soup(path, warnings); break;
    case MeshFormat::OFF: soup = read_off_soup(path, warnings); break;
    case MeshFormat::STL: soup = read_stl_soup(path, warnings); break;
    case MeshFormat::DRC: soup = read_drc_soup(path, warnings); break;
    case MeshFormat::GLTF: soup = read_gltf_soup(path, warnings); break;
  }
  if (soup.positions.empty()) throw MeshError(path, "the file holds no vertices");
  return soup;
}

Mesh read_mesh(const std::string& path, Warnings& warnings, const BuildOptions& options) {
  return build_mesh(read_soup(path, warnings), warnings, options);
}

WriteReport write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& opt) {
  const MeshFormat f = format_of(path);
  WriteReport r;
  r.format = format_name(f);
  switch (f) {
    case MeshFormat::OBJ: write_obj(mesh, path, opt, r); break;
    case MeshFormat::PLY: write_ply(mesh, path, opt, r); break;
    case MeshFormat::OFF:
    case MeshFormat::STL: write_off_stl(mesh, path, opt, r); break;
    case MeshFormat::DRC: write_drc(mesh, path, opt, r); break;
    case MeshFormat::GLTF: write_gltf(mesh, path, opt, r); break;
  }
  if (!mesh.sharpness.empty() && f != MeshFormat::OBJ)
    r.notes.push_back(std::string("the subdivision crease/corner tags are not written: ") + format_name(f) +
                      " has no place for them (OBJ does: t crease, t corner)");
  if (!mesh.groups.empty() && f == MeshFormat::GLTF)
    r.notes.push_back("OBJ objects became nodes and materials the primitives' (named) materials; groups, smoothing "
                      "groups and the material libraries' contents are not written: glTF has no place for them");
  else if (!mesh.groups.empty() && f != MeshFormat::OBJ)
    r.notes.push_back(std::string("the OBJ objects, groups, materials and smoothing groups are not written: ") + format_name(f) +
                      " has no place for them (OBJ does)");
  if (mesh.attrs.corner_derivatives && f != MeshFormat::PLY)
    r.notes.push_back(std::string("the patch derivatives Du, Dv are not written: ") + format_name(f) +
                      " has no place for them (PLY does: du_x..dv_z per vertex)");
  if (r.vertices_written == 0) r.vertices_written = mesh.om.n_vertices() + r.vertices_split;
  if (r.faces_written == 0) r.faces_written = mesh.om.n_faces() + r.faces_triangulated;
  return r;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

}  // namespace texmap
