// Draco (.drc) reading and writing. Draco meshes are triangle meshes with float32 attributes: polygons are
// fan-triangulated on write (counted in the report), and positions, UVs and normals are quantized as the options say.
#include "formats.h"
#include "mesh/numeric.h"

#include "atomic_file.h"
#include "file_bytes.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cmath>

namespace texmap {

namespace {

// ---- The counts a Draco header declares, checked before Draco allocates for them ----
// Draco's decoder reserves memory for the face and vertex counts of its connectivity header before reading a symbol
// (a 133-byte file asked for 3.2 GB). Those counts are read here first, following the bitstream specification
// (header, optional metadata, then the sequential or edgebreaker connectivity header), and refused when a file of
// this size cannot hold them: at most 1024 faces or vertices per byte (1/128 bit each), far beyond what any real
// encoding reaches, since positions alone take bits per vertex. The child process (below) bounds everything else.
struct HeaderReader {
  const unsigned char* p;
  const unsigned char* end;
  bool ok = true;
  uint64_t u8() {
    if (p >= end) return ok = false, 0;
    return *p++;
  }
  uint64_t u16() { return u8() | (u8() << 8); }
  uint64_t u32() { return u16() | (u16() << 16); }
  uint64_t varint() {
    uint64_t x = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const uint64_t b = u8();
      if (!ok) return 0;
      x |= (b & 0x7f) << shift;
      if (!(b & 0x80)) return x;
    }
    return ok = false, 0;
  }
  void skip(uint64_t n) {
    if (static_cast<uint64_t>(end - p) < n) ok = false, p = end;
    else p += n;
  }
  size_t left() const { return static_cast<size_t>(end - p); }
};

bool skip_metadata_element(HeaderReader& r, int depth) {
  if (depth > 32) return false;
  const uint64_t entries = r.varint();
  if (!r.ok || entries > r.left() / 2) return false;
  for (uint64_t i = 0; i < entries && r.ok; ++i) {
    r.skip(r.u8());  // key
    r.skip(r.u8());  // value
  }
  const uint64_t subs = r.varint();
  if (!r.ok || subs > r.left() / 2) return false;
  for (uint64_t i = 0; i < subs && r.ok; ++i) {
    r.skip(r.u8());  // key
    if (!skip_metadata_element(r, depth + 1)) return false;
  }
  return r.ok;
}

void check_header_counts(const std::string& path, std::string_view data) {
  HeaderReader r{reinterpret_cast<const unsigned char*>(data.data()), reinterpret_cast<const unsigned char*>(data.data()) + data.size()};
  r.skip(5);  // "DRACO"
  const uint64_t major = r.u8(), minor = r.u8();
  const uint64_t version = major * 256 + minor;
  const uint64_t type = r.u8(), method = r.u8(), flags = r.u16();
  if (!r.ok || type != draco::TRIANGULAR_MESH) return;  // Draco's own checks answer these
  if (flags & 0x8000) {
    const uint64_t n = r.varint();
    if (!r.ok || n > r.left() / 2) throw MeshError(path, "Draco metadata declares more entries than the file holds");
    for (uint64_t i = 0; i < n; ++i) {
      r.varint();  // attribute id
      if (!skip_metadata_element(r, 0)) throw MeshError(path, "Draco metadata declares more than the file holds");
    }
    if (!skip_metadata_element(r, 0)) throw MeshError(path, "Draco metadata declares more than the file holds");
  }
  auto count = [&](bool fixed32) { return fixed32 ? r.u32() : r.varint(); };
  uint64_t faces = 0, vertices = 0;
  if (method == draco::MESH_SEQUENTIAL_ENCODING) {
    const bool fixed = version < 0x0202;
    faces = count(fixed);
    vertices = count(fixed);
  } else if (method == draco::MESH_EDGEBREAKER_ENCODING) {
    r.u8();  // traversal decoder type
    if (version < 0x0202) count(version < 0x0200);  // number of new vertices
    vertices = count(version < 0x0200);
    faces = count(version < 0x0200);
  } else {
    return;
  }
  if (!r.ok) return;  // truncated: Draco's decoder says so
  const uint64_t limit = 1024 * static_cast<uint64_t>(data.size()) + 4096;
  if (faces > limit || vertices > limit)
    throw MeshError(path, "Draco header declares " + std::to_string(faces) + " faces and " + std::to_string(vertices) +
                              " vertices, more than a " + std::to_string(data.size()) + "-byte file can hold (corrupt or hostile)");
}

}  // namespace

