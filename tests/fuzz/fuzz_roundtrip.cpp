// libFuzzer target: read (the first byte picks the format), write to every format, read back. A write either
// produces a file texmap reads back with the counts the write reported, or is refused with a MeshError before
// anything is written; a crash, a file texmap cannot read back, or different counts are findings.
#include "fuzz_target.h"
#include "mesh/mesh_io.h"
#include "mesh/formats.h"

#include <unistd.h>

namespace {

bool exists(const std::string& p) { return access(p.c_str(), F_OK) == 0; }

}  // namespace

TEXMAP_FUZZ_TARGET(roundtrip) {
  using namespace texmap;
  static const char* const kIn[] = {".obj", ".ply", ".off", ".stl", ".drc"};
  static const char* const kOut[] = {".obj", ".ply", ".off", ".stl", ".drc"};
  if (size < 1) return 0;
  const std::string in = fuzz::scratch_file(data + 1, size - 1, kIn[data[0] % 5]);
  Mesh mesh;
  try {
    Warnings w;
    mesh = read_mesh(in, w);
  } catch (const MeshError&) {
    return 0;
  }
  for (const char* ext : kOut) {
    const std::string out = fuzz::scratch_path("out", ext);
    unlink(out.c_str());
    WriteOptions opt;
    opt.drop_attributes = true;
    opt.draco_position_bits = opt.draco_texcoord_bits = opt.draco_normal_bits = 0;  // float32: counts comparable
    WriteReport r;
    try {
      r = write_mesh(mesh, out, opt);
    } catch (const MeshError&) {
      if (exists(out)) fuzz::finding(std::string("a refused write left a file: ") + ext);
      continue;
    }
    Mesh back;
    try {
      Warnings w;
      back = read_mesh(out, w);
    } catch (const MeshError& e) {
      fuzz::finding(std::string("texmap cannot read back the ") + ext + " it wrote: " + e.what());
    }
    const size_t vb = back.om.n_vertices(), fb = back.om.n_faces();
    const std::string counts = std::string(ext) + ": wrote " + std::to_string(r.vertices_written) + " vertices, " +
                               std::to_string(r.faces_written) + " faces; read back " + std::to_string(vb) + ", " +
                               std::to_string(fb);
    // Text and double formats keep every vertex and face; STL and Draco store float32 and merge equal positions.
    const bool exact = std::string(ext) == ".obj" || std::string(ext) == ".ply" || std::string(ext) == ".off";
    if (exact && (vb != r.vertices_written || fb != r.faces_written)) fuzz::finding("counts differ: " + counts);
    if (!exact && fb > r.faces_written) fuzz::finding("more faces read back than written: " + counts);
    unlink(out.c_str());
  }
  return 0;
}
