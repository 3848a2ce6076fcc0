// Wavefront OBJ reading and writing.
//
// Written here rather than through OpenMesh's OBJ reader because (1) errors must name the file and line,
// (2) OpenMesh's reader keeps one `vt` per vertex unless told otherwise and silently skips bad indices, and
// (3) a from_chars/to_chars parser and writer is several times faster on large files (see the README's I/O table).
#include "formats.h"

#include "atomic_file.h"
#include "bulk_vector.h"
#include "block_writer.h"
#include "file_bytes.h"
#include "mesh_soup.h"
#include "obj_parallel_read.h"
#include "obj_tokens.h"
#include "text_number.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <unordered_map>
#include <charconv>
#include <climits>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace texmap {
MeshSoup read_obj_soup(const std::string& path, Warnings& warnings) {
  const FileBytes file(path);
  const std::string_view data = file.view();
  MeshSoup s;
  s.file = path;
  s.index_base = 1;
  const char* p = data.data();
  const char* const end = p + data.size();
  long line = 0;
  bool any_color = false, warned_w = false, warned_unknown = false;
  size_t ignored_statements = 0;
  std::map<std::string, size_t> unsupported_tags;
  BulkVector<int64_t> uv_of_corner, n_of_corner;
  bool any_uv = false, any_n = false;
  // o / g / usemtl / s: the statement in force for each kind, as an index into s.groups.names (-1: none yet).
  std::array<int, 4> group_state{-1, -1, -1, -1};
  bool track_groups = false;
  std::unordered_map<std::string, int> group_index[4];
  // Lines are found again only when a message needs one.
  s.locate_line = [path](char kind, size_t index) -> long {
    try {
      const FileBytes again(path);
      const std::string_view d = again.view();
      size_t seen = 0;
      long ln = 0;
      for (size_t i = 0; i < d.size();) {
        ++ln;
        size_t e = d.find('\n', i);
        if (e == std::string_view::npos) e = d.size();
        size_t k = i;
        while (k < e && (d[k] == ' ' || d[k] == '\t')) ++k;
        if (k + 1 < e && d[k] == kind && (d[k + 1] == ' ' || d[k + 1] == '\t') && seen++ == index) return ln;
        i = e + 1;
      }
    } catch (const MeshError&) {
    }
    return -1;
  };

  // A large file of geometry only: parsed in parallel (obj_parallel_read.h); anything else, serially below.
  if (data.size() >= kObjParallelMinBytes) {
    const size_t threads = static_cast<size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
    if (parse_obj_geometry_parallel(data, std::max<size_t>(size_t(1) << 20, data.size() / (8 * threads)), s)) return s;
  }
  // (after the parallel parse, which looks for NUL bytes in each chunk beside its count and leaves such a file to
  // this one: a serial scan of the whole file was 20-40 ms of a 107 MB read with the other core idle)
  if (memchr(data.data(), '\0', data.size()) != nullptr)
    throw MeshError(path, "not a text OBJ file (contains NUL bytes)");
  // Reserve from a quick count of statements (no reallocation while parsing a large file).
  {
    size_t nv = 0, nvt = 0, nvn = 0, nf = 0;
    for (const char* q = p; q < end;) {
      if (q + 1 < end && q[0] == 'v') {
        if (q[1] == ' ' || q[1] == '\t') ++nv;
        else if (q[1] == 't') ++nvt;
        else if (q[1] == 'n') ++nvn;
      } else if (q + 1 < end && q[0] == 'f' && (q[1] == ' ' || q[1] == '\t')) {
        ++nf;
      }
      const char* nl = obj_line_end(q, end);
      q = nl < end ? nl + 1 : end;
    }
    s.positions.reserve(nv + kRoomVertices);  // (they become the mesh's points: mesh.h)
    s.uv_pool.reserve(nvt);
    s.normal_pool.reserve(nvn);
    s.face_offsets.reserve(nf + 1);
    s.corner_vertex.reserve(nf * 3 + nf / 2);
  }
  while (p < end) {
    ++line;
    const char* eol = obj_line_end(p, end);
    const char* q = p;
    while (q < eol && obj_is_space(*q)) ++q;
    const char* le = eol;
    while (le > q && obj_is_space(le[-1])) --le;
    p = eol + 1;
    if (q >= le || *q == '#') continue;
    const char* kw = q;
    while (q < le && !obj_is_space(*q)) ++q;
    const size_t kwlen = q - kw;
    auto fail = [&](const std::string& msg) { throw MeshError(path, line, msg); };
    // A comment after a statement's numbers ("v 1 2 3 # top", "f 1 2 3#quad", as CGAL's and other exporters' files
    // have): the numbers end at the '#'. Names (usemtl, mtllib, o, g) may hold a '#' and are left whole. (The parallel
    // reader sees such a line as unusual and hands the file to this one.)
    const bool numbers_only = (kwlen == 1 && (kw[0] == 'v' || kw[0] == 'f' || kw[0] == 'l' || kw[0] == 'p')) ||
                              (kwlen == 2 && kw[0] == 'v' && (kw[1] == 't' || kw[1] == 'n' || kw[1] == 'p'));
    if (numbers_only)
      if (const char* hash = static_cast<const char*>(memchr(q, '#', static_cast<size_t>(le - q)))) {
        le = hash;
        while (le > q && obj_is_space(le[-1])) --le;
      }

    if (kwlen == 1 && kw[0] == 'v') {
      double x[7];
      int n = 0;
      while (n < 7 && parse_number(q, le, x[n])) ++n;
      while (q < le && obj_is_space(*q)) ++q;
      if (n < 3 || q != le) fail("cannot read vertex: expected 'v x y z' (optionally 'w' or 'r g b')");
      s.positions.emplace_back(x[0], x[1], x[2]);
      if (n == 6) {
        if (!any_color) {
          s.colors.assign(s.positions.size() - 1, Vec4uc(255, 255, 255, 255));
          any_color = true;
        }
        Vec4uc c(255, 255, 255, 255);
        for (int i = 0; i < 3; ++i) {
          if (!std::isfinite(x[3 + i])) fail("vertex colour is not finite");
          c[i] = static_cast<unsigned char>(std::lround(std::clamp(x[3 + i], 0.0, 1.0) * 255.0));
        }
        s.colors.push_back(c);
      } else {
        if (n == 4 && x[3] != 1.0 && !warned_w) {
          warnings.add(path, line, "vertex weight 'w' is not kept");
          warned_w = true;
        }
        if (n != 3 && n != 4) fail("cannot read vertex: expected 3, 4 or 6 numbers, found " + std::to_string(n));
        if (any_color) s.colors.emplace_back(255, 255, 255, 255);
      }
    } else if (kwlen == 2 && kw[0] == 'v' && kw[1] == 't') {
      double x[3] = {0, 0, 0};
      int n = 0;
      while (n < 3 && parse_number(q, le, x[n])) ++n;
      while (q < le && obj_is_space(*q)) ++q;
      if (n < 1 || q != le) fail("cannot read texture coordinate: expected 'vt u v'");
      s.uv_pool.emplace_back(x[0], x[1]);
    } else if (kwlen == 2 && kw[0] == 'v' && kw[1] == 'n') {
      double x[3];
      int n = 0;
      while (n < 3 && parse_number(q, le, x[n])) ++n;
      while (q < le && obj_is_space(*q)) ++q;
      if (n != 3 || q != le) fail("cannot read normal: expected 'vn x y z'");
      s.normal_pool.emplace_back(x[0], x[1], x[2]);
    } else if (kwlen == 1 && kw[0] == 'f') {
      size_t count = 0;
      while (true) {
        while (q < le && obj_is_space(*q)) ++q;
        if (q >= le) break;
        long long idx[3] = {0, 0, 0};
        bool has[3];
        if (!parse_obj_corner(q, le, idx, has)) fail("cannot read face: corners must be 'v', 'v/vt', 'v//vn' or 'v/vt/vn'");
        const size_t pools[3] = {s.positions.size(), s.uv_pool.size(), s.normal_pool.size()};
        const char* names[3] = {"vertex", "texture coordinate", "normal"};
        int64_t resolved[3] = {-1, -1, -1};
        for (int i = 0; i < 3; ++i) {
          if (!has[i]) continue;
          if (idx[i] == 0) fail(std::string(names[i]) + " index 0 is invalid (OBJ numbers from 1)");
          if (idx[i] < 0) {
            // Compared without negating: -INT64_MIN does not exist.
            if (idx[i] < -static_cast<long long>(pools[i]))
              fail(std::string(names[i]) + " index " + std::to_string(idx[i]) + " is out of range (only " +
                   std::to_string(pools[i]) + " defined so far)");
            resolved[i] = static_cast<int64_t>(pools[i]) + idx[i];
          } else {
            resolved[i] = idx[i] - 1;  // range checked in build_mesh (OBJ allows forward references there)
          }
        }
        // Per-corner UV and normal indices are kept only once some corner has one.
        if (has[1] && !any_uv) uv_of_corner.reserve(s.corner_vertex.capacity()), uv_of_corner.assign(s.corner_vertex.size(), -1), any_uv = true;
        if (has[2] && !any_n) n_of_corner.reserve(s.corner_vertex.capacity()), n_of_corner.assign(s.corner_vertex.size(), -1), any_n = true;
        s.corner_vertex.push_back(resolved[0]);
        if (any_uv) uv_of_corner.push_back(resolved[1]);
        if (any_n) n_of_corner.push_back(resolved[2]);
        ++count;
      }
      s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
      if (track_groups) s.groups.face.push_back(group_state);
    } else if ((kwlen == 1 && (kw[0] == 'o' || kw[0] == 'g' || kw[0] == 's')) || (kwlen == 6 && !memcmp(kw, "usemtl", 6))) {
      // The argument, as written (trimmed): a name, several group names, or a smoothing group number / "off".
      while (q < le && obj_is_space(*q)) ++q;
      const char* ae = le;
      while (ae > q && obj_is_space(ae[-1])) --ae;
      const std::string arg(q, ae);
      const int kind = kw[0] == 'o' ? FaceGroups::Object : kw[0] == 'g' ? FaceGroups::Group : kw[0] == 's' ? FaceGroups::Smoothing
                                                                                                         : FaceGroups::Material;
      if (!track_groups) {  // the faces so far are in none
        track_groups = true;
        s.groups.face.assign(s.num_faces(), std::array<int, 4>{-1, -1, -1, -1});
      }
      if (arg.empty() || (kind == FaceGroups::Smoothing && (arg == "off" || arg == "0"))) {
        group_state[kind] = -1;
      } else {
        const auto [it, fresh] = group_index[kind].emplace(arg, static_cast<int>(s.groups.names[kind].size()));
        if (fresh) s.groups.names[kind].push_back(arg);
        group_state[kind] = it->second;
      }
    } else if (kwlen == 6 && !memcmp(kw, "mtllib", 6)) {
      while (q < le && obj_is_space(*q)) ++q;
      const char* ae = le;
      while (ae > q && obj_is_space(ae[-1])) --ae;
      if (ae > q) s.groups.mtllibs.emplace_back(q, ae);
      s.groups.mtllib_dir = std::filesystem::path(path).parent_path().string();
    } else if (kwlen == 1 && (kw[0] == 'l' || kw[0] == 'p')) {
      ++ignored_statements;
    } else if (kwlen == 2 && kw[0] == 'v' && kw[1] == 'p') {
      ++ignored_statements;
    } else if (kwlen == 1 && kw[0] == 't') {
      // OpenSubdiv's tags: t NAME nint/nfloat/nstring ints... floats...
      while (q < le && obj_is_space(*q)) ++q;
      const char* name = q;
      while (q < le && !obj_is_space(*q)) ++q;
      const std::string tag = excerpt(std::string(name, q), 40);
      size_t cnt[3] = {0, 0, 0};
      for (int i = 0; i < 3; ++i) {
        while (q < le && (obj_is_space(*q) || (i > 0 && *q == '/'))) ++q;
        const char* st = q;
        while (q < le && *q >= '0' && *q <= '9') ++q;
        if (q == st) fail("tag '" + tag + "': expected the argument counts 'ints/floats/strings'");
        const auto r = std::from_chars(st, q, cnt[i]);
        if (r.ec != std::errc()) cnt[i] = SIZE_MAX;
      }
      // Each argument takes at least two characters of the line: a count the line cannot hold is refused before
      // anything is allocated.
      const size_t room = static_cast<size_t>(le - q) / 2 + 1;
      if (cnt[0] > room || cnt[1] > room || cnt[0] + cnt[1] > room)
        fail("tag '" + tag + "': its counts announce more arguments than the line holds");
      static const char* const kKnown[] = {"crease", "corner", "hole", "interpolateboundary", "facevaryinginterpolateboundary",
                                           "creasemethod", "smoothtriangles"};
      bool known = false;
      for (const char* k : kKnown) known = known || tag == k;
      if (!known) {  // hedit, facevaryingpropagatecorners, ...: counted, and named in one warning per tag
        ++unsupported_tags[tag];
        continue;
      }
      std::vector<double> ints(cnt[0]), floats(cnt[1]);
      for (double& x : ints)
        if (!parse_number(q, le, x) || x != std::floor(x) || x < 0 || x > 2147483647.0)
          fail("tag '" + tag + "': expected " + std::to_string(ints.size()) + " index argument(s) (integers 0 .. 2147483647)");
      for (double& x : floats)
        if (!parse_number(q, le, x) || !std::isfinite(x) || x < 0) fail("tag '" + tag + "': expected " + std::to_string(floats.size()) + " sharpness value(s) >= 0");
      std::vector<std::string> strings;
      for (size_t i = 0; i < cnt[2]; ++i) {
        while (q < le && obj_is_space(*q)) ++q;
        const char* b = q;
        while (q < le && !obj_is_space(*q)) ++q;
        if (q == b) fail("tag '" + tag + "': expected " + std::to_string(cnt[2]) + " string argument(s)");
        strings.emplace_back(b, q);
      }
      auto one_int = [&](int max) {
        if (ints.size() != 1 || ints[0] > max)
          fail("tag '" + tag + "': expected one integer 0.." + std::to_string(max) + " ('t " + tag + " 1/0/0 N')");
        return static_cast<int>(ints[0]);
      };
      auto one_string = [&](const char* a, const char* b) {
        if (strings.size() != 1 || (strings[0] != a && strings[0] != b))
          fail("tag '" + tag + "': expected '" + a + "' or '" + b + "' ('t " + tag + " 0/0/1 " + a + "')");
        return strings[0] == a ? 0 : 1;
      };
      if (tag == "crease") {
        // OpenSubdiv's own reader (regression/common/far_utils.h) takes the vertices in pairs, one edge each; RenderMan's
        // crease tag is a chain. The counts decide where they can: one sharpness per pair, or one per chain edge; with
        // one sharpness for more than two vertices, an even count is read as OpenSubdiv reads it (pairs), an odd one
        // can only be a chain. Either guess is said.
        const size_t ni = ints.size(), nfl = floats.size();
        const bool pairs_fit = ni % 2 == 0 && (nfl == 1 || nfl == ni / 2), chain_fit = nfl == 1 || nfl == ni - 1;
        if (ni < 2 || (!pairs_fit && !chain_fit))
          fail("tag 'crease': expected vertex pairs with one sharpness each (or one for all), or a chain with one per edge");
        const bool pairs = nfl == 1 ? ni % 2 == 0 : pairs_fit;
        if (ni > 2 && nfl == 1)
          warnings.add(path, line, std::string("tag 'crease' with ") + std::to_string(ni) + " vertices and one sharpness: read as " +
                                       (pairs ? "vertex pairs, as OpenSubdiv's shape reader does" : "a chain (an odd count cannot be pairs)"));
        if (pairs) {
          for (size_t i = 0; i + 1 < ni; i += 2) {
            s.sharpness.crease_edges.emplace_back(static_cast<int>(ints[i]), static_cast<int>(ints[i + 1]));
            s.sharpness.crease_sharpness.push_back(nfl == 1 ? floats[0] : floats[i / 2]);
          }
        } else {
          for (size_t i = 0; i + 1 < ni; ++i) {
            s.sharpness.crease_edges.emplace_back(static_cast<int>(ints[i]), static_cast<int>(ints[i + 1]));
            s.sharpness.crease_sharpness.push_back(nfl == 1 ? floats[0] : floats[i]);
          }
        }
      } else if (tag == "corner") {
        if (ints.empty() || (floats.size() != 1 && floats.size() != ints.size())) fail("tag 'corner': expected vertices and sharpness");
        for (size_t i = 0; i < ints.size(); ++i) {
          s.sharpness.corner_vertices.push_back(static_cast<int>(ints[i]));
          s.sharpness.corner_sharpness.push_back(floats.size() == 1 ? floats[0] : floats[i]);
        }
      } else if (tag == "hole") {
        for (double f : ints) s.sharpness.hole_faces.push_back(static_cast<int>(f));
      } else if (tag == "interpolateboundary") {
        s.sharpness.vtx_boundary = one_int(2);
      } else if (tag == "facevaryinginterpolateboundary") {
        s.sharpness.fvar_boundary = one_int(5);
      } else if (tag == "creasemethod") {
        s.sharpness.crease_method = one_string("normal", "chaikin");
      } else if (tag == "smoothtriangles") {
        s.sharpness.smooth_triangles = one_string("catmark", "smooth");
      }
    } else if (!warned_unknown) {
      warnings.add(path, line, "unknown statement '" + excerpt(std::string(kw, kwlen), 40) + "' ignored");
      warned_unknown = true;
    }
  }
  if (any_uv) s.corner_uv = std::move(uv_of_corner);
  if (any_n) s.corner_normal = std::move(n_of_corner);
  for (const auto& [name, count] : unsupported_tags)
    warnings.add(path, std::to_string(count) + " 't " + name + "' tag(s) not supported by texmap: ignored");
  if (ignored_statements > 0)
    warnings.add(path, std::to_string(ignored_statements) +
                           " line, point or parameter-space statement(s) (l, p, vp) are not kept: texmap models faces");
  return s;
}