MeshSoup decode_drc_in_process(const std::string& path, std::string_view data, Warnings& warnings) {
  check_header_counts(path, data);
  draco::DecoderBuffer buf;
  buf.Init(data.data(), data.size());
  draco::Decoder decoder;
  auto type = draco::Decoder::GetEncodedGeometryType(&buf);
  if (!type.ok()) throw MeshError(path, "not a Draco file: " + type.status().error_msg_string());
  if (type.value() != draco::TRIANGULAR_MESH)
    throw MeshError(path, "Draco file holds a point cloud, not a mesh");
  auto res = decoder.DecodeMeshFromBuffer(&buf);
  if (!res.ok()) throw MeshError(path, "cannot decode Draco mesh: " + res.status().error_msg_string());
  std::unique_ptr<draco::Mesh> dm = std::move(res).value();
  const draco::PointAttribute* pos = dm->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!pos) throw MeshError(path, "Draco mesh has no POSITION attribute");
  const draco::PointAttribute* tex = dm->GetNamedAttribute(draco::GeometryAttribute::TEX_COORD);
  const draco::PointAttribute* nrm = dm->GetNamedAttribute(draco::GeometryAttribute::NORMAL);
  const draco::PointAttribute* col = dm->GetNamedAttribute(draco::GeometryAttribute::COLOR);
  // Draco allows 1..255 components per attribute; texmap reads 3 for positions and normals, 2 for UVs, up to 4 for
  // colours, and converts no more than it has room for.
  auto check_components = [&](const draco::PointAttribute* a, int want, const char* what) {
    // Values are converted from the attribute's stored type; a bool attribute would load arbitrary bytes as bool
    // (undefined behaviour inside Draco's converter), and an unknown type has no conversion.
    if (a && (a->data_type() == draco::DT_BOOL || a->data_type() <= draco::DT_INVALID || a->data_type() > draco::DT_FLOAT64))
      throw MeshError(path, std::string("Draco ") + what + " attribute has data type " + std::to_string(a->data_type()) +
                                ", not a number type");
    if (a && a->num_components() < want)
      throw MeshError(path, std::string("Draco ") + what + " attribute has " + std::to_string(a->num_components()) +
                                " component(s), needs " + std::to_string(want));
  };
  check_components(pos, 3, "POSITION");
  check_components(tex, 2, "TEX_COORD");
  check_components(nrm, 3, "NORMAL");
  check_components(col, 1, "COLOR");
  if (col && col->num_components() > 4)
    throw MeshError(path, "Draco COLOR attribute has " + std::to_string(col->num_components()) + " components (1 to 4 are colours)");
  if (dm->num_attributes() > (1 + !!tex + !!nrm + !!col))
    warnings.add(path, std::to_string(dm->num_attributes() - (1 + !!tex + !!nrm + !!col)) + " Draco attribute(s) not kept");

  MeshSoup s;
  s.file = path;
  // One vertex per distinct position value (Draco splits points wherever any attribute differs).
  s.positions.reserve(pos->size() + kRoomVertices);  // (they become the mesh's points: mesh.h)
  s.positions.resize(pos->size());
  for (draco::AttributeValueIndex i(0); i < static_cast<uint32_t>(pos->size()); ++i) {
    float p[3] = {0, 0, 0};
    pos->ConvertValue<float>(i, 3, p);
    s.positions[i.value()] = Vec3d(p[0], p[1], p[2]);
  }
  if (tex) {
    s.uv_pool.resize(tex->size());
    for (draco::AttributeValueIndex i(0); i < static_cast<uint32_t>(tex->size()); ++i) {
      float t[2] = {0, 0};
      tex->ConvertValue<float>(i, 2, t);
      s.uv_pool[i.value()] = Vec2d(t[0], t[1]);
    }
  }
  if (nrm) {
    s.normal_pool.resize(nrm->size());
    for (draco::AttributeValueIndex i(0); i < static_cast<uint32_t>(nrm->size()); ++i) {
      float n[3] = {0, 0, 0};
      nrm->ConvertValue<float>(i, 3, n);
      s.normal_pool[i.value()] = Vec3d(n[0], n[1], n[2]);
    }
  }
  if (col) {
    s.colors.assign(pos->size(), Vec4uc(255, 255, 255, 255));
    s.color_alpha = col->num_components() >= 4;
    for (draco::PointIndex p(0); p < dm->num_points(); ++p) {
      Vec4uc c(255, 255, 255, 255);
      if (col->data_type() == draco::DT_UINT8) {
        uint8_t v[4] = {255, 255, 255, 255};
        col->ConvertValue<uint8_t>(col->mapped_index(p), col->num_components(), v);
        for (int k = 0; k < 4; ++k) c[k] = v[k];
      } else {
        float v[4] = {1, 1, 1, 1};
        col->ConvertValue<float>(col->mapped_index(p), col->num_components(), v);
        for (int k = 0; k < 4; ++k) c[k] = static_cast<unsigned char>(std::lround(std::clamp(v[k], 0.f, 1.f) * 255));
      }
      if (col->num_components() < 3) c[1] = c[2] = c[0];  // grey
      const uint32_t vi = pos->mapped_index(p).value();
      if (vi >= s.colors.size()) throw MeshError(path, "Draco point " + std::to_string(p.value()) + " has no position");
      s.colors[vi] = c;
    }
  }
  const size_t nf = dm->num_faces();
  s.corner_vertex.reserve(nf * 3);
  if (tex) s.corner_uv.reserve(nf * 3);
  if (nrm) s.corner_normal.reserve(nf * 3);
  for (draco::FaceIndex f(0); f < static_cast<uint32_t>(nf); ++f) {
    const auto& face = dm->face(f);
    for (int k = 0; k < 3; ++k) {
      if (face[k].value() >= dm->num_points())
        throw MeshError(path, "Draco face " + std::to_string(f.value()) + " names point " + std::to_string(face[k].value()) +
                                  " of " + std::to_string(dm->num_points()));
      s.corner_vertex.push_back(pos->mapped_index(face[k]).value());
      if (tex) s.corner_uv.push_back(tex->mapped_index(face[k]).value());
      if (nrm) s.corner_normal.push_back(nrm->mapped_index(face[k]).value());
    }
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  }
  return s;
}


