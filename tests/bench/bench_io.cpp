// I/O benchmark: writes and reads a generated sphere of about N triangles (default 2 million) in OBJ, binary PLY
// and Draco and prints MB/s, vertices/s and peak memory per step. Each step runs in its own child process so its
// peak RSS is its own.  Usage: texmap_bench_io [--triangles N] [--dir DIR] [--csv FILE]
#include "mesh/mesh_io.h"
#include "cli/malloc_tunables.h"
#include "tests/support/child_process.h"
#include "tests/support/shapes.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <tiny_obj_loader.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <malloc.h>
#include <string>

using namespace texmap;

namespace {

struct Row {
  double seconds = 0;
  long peak_kb = 0;
  size_t vertices = 0;
  int ok = 0;
};

// Runs fn in a forked child; returns its wall time, vertices handled and peak RSS.
template <class F>
Row in_child(F fn) {
  return test::run_in_child<Row>([&] {
    Row r;
    const auto t0 = std::chrono::steady_clock::now();
    r.vertices = fn();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  });
}

}  // namespace

int main(int argc, char** argv) {
  texmap::reexec_with_malloc_tunables(argv);  // as the texmap CLI does
  long triangles = 2000000;
  std::string dir = std::filesystem::temp_directory_path().string();
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--triangles")) triangles = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dir")) dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--csv")) csv = argv[i + 1];
  }
  // A lat-long sphere of triangles: 2 * seg * (rings - 1) triangles with rings = seg / 2.
  const int seg = std::max(8, static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles)))));
  const int rings = seg / 2 + 1;
  Mesh m = shapes::uv_sphere(seg, rings, 1.0, Vec3d(0, 0, 0), true);
  m.attrs.corner_uvs = true;
  m.attrs.vertex_normals = true;
  request_attributes(m);
  for (auto v : m.om.vertices()) m.om.set_normal(v, m.om.point(v));
  for (auto h : m.om.halfedges())
    if (!m.om.is_boundary(h)) {
      const Vec3d p = m.om.point(m.om.to_vertex_handle(h));
      m.om.set_texcoord2D(h, Vec2d(0.5 + 0.5 * std::atan2(p[1], p[0]) / M_PI, 0.5 + std::asin(std::clamp(p[2], -1.0, 1.0)) / M_PI));
    }
  std::printf("mesh: %zu vertices, %zu triangles\n\n", m.om.n_vertices(), m.om.n_faces());
  std::printf("| format | step | seconds | MB | MB/s | Mvertices/s | peak MB |\n|---|---|---|---|---|---|---|\n");
  FILE* out = csv.empty() ? nullptr : std::fopen(csv.c_str(), "w");
  if (out) std::fprintf(out, "format,step,seconds,megabytes,mb_per_s,mvertices_per_s,peak_mb\n");
  int failures = 0;
  auto row = [&](const std::string& name, const char* step, const Row& r, const std::string& path) {
    if (!r.ok) {
      ++failures;
      std::printf("| %s | %s | failed |\n", name.c_str(), step);
      return;
    }
    const double mb = std::filesystem::file_size(path) / 1e6;
    std::printf("| %s | %s | %.3f | %.1f | %.1f | %.2f | %.0f |\n", name.c_str(), step, r.seconds, mb, mb / r.seconds,
                r.vertices / r.seconds / 1e6, r.peak_kb / 1024.0);
    if (out)
      std::fprintf(out, "%s,%s,%.4f,%.2f,%.2f,%.3f,%.1f\n", name.c_str(), step, r.seconds, mb, mb / r.seconds,
                   r.vertices / r.seconds / 1e6, r.peak_kb / 1024.0);
  };
  const char* exts[4] = {"obj", "ply", "drc", "glb"};
  auto path_of = [&](const char* ext) { return dir + "/texmap_bench." + ext; };
  // Writes first (their peak includes the mesh being written), then the mesh is freed so that each read's
  // peak is the reader's own.
  for (const char* ext : exts) row(ext, "write", in_child([&]() -> size_t { return write_mesh(m, path_of(ext)).vertices_written; }), path_of(ext));
  m = Mesh();
  malloc_trim(0);
  for (const char* ext : exts) {
    const std::string path = path_of(ext);
    row(ext, "read", in_child([&]() -> size_t {
          Warnings w;
          return read_mesh(path, w).om.n_vertices();
        }), path);
    if (std::string(ext) == "obj") {
      // Peers on the same file, same run: OpenMesh 9's reader (double traits, per-corner UVs kept) and
      // tinyobjloader (parse only, no mesh built).
      row("obj (OpenMesh 9 reader)", "read", in_child([&]() -> size_t {
            PolyMesh om;
            om.request_halfedge_texcoords2D();
            om.request_vertex_normals();
            OpenMesh::IO::Options o = OpenMesh::IO::Options::FaceTexCoord | OpenMesh::IO::Options::VertexNormal;
            return OpenMesh::IO::read_mesh(om, path, o) ? om.n_vertices() : 0;
          }), path);
      row("obj (tinyobjloader parse only)", "read", in_child([&]() -> size_t {
            tinyobj::ObjReaderConfig cfg;
            cfg.triangulate = false;
            tinyobj::ObjReader reader;
            return reader.ParseFromFile(path, cfg) ? reader.GetAttrib().vertices.size() / 3 : 0;
          }), path);
    }
  }
  for (const char* ext : exts) std::filesystem::remove(path_of(ext));
  if (out) std::fclose(out);
  return failures ? 1 : 0;
}