namespace {

// The mtllib lines of an OBJ written to `path`: each library as the input named it, relative to the output's folder
// (or, with opt.copy_materials, copied beside the output and named by its file name). A copy never replaces a
// different file of that name.
std::vector<std::string> material_libraries(const FaceGroups& g, const std::string& path, const WriteOptions& opt,
                                            WriteReport& report) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  const fs::path out_dir = fs::absolute(fs::path(path)).parent_path().lexically_normal();
  const fs::path in_dir = fs::absolute(fs::path(g.mtllib_dir.empty() ? "." : g.mtllib_dir)).lexically_normal();
  for (const std::string& lib : g.mtllibs) {
    const fs::path src = (in_dir / lib).lexically_normal();
    if (!opt.copy_materials) {
      out.push_back(in_dir == out_dir ? lib : src.lexically_relative(out_dir).generic_string());
      continue;
    }
    const fs::path dst = out_dir / src.filename();
    std::error_code ec;
    if (!fs::exists(src, ec)) {
      report.notes.push_back("material library " + src.string() + " does not exist: referenced, not copied");
      out.push_back(src.lexically_relative(out_dir).generic_string());
      continue;
    }
    if (!fs::equivalent(src, dst, ec)) {
      if (fs::exists(dst, ec)) {
        const FileBytes a(src.string()), b(dst.string());
        if (a.view() != b.view())
          throw MeshError(dst.string(), "cannot copy the material library " + src.string() + " here: a different file of that name exists");
      } else {
        const FileBytes bytes(src.string());
        AtomicFile af(dst.string());
        OutFile f(af);
        f.write(bytes.view().data(), bytes.view().size());
        f.close();
        af.commit();
        report.notes.push_back("copied the material library " + src.string() + " to " + dst.string() +
                               " (the textures it names are not copied)");
      }
    }
    out.push_back(src.filename().string());
  }
  return out;
}

}  // namespace