// ---- Decoding under limits ----
// Draco's decoder trusts the counts its bitstream declares: a 161-byte file can make it allocate 6.8 GB, a 279-byte
// one decode for seconds. Parsing every encoder's bitstream to bound those counts beforehand would mean re-implementing
// Draco's format; instead the decode runs in a child process under a memory limit (RLIMIT_AS, a budget in proportion
// to the file) and a time limit (the parent kills it), and the result comes back through a pipe.
namespace {

size_t memory_budget(size_t file_bytes) { return (size_t(192) << 20) + 400 * file_bytes; }
double time_budget_seconds(size_t file_bytes) { return 1.5 + 2.0 * static_cast<double>(file_bytes) / 1e6; }

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

struct Sink {
  int fd;
  bool ok = true;
  void put(const void* p, size_t n) {
    const char* c = static_cast<const char*>(p);
    while (ok && n > 0) {
      const ssize_t w = ::write(fd, c, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) ok = false;
      else c += w, n -= static_cast<size_t>(w);
    }
  }
  template <class T> void pod(const T& x) { put(&x, sizeof x); }
  template <class T, class A> void vec(const std::vector<T, A>& v) {
    pod(static_cast<uint64_t>(v.size()));
    put(v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& t) {
    pod(static_cast<uint64_t>(t.size()));
    put(t.data(), t.size());
  }
};

struct Source {
  const std::string& bytes;
  size_t at = 0;
  void get(void* p, size_t n) {
    if (bytes.size() - at < n) throw std::runtime_error("short");
    std::memcpy(p, bytes.data() + at, n);
    at += n;
  }
  template <class T> void pod(T& x) { get(&x, sizeof x); }
  template <class T, class A> void vec(std::vector<T, A>& v) {
    uint64_t n;
    pod(n);
    if (n > (bytes.size() - at) / sizeof(T)) throw std::runtime_error("short");
    v.resize(n);
    get(v.data(), n * sizeof(T));
  }
  void str(std::string& t) {
    uint64_t n;
    pod(n);
    if (n > bytes.size() - at) throw std::runtime_error("short");
    t.assign(bytes.data() + at, n);
    at += n;
  }
};

size_t address_space_now() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long pages = 0;
  if (f) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<size_t>(pages) * static_cast<size_t>(sysconf(_SC_PAGESIZE));
}

[[noreturn]] void child_decode(int fd, const std::string& path, std::string_view data) {
  rlimit lim{};
  lim.rlim_cur = lim.rlim_max = address_space_now() + memory_budget(data.size());
  setrlimit(RLIMIT_AS, &lim);
  Sink out{fd};
  uint8_t status = 0;
  std::string message;
  MeshSoup s;
  Warnings w;
  try {
    s = decode_drc_in_process(path, data, w);
  } catch (const MeshError& e) {
    status = 1, message = e.diagnostic().message;
  } catch (const std::bad_alloc&) {
    status = 2;
  } catch (const std::exception& e) {
    status = 1, message = std::string("cannot decode Draco mesh: ") + e.what();
  }
  out.pod(status);
  out.str(message);
  if (status == 0) {
    out.pod(static_cast<uint64_t>(w.items.size()));
    for (const auto& d : w.items) out.str(d.message);
    out.pod(static_cast<uint8_t>(s.color_alpha));
    out.vec(s.positions), out.vec(s.colors), out.vec(s.uv_pool), out.vec(s.normal_pool);
    out.vec(s.face_offsets), out.vec(s.corner_vertex), out.vec(s.corner_uv), out.vec(s.corner_normal);
  }
  ::close(fd);
  _exit(out.ok ? 0 : 3);
}

}  // namespace

