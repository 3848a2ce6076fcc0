// I/O benchmark: writes and reads a generated sphere of about N triangles (default 2 million) in OBJ, binary PLY
// and Draco and prints MB/s, vertices/s and peak memory per step. Each step runs in its own child process so its
// peak RSS is its own.  Usage: texmap_bench_io [--triangles N] [--dir DIR] [--csv FILE]
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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
  int pipefd[2];
  if (pipe(pipefd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipefd[0]);
    Row r;
    const auto t0 = std::chrono::steady_clock::now();
    r.vertices = fn();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.ok = 1;
    if (write(pipefd[1], &r, sizeof r) != sizeof r) _exit(1);
    _exit(0);
  }
  close(pipefd[1]);
  Row r;
  if (read(pipefd[0], &r, sizeof r) != sizeof r) r.ok = 0;
  close(pipefd[0]);
  int st = 0;
  struct rusage ru {};
  wait4(pid, &st, 0, &ru);
  r.peak_kb = ru.ru_maxrss;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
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
  for (const char* ext : {"obj", "ply", "drc"}) {
    const std::string path = dir + "/texmap_bench." + ext;
    for (int step = 0; step < 2; ++step) {
      Row r = in_child([&]() -> size_t {
        if (step == 0) return write_mesh(m, path).vertices_written;
        Warnings w;
        return read_mesh(path, w).om.n_vertices();
      });
      if (!r.ok) {
        ++failures;
        std::printf("| %s | %s | failed |\n", ext, step ? "read" : "write");
        continue;
      }
      const double mb = std::filesystem::file_size(path) / 1e6;
      std::printf("| %s | %s | %.3f | %.1f | %.1f | %.2f | %.0f |\n", ext, step ? "read" : "write", r.seconds, mb,
                  mb / r.seconds, r.vertices / r.seconds / 1e6, r.peak_kb / 1024.0);
      if (out)
        std::fprintf(out, "%s,%s,%.4f,%.2f,%.2f,%.3f,%.1f\n", ext, step ? "read" : "write", r.seconds, mb, mb / r.seconds,
                     r.vertices / r.seconds / 1e6, r.peak_kb / 1024.0);
    }
    std::filesystem::remove(path);
  }
  if (out) std::fclose(out);
  return failures ? 1 : 0;
}