void write_obj(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report) {
  const PolyMesh& om = mesh.om;
  const AttributeSet& a = mesh.attrs;
  AtomicFile af(path);
  OutFile out(af);
  std::string buf;
  buf.reserve(1 << 20);
  auto flush = [&](bool force) {
    if (force || buf.size() > (1 << 20) - 256) {
      out.write(buf);
      buf.clear();
    }
  };
  buf += "# written by texmap\n";
  const FaceGroups& groups = mesh.groups;
  for (const std::string& lib : material_libraries(groups, path, opt, report)) buf += "mtllib " + lib + "\n";
  flush(true);
  BlockWriter text(out);  // the v, vt and f lines: one writing thread for all three runs
  text.blocks(om.n_vertices(), [&](size_t b, size_t e, TextBlock& t) {
    for (size_t i = b; i < e; ++i) {
      const OpenMesh::VertexHandle v(static_cast<int>(i));
      char* p = t.room(3 + 6 * kNumberRoom);
      *p++ = 'v';
      p = put_numbers(p, om.point(v), 3);
      if (a.vertex_colors) {
        const Vec4uc c = om.color(v);
        p = put_numbers(p, Vec3d(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0), 3);
      }
      *p++ = '\n';
      t.commit(p);
    }
  });
  if (a.vertex_colors && a.color_alpha) report.notes.push_back("OBJ has no alpha channel: vertex alpha not written");

  // One `vt` (and `vn` for corner normals) per distinct value among the corners of each vertex, in vertex order and,
  // at each vertex, in the order its corners are circulated. One pass over the vertices, in blocks, writes those
  // lines and counts each vertex's values; a prefix sum of the counts gives the number of each vertex's first value.
  // A face line's corner takes its vertex's first number when the vertex has one value (every vertex off a seam);
  // the corners of vertices with several are numbered by the pass, in circulation order, in a list of their own
  // (every corner's number was kept before: 24 MB of a 2M-triangle mesh at the write's peak, for the few vertices on a
  // seam).
  const size_t nv = om.n_vertices();
  constexpr size_t kVertexBlock = 4096;
  // Per vertex: how many distinct values it has, then (after the pass) how many the vertices before it have; entry nv
  // then holds the total. (32-bit: halfedge indices are ints, so no number of values reaches 2^31; BulkVector: each
  // entry is set by the pass below before anything reads it.)
  BulkVector<uint32_t> vt_first(a.corner_uvs ? nv + 1 : 0), vn_first(a.corner_normals ? nv + 1 : 0);
  // The vertices with several values, ascending, where their corners' numbers start in `number`, and the numbers
  // (each corner's among its vertex's values, in circulation order); filled per block of vertices, then joined.
  struct SeveralValues {
    std::vector<uint32_t> vertex, at, number;
    void keep(size_t v, const std::vector<uint32_t>& ids) {
      vertex.push_back(static_cast<uint32_t>(v)), at.push_back(static_cast<uint32_t>(number.size()));
      number.insert(number.end(), ids.begin(), ids.end());
    }
    void add(const SeveralValues& o) {
      for (size_t i = 0; i < o.vertex.size(); ++i) vertex.push_back(o.vertex[i]), at.push_back(static_cast<uint32_t>(number.size() + o.at[i]));
      number.insert(number.end(), o.number.begin(), o.number.end());
    }
  };
  SeveralValues vt_several, vn_several;
  if (a.corner_uvs || a.corner_normals) {
    std::vector<SeveralValues> block_vt((nv + kVertexBlock - 1) / kVertexBlock), block_vn(block_vt.size());
    text.blocks(nv, [&](size_t b, size_t e, TextBlock& t) {
      std::vector<OpenMesh::HalfedgeHandle> seen;
      std::vector<uint32_t> id_vt, id_vn;  // seen's numbers among the vertex's values
      // Corner c's number: that of the first corner before it with the same value by == (a NaN is one of its own),
      // or the next one, its line written.
      auto number_of = [&](size_t c, std::vector<uint32_t>& ids, uint32_t& n, const auto& value_of, const char* tag, int dim) {
        size_t j = 0;
        while (j < c && !(value_of(seen[j]) == value_of(seen[c]))) ++j;
        if (j == c) t.commit(put_line(t.room(4 + 3 * kNumberRoom), tag, value_of(seen[c]), dim));
        ids.push_back(j == c ? n++ : ids[j]);
      };
      auto uv = [&](OpenMesh::HalfedgeHandle h) { return om.texcoord2D(h); };
      auto normal = [&](OpenMesh::HalfedgeHandle h) { return om.normal(h); };
      for (size_t i = b; i < e; ++i) {
        seen.clear(), id_vt.clear(), id_vn.clear();
        for (auto h : om.vih_range(OpenMesh::VertexHandle(static_cast<int>(i))))
          if (!om.is_boundary(h)) seen.push_back(h);
        uint32_t n_vt = 0, n_vn = 0;
        for (size_t c = 0; c < seen.size(); ++c) {  // (a corner's vt line, then its vn line)
          if (a.corner_uvs) number_of(c, id_vt, n_vt, uv, "vt", 2);
          if (a.corner_normals) number_of(c, id_vn, n_vn, normal, "vn", 3);
        }
        if (a.corner_uvs) vt_first[i] = n_vt;
        if (a.corner_uvs && n_vt > 1) block_vt[b / kVertexBlock].keep(i, id_vt);
        if (a.corner_normals) vn_first[i] = n_vn;
        if (a.corner_normals && n_vn > 1) block_vn[b / kVertexBlock].keep(i, id_vn);
      }
    }, kVertexBlock);
    for (const SeveralValues& sv : block_vt) vt_several.add(sv);
    for (const SeveralValues& sv : block_vn) vn_several.add(sv);
    for (BulkVector<uint32_t>* first : {&vt_first, &vn_first}) {
      if (first->empty()) continue;
      (*first)[nv] = 0;
      uint32_t before = 0;
      for (uint32_t& x : *first) before += std::exchange(x, before);
    }
  }
  // The number (1-based) of corner h's value at vertex v: the vertex's first when it has one value; otherwise h's
  // place in v's circulation (boundary halfedges skipped, as in the pass) gives its number among v's values.
  auto several_number = [&om](const SeveralValues& several, int v, OpenMesh::HalfedgeHandle h) {
    const size_t i = static_cast<size_t>(std::lower_bound(several.vertex.begin(), several.vertex.end(), static_cast<uint32_t>(v)) - several.vertex.begin());
    size_t place = 0;
    for (auto g : om.vih_range(OpenMesh::VertexHandle(v))) {
      if (g == h) break;
      place += !om.is_boundary(g);
    }
    return several.number[several.at[i] + place];
  };
  auto number = [&](const BulkVector<uint32_t>& first, const SeveralValues& several, int v, OpenMesh::HalfedgeHandle h) {
    const uint32_t at = first[static_cast<size_t>(v)];
    return static_cast<long long>(at) + 1 + (first[static_cast<size_t>(v) + 1] - at == 1 ? 0 : several_number(several, v, h));
  };
  if (a.vertex_normals && !a.corner_normals) {
    text.blocks(nv, [&](size_t b, size_t e, TextBlock& t) {
      for (size_t i = b; i < e; ++i) {
        t.commit(put_line(t.room(4 + 3 * kNumberRoom), "vn", om.normal(OpenMesh::VertexHandle(static_cast<int>(i))), 3));
      }
    });
  }
  const bool vertex_vn = a.vertex_normals && !a.corner_normals;
  // o / g / usemtl / s before the first face they apply to, and again wherever they change.
  const bool has_groups = !groups.face.empty() && groups.face.size() == om.n_faces();
  static const char* const kStatement[4] = {"o ", "g ", "usemtl ", "s "};
  text.blocks(om.n_faces(), [&](size_t b, size_t e, TextBlock& t) {
    // The statements in force before face b: those of face b - 1.
    std::array<int, 4> state{-1, -1, -1, -1};
    if (has_groups && b > 0) state = groups.face[b - 1];
    for (size_t fi = b; fi < e; ++fi) {
      const OpenMesh::FaceHandle f(static_cast<int>(fi));
      if (has_groups) {
        const auto& g = groups.face[fi];
        for (int k = 0; k < 4; ++k) {
          if (g[k] == state[k]) continue;
          if (g[k] >= 0) t.append(kStatement[k] + groups.names[k][static_cast<size_t>(g[k])] + "\n");
          else if (k == FaceGroups::Smoothing) t.append("s off\n");
          else if (k == FaceGroups::Group) t.append("g default\n");
          state[k] = g[k];
        }
      }
      char* p = t.room(1);
      *p++ = 'f';
      for (auto h : om.fh_range(f)) {
        t.commit(p);
        p = t.room(4 + 3 * kNumberRoom);  // per corner (a face's size is known only by walking it), with the final newline
        *p++ = ' ';
        const int v = om.to_vertex_handle(h).idx();
        const long long vi = v + 1;
        p = put_number(p, vi);
        if (a.corner_uvs || a.corner_normals || vertex_vn) {
          *p++ = '/';
          if (a.corner_uvs) p = put_number(p, number(vt_first, vt_several, v, h));
          if (a.corner_normals) {
            *p++ = '/';
            p = put_number(p, number(vn_first, vn_several, v, h));
          } else if (vertex_vn) {
            *p++ = '/';
            p = put_number(p, vi);
          }
        }
      }
      *p++ = '\n';
      t.commit(p);
    }
  });
  text.finish();  // (before anything else is written)
  // Subdivision sharpness as OpenSubdiv's tags (0-based vertex indices).
  const SharpnessTags& sh = mesh.sharpness;
  for (size_t i = 0; i < sh.crease_edges.size(); ++i) {
    buf += "t crease 2/1/0 ";
    append_number(buf, static_cast<long long>(sh.crease_edges[i].first));
    buf += ' ';
    append_number(buf, static_cast<long long>(sh.crease_edges[i].second));
    buf += ' ';
    append_number(buf, sh.crease_sharpness[i]);
    buf += '\n';
  }
  for (int h : sh.hole_faces) buf += "t hole 1/0/0 " + std::to_string(h) + "\n";
  if (sh.vtx_boundary >= 0) buf += "t interpolateboundary 1/0/0 " + std::to_string(sh.vtx_boundary) + "\n";
  if (sh.fvar_boundary >= 0) buf += "t facevaryinginterpolateboundary 1/0/0 " + std::to_string(sh.fvar_boundary) + "\n";
  if (sh.crease_method >= 0) buf += std::string("t creasemethod 0/0/1 ") + (sh.crease_method ? "chaikin" : "normal") + "\n";
  if (sh.smooth_triangles >= 0) buf += std::string("t smoothtriangles 0/0/1 ") + (sh.smooth_triangles ? "smooth" : "catmark") + "\n";
  for (size_t i = 0; i < sh.corner_vertices.size(); ++i) {
    buf += "t corner 1/1/0 ";
    append_number(buf, static_cast<long long>(sh.corner_vertices[i]));
    buf += ' ';
    append_number(buf, sh.corner_sharpness[i]);
    buf += '\n';
  }
  flush(true);
  out.close();
  af.commit();
}

}  // namespace texmap