MeshSoup read_drc_soup(const std::string& path, Warnings& warnings) {
  const FileBytes file(path);
  return decode_drc_limited(path, file.view(), warnings);
}

MeshSoup decode_drc_limited(const std::string& path, std::string_view data, Warnings& warnings) {
  if (kSanitized || std::getenv("TEXMAP_DRACO_IN_PROCESS")) return decode_drc_in_process(path, data, warnings);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw MeshError(path, std::string("cannot start the Draco decoder: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    throw MeshError(path, std::string("cannot start the Draco decoder: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_decode(fds[1], path, data);
  }
  ::close(fds[1]);
  const double limit = time_budget_seconds(data.size());
  const auto t0 = std::chrono::steady_clock::now();
  std::string bytes;
  bool timed_out = false;
  char chunk[1 << 16];
  while (true) {
    const double left = limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int r = poll(&pfd, 1, static_cast<int>(left * 1000) + 1);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) continue;  // the loop's clock decides
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(chunk, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  char lim[160];
  if (timed_out) {
    std::snprintf(lim, sizeof lim, "Draco decoding took longer than %.1f s, the limit for a %zu-byte file (corrupt or hostile counts?)",
                  limit, data.size());
    throw MeshError(path, lim);
  }
  std::snprintf(lim, sizeof lim, "Draco decoding needed more than %zu MB, the limit for a %zu-byte file (corrupt or hostile counts?)",
                memory_budget(data.size()) >> 20, data.size());
  MeshSoup s;
  s.file = path;
  try {
    Source in{bytes};
    uint8_t status;
    std::string message;
    in.pod(status);
    in.str(message);
    if (status == 1) throw MeshError(path, message);
    if (status == 2) throw MeshError(path, lim);
    uint64_t nw;
    in.pod(nw);
    if (nw > bytes.size()) throw std::runtime_error("short");
    for (uint64_t i = 0; i < nw; ++i) {
      std::string m;
      in.str(m);
      warnings.add(path, m);
    }
    uint8_t alpha;
    in.pod(alpha);
    s.color_alpha = alpha != 0;
    in.vec(s.positions), in.vec(s.colors), in.vec(s.uv_pool), in.vec(s.normal_pool);
    in.vec(s.face_offsets), in.vec(s.corner_vertex), in.vec(s.corner_uv), in.vec(s.corner_normal);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const MeshError*>(&e)) throw;
    // The child died without finishing its answer: killed for memory (a failed allocation inside the library that
    // did not unwind), or crashed inside Draco.
    if (WIFSIGNALED(st) && WTERMSIG(st) != SIGKILL)
      throw MeshError(path, "Draco's decoder crashed on this file (signal " + std::to_string(WTERMSIG(st)) + "): it is corrupt");
    throw MeshError(path, lim);
  }
  return s;
}

namespace {

struct Corner {
  OpenMesh::HalfedgeHandle h;
  OpenMesh::VertexHandle v;
};

// Fan triangles of every face, as corner halfedges.
std::vector<std::array<OpenMesh::HalfedgeHandle, 3>> fan_triangles(const PolyMesh& om, size_t& extra) {
  std::vector<std::array<OpenMesh::HalfedgeHandle, 3>> tris;
  tris.reserve(om.n_faces());
  extra = 0;
  std::vector<OpenMesh::HalfedgeHandle> hs;
  for (auto f : om.faces()) {
    hs.clear();
    for (auto h : om.fh_range(f)) hs.push_back(h);
    for (size_t k = 1; k + 1 < hs.size(); ++k) tris.push_back({hs[0], hs[k], hs[k + 1]});
    extra += hs.size() - 3;
  }
  return tris;
}

std::unique_ptr<draco::Mesh> to_draco(const Mesh& mesh, const std::vector<std::array<OpenMesh::HalfedgeHandle, 3>>& tris) {
  const PolyMesh& om = mesh.om;
  const AttributeSet& a = mesh.attrs;
  draco::TriangleSoupMeshBuilder b;
  b.Start(static_cast<int>(tris.size()));
  const int pa = b.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int ta = a.corner_uvs ? b.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32) : -1;
  const bool has_n = a.corner_normals || a.vertex_normals;
  const int na = has_n ? b.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32) : -1;
  const int nc = a.color_alpha ? 4 : 3;
  const int ca = a.vertex_colors ? b.AddAttribute(draco::GeometryAttribute::COLOR, nc, draco::DT_UINT8, true) : -1;
  for (size_t f = 0; f < tris.size(); ++f) {
    float p[3][3], t[3][2], n[3][3];
    uint8_t c[3][4];
    for (int k = 0; k < 3; ++k) {
      const auto h = tris[f][k];
      const auto v = om.to_vertex_handle(h);
      const Vec3d& q = om.point(v);
      for (int d = 0; d < 3; ++d) p[k][d] = static_cast<float>(q[d]);
      if (ta >= 0) {
        const Vec2d uv = om.texcoord2D(h);
        t[k][0] = static_cast<float>(uv[0]), t[k][1] = static_cast<float>(uv[1]);
      }
      if (na >= 0) {
        const Vec3d nn = a.corner_normals ? om.normal(h) : om.normal(v);
        for (int d = 0; d < 3; ++d) n[k][d] = static_cast<float>(nn[d]);
      }
      if (ca >= 0) {
        const Vec4uc cc = om.color(v);
        for (int d = 0; d < 4; ++d) c[k][d] = cc[d];
      }
    }
    const draco::FaceIndex fi(static_cast<uint32_t>(f));
    b.SetAttributeValuesForFace(pa, fi, p[0], p[1], p[2]);
    if (ta >= 0) b.SetAttributeValuesForFace(ta, fi, t[0], t[1], t[2]);
    if (na >= 0) b.SetAttributeValuesForFace(na, fi, n[0], n[1], n[2]);
    if (ca >= 0) b.SetAttributeValuesForFace(ca, fi, c[0], c[1], c[2]);
  }
  return b.Finalize();
}

// Draco stores float32 and quantizes over each attribute's range (max - min, in float): a value beyond float's range,
// or a range that overflows float, crashes its encoder. Refused here, before anything is written.
void check_float_range(const Mesh& mesh, const std::string& path, const WriteOptions& opt) {
  const PolyMesh& om = mesh.om;
  constexpr double kFloatMax = 3.0e38;
  auto check = [&](const double* x, int n, double lo[], double hi[], const std::string& what) {
    for (int d = 0; d < n; ++d) {
      if (!(std::abs(x[d]) <= kFloatMax))
        throw MeshError(path, what + ": value " + std::to_string(x[d]) + " is beyond the float32 range Draco stores");
      lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
    }
  };
  auto check_span = [&](const double lo[], const double hi[], int n, int bits, const char* what, const char* option) {
    for (int d = 0; d < n; ++d)
      if (bits > 0 && hi[d] - lo[d] > kFloatMax / 2)
        throw MeshError(path, std::string("the ") + what + " span " + std::to_string(hi[d] - lo[d]) +
                                  ", too wide for Draco's quantization (write with " + field(option) + " 0, or another format)");
  };
  double plo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, phi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (auto v : om.vertices()) check(om.point(v).data(), 3, plo, phi, "vertex " + std::to_string(v.idx()));
  check_span(plo, phi, 3, opt.draco_position_bits, "positions", "WriteOptions::draco_position_bits");
  if (mesh.attrs.corner_uvs) {
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (auto h : om.halfedges())
      if (!om.is_boundary(h)) check(om.texcoord2D(h).data(), 2, lo, hi, "texture coordinate of corner " + std::to_string(h.idx()));
    check_span(lo, hi, 2, opt.draco_texcoord_bits, "texture coordinates", "WriteOptions::draco_texcoord_bits");
  }
  double nlo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, nhi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  if (mesh.attrs.corner_normals)
    for (auto h : om.halfedges())
      if (!om.is_boundary(h)) check(om.normal(h).data(), 3, nlo, nhi, "normal of corner " + std::to_string(h.idx()));
  if (mesh.attrs.vertex_normals && !mesh.attrs.corner_normals)
    for (auto v : om.vertices()) check(om.normal(v).data(), 3, nlo, nhi, "normal of vertex " + std::to_string(v.idx()));
}

}  // namespace

void configure_draco_encoder(draco::Encoder& enc, const WriteOptions& opt) {
  if (opt.draco_position_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::POSITION, opt.draco_position_bits);
  if (opt.draco_texcoord_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, opt.draco_texcoord_bits);
  if (opt.draco_normal_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, opt.draco_normal_bits);
  if (opt.draco_color_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::COLOR, opt.draco_color_bits);
  enc.SetSpeedOptions(opt.draco_speed, opt.draco_speed);
}

void write_drc(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report) {
  auto check_bits = [&](int bits, const char* what) {
    if (bits < 0 || bits > 30) throw UsageError(field(("WriteOptions::draco_" + std::string(what) + "_bits").c_str()) + " must be 0 (off) or 1..30");
  };
  check_bits(opt.draco_position_bits, "position");
  check_bits(opt.draco_texcoord_bits, "texcoord");
  check_bits(opt.draco_normal_bits, "normal");
  if (opt.draco_speed < 0 || opt.draco_speed > 10) throw UsageError(field("WriteOptions::draco_speed") + " must be 0..10");
  const PolyMesh& om = mesh.om;
  // (Draco's own words for this were "All triangles are degenerate", after the encoding was tried.)
  if (om.n_faces() == 0)
    throw MeshError(path, "the mesh has no faces, and Draco's mesh encoding needs them (a point cloud: write .ply or .obj)");
  check_float_range(mesh, path, opt);
  size_t extra = 0;
  const auto tris = fan_triangles(om, extra);
  report.faces_triangulated = extra;
  report.faces_written = tris.size();
  std::unique_ptr<draco::Mesh> dm = to_draco(mesh, tris);
  if (!dm) throw MeshError(path, "Draco could not build the mesh");
  draco::Encoder enc;
  configure_draco_encoder(enc, opt);
  draco::EncoderBuffer out;
  draco::Status st = enc.EncodeMeshToBuffer(*dm, &out);
  if (!st.ok()) throw MeshError(path, "Draco encoding failed: " + st.error_msg_string());
  report.vertices_written = dm->GetNamedAttribute(draco::GeometryAttribute::POSITION)->size();

  // Measure the error quantization introduced, corner by corner. Edgebreaker reorders faces and points, so the
  // measurement decodes a sequential encoding with the same quantization (same quantized values, order kept).
  draco::Encoder seq;
  configure_draco_encoder(seq, opt);
  seq.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
  draco::EncoderBuffer sbuf;
  if (seq.EncodeMeshToBuffer(*dm, &sbuf).ok()) {
    draco::DecoderBuffer db;
    db.Init(sbuf.data(), sbuf.size());
    draco::Decoder dec;
    auto r = dec.DecodeMeshFromBuffer(&db);
    if (r.ok() && r.value()->num_faces() == tris.size()) {
      const draco::Mesh& m2 = *r.value();
      const auto* p2 = m2.GetNamedAttribute(draco::GeometryAttribute::POSITION);
      const auto* t2 = m2.GetNamedAttribute(draco::GeometryAttribute::TEX_COORD);
      const auto* n2 = m2.GetNamedAttribute(draco::GeometryAttribute::NORMAL);
      double dp = 0, dt = 0, dn = 0;
      for (size_t f = 0; f < tris.size(); ++f) {
        const auto& face = m2.face(draco::FaceIndex(static_cast<uint32_t>(f)));
        for (int k = 0; k < 3; ++k) {
          const auto h = tris[f][k];
          const auto v = om.to_vertex_handle(h);
          float q[3];
          p2->ConvertValue<float>(p2->mapped_index(face[k]), 3, q);
          dp = std::max(dp, (Vec3d(q[0], q[1], q[2]) - om.point(v)).norm());
          if (t2) {
            float t[2];
            t2->ConvertValue<float>(t2->mapped_index(face[k]), 2, t);
            const Vec2d uv = om.texcoord2D(h);
            dt = std::max({dt, std::abs(t[0] - uv[0]), std::abs(t[1] - uv[1])});
          }
          if (n2) {
            float n[3];
            n2->ConvertValue<float>(n2->mapped_index(face[k]), 3, n);
            Vec3d a(n[0], n[1], n[2]);
            Vec3d b = mesh.attrs.corner_normals ? om.normal(h) : om.normal(v);
            if (a.norm() > 0 && b.norm() > 0) {
              dn = std::max(dn, angle_between(a, b) * 180.0 / M_PI);
            }
          }
        }
      }
      report.max_position_error = dp;
      report.max_uv_error = dt;
      report.max_normal_error_deg = dn;
    }
  }
  if (extra > 0) report.notes.push_back("Draco holds triangles only: " + std::to_string(extra) + " extra triangle(s) from polygons");

  AtomicFile af(path);
  OutFile f(af);
  f.write(out.data(), out.size());
  f.close();
  af.commit();
}

}  // namespace texmap
