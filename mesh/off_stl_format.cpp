// OFF and STL. Reading is done here (not with OpenMesh's readers) so that bad indices, counts larger than the
// file and truncated binary STL are errors that name the line or triangle instead of undefined behaviour;
// STL is written through OpenMesh's writer (float32 like the format); OFF by hand to keep double positions.
#include "formats.h"
#include "mesh_io.h"

#include "atomic_file.h"
#include "file_bytes.h"
#include "silence_openmesh.h"
#include "text_number.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace texmap {
namespace {

// Splits text into whitespace-separated tokens, remembering each token's line; '#' starts a comment.
struct Tokens {
  std::vector<std::pair<const char*, const char*>> tok;
  std::vector<long> line;
};
Tokens tokenize(std::string_view data) {
  Tokens t;
  const char* p = data.data();
  const char* end = p + data.size();
  long ln = 1;
  while (p < end) {
    char c = *p;
    if (c == '\n') { ++ln; ++p; continue; }
    if (c == ' ' || c == '\t' || c == '\r') { ++p; continue; }
    if (c == '#') { while (p < end && *p != '\n') ++p; continue; }
    const char* b = p;
    while (p < end && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == '#')) ++p;  // "0#red": a number, then a comment
    t.tok.emplace_back(b, p);
    t.line.push_back(ln);
  }
  return t;
}

}  // namespace

MeshSoup read_off_soup(const std::string& path, Warnings& warnings) {
  const FileBytes file(path);
  const std::string_view data = file.view();
  if (memchr(data.data(), '\0', data.size())) throw MeshError(path, "binary OFF is not supported (file contains NUL bytes)");
  Tokens t = tokenize(data);
  MeshSoup s;
  s.file = path;
  size_t i = 0;
  auto line_at = [&](size_t k) { return k < t.line.size() ? t.line[k] : (t.line.empty() ? 1 : t.line.back()); };
  auto need = [&](const char* what) {
    if (i >= t.tok.size()) throw MeshError(path, line_at(i), std::string("file ends while reading ") + what + " (truncated?)");
  };
  auto integer = [&](const char* what) {
    need(what);
    long long x;
    const char* b = t.tok[i].first;
    if (!parse_integer(b, t.tok[i].second, x) || b != t.tok[i].second)
      throw MeshError(path, line_at(i), std::string("expected an integer for ") + what);
    ++i;
    return x;
  };
  auto real = [&](const char* what) {
    need(what);
    double x;
    const char* b = t.tok[i].first;
    if (!parse_number(b, t.tok[i].second, x) || b != t.tok[i].second)
      throw MeshError(path, line_at(i), std::string("expected a number for ") + what);
    ++i;
    return x;
  };
  need("the header");
  std::string head(t.tok[0].first, t.tok[0].second);
  bool has_c = false, has_n = false;
  if (head == "OFF" || head == "COFF" || head == "NOFF" || head == "CNOFF") {
    has_c = head.find('C') != std::string::npos;
    has_n = head.find('N') != std::string::npos;
    ++i;
  } else if (head.size() >= 3 && head.compare(head.size() - 3, 3, "OFF") == 0) {
    throw MeshError(path, 1, "OFF variant '" + excerpt(head, 40) + "' is not supported (OFF, COFF, NOFF, CNOFF are)");
  } else if (!(head[0] >= '0' && head[0] <= '9')) {
    throw MeshError(path, 1, "not an OFF file (no 'OFF' header)");
  }
  const long long nv = integer("the vertex count"), nf = integer("the face count");
  integer("the edge count");
  if (nv < 0 || nf < 0) throw MeshError(path, line_at(i - 1), "negative element count");
  const size_t remaining = t.tok.size() - i;
  // Divided rather than multiplied: counts near the integer limit must not wrap around the check.
  const size_t per_vertex = 3 + (has_n ? 3 : 0) + (has_c ? 3 : 0);  // (a colour is RGB or RGBA: at least 3)
  if (static_cast<unsigned long long>(nv) > remaining / per_vertex ||
      static_cast<unsigned long long>(nf) > (remaining - static_cast<size_t>(nv) * per_vertex) / 4)
    throw MeshError(path, line_at(i - 1), "header says " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                              " faces, more than the file holds (truncated?)");
  s.positions.reserve(static_cast<size_t>(nv) + kRoomVertices);  // (they become the mesh's points: mesh.h)
  for (long long v = 0; v < nv; ++v) {
    const long ln = line_at(i);
    double x = real("a vertex"), y = real("a vertex"), z = real("a vertex");
    s.positions.emplace_back(x, y, z);
    s.position_line.push_back(ln);
    if (has_n) {
      double a = real("a normal"), b = real("a normal"), c = real("a normal");
      s.vertex_normals.emplace_back(a, b, c);
    }
    if (has_c) {
      // COFF colours: r g b a (Geomview), or r g b (CGAL's and MeshLab's files), as 0..1 floats or 0..255 integers.
      // Which one is told by the values left on the vertex's line: 4 or 3 (taking 4 from an RGB file would read the
      // next vertex's x as this one's alpha, and every vertex after it shifted). A colour on a line of its own after
      // the position is read as RGBA.
      const long at = t.line[i - 1];  // the line of the vertex's last number
      size_t left = 0;
      while (i + left < t.tok.size() && t.line[i + left] == at) ++left;
      if (left != 0 && left != 3 && left != 4)
        throw MeshError(path, at, "a COFF vertex needs 3 (RGB) or 4 (RGBA) colour values after its position; this line has " +
                                      std::to_string(left));
      const int nc = left == 3 ? 3 : 4;
      double c[4] = {0, 0, 0, 1};
      for (int k = 0; k < nc; ++k) c[k] = real("a colour");
      const bool bytes = c[0] > 1 || c[1] > 1 || c[2] > 1 || (nc == 4 && c[3] > 1);
      if (nc == 3 && bytes) c[3] = 255;
      Vec4uc col;
      for (int k = 0; k < 4; ++k) col[k] = static_cast<unsigned char>(std::lround(std::clamp(bytes ? c[k] : c[k] * 255, 0.0, 255.0)));
      s.colors.push_back(col);
      if (nc == 4) s.color_alpha = true;
    }
  }
  for (long long f = 0; f < nf; ++f) {
    const long ln = line_at(i);
    const long long n = integer("a face's vertex count");
    if (n < 0 || n > 1000000) throw MeshError(path, ln, "bad face vertex count " + std::to_string(n));
    for (long long k = 0; k < n; ++k) s.corner_vertex.push_back(integer("a face's vertex index"));
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
    s.face_line.push_back(ln);
    // Optional face colour: skip the rest of the line.
    while (i < t.tok.size() && t.line[i] == ln) ++i;
  }
  if (i < t.tok.size()) warnings.add(path, line_at(i), "data after the last face ignored");
  return s;
}

MeshSoup read_stl_soup(const std::string& path, Warnings& warnings) {
  const FileBytes file(path);
  const std::string_view data = file.view();
  MeshSoup s;
  s.file = path;
  // Vertices are shared by exact position (STL stores each triangle's corners separately).
  std::unordered_map<std::string, int64_t> index;
  auto vertex = [&](double x, double y, double z, long ln) {
    char key[24];
    std::memcpy(key, &x, 8), std::memcpy(key + 8, &y, 8), std::memcpy(key + 16, &z, 8);
    auto [it, inserted] = index.emplace(std::string(key, 24), static_cast<int64_t>(s.positions.size()));
    if (inserted) {
      s.positions.emplace_back(x, y, z);
      if (ln > 0) s.position_line.push_back(ln);
    }
    return it->second;
  };
  const bool looks_ascii = data.size() >= 5 && data.compare(0, 5, "solid") == 0 && !memchr(data.data(), '\0', data.size());
  if (!looks_ascii) {
    if (data.size() < 84) throw MeshError(path, "binary STL is truncated: shorter than its 84-byte header");
    uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    const size_t need = 84 + static_cast<size_t>(n) * 50;
    if (data.size() < need)
      throw MeshError(path, "binary STL is truncated: header says " + std::to_string(n) + " triangles, file holds " +
                                std::to_string((data.size() - 84) / 50));
    if (data.size() > need) warnings.add(path, "data after the last triangle ignored");
    index.reserve(n);
    for (uint32_t f = 0; f < n; ++f) {
      const char* rec = data.data() + 84 + static_cast<size_t>(f) * 50;
      for (int k = 0; k < 3; ++k) {
        float c[3];
        std::memcpy(c, rec + 12 + 12 * k, 12);
        if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
          throw MeshError(path, "triangle " + std::to_string(f) + ": vertex position is not finite");
        s.corner_vertex.push_back(vertex(c[0], c[1], c[2], -1));
      }
      s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
    }
    return s;
  }
  Tokens t = tokenize(data);
  size_t i = 1;  // after "solid"
  while (i < t.tok.size() && t.line[i] == t.line[0]) ++i;  // the solid's name
  auto word = [&](size_t k) { return std::string(t.tok[k].first, t.tok[k].second); };
  std::vector<int64_t> face;
  size_t polygon_facets = 0;
  long first_polygon_line = -1;
  while (i < t.tok.size()) {
    const std::string w = word(i);
    if (w == "vertex") {
      if (i + 3 >= t.tok.size())
        throw MeshError(path, t.line[i], "file ends inside a vertex (truncated?)");
      double c[3];
      for (int k = 0; k < 3; ++k) {
        const char* b = t.tok[i + 1 + k].first;
        if (!parse_number(b, t.tok[i + 1 + k].second, c[k]) || b != t.tok[i + 1 + k].second)
          throw MeshError(path, t.line[i], "cannot read vertex: expected 'vertex x y z'");
      }
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
        throw MeshError(path, t.line[i], "vertex position is not finite (NaN or Inf)");
      face.push_back(vertex(c[0], c[1], c[2], t.line[i]));
      i += 4;
    } else if (w == "endloop") {
      if (face.size() < 3) throw MeshError(path, t.line[i], "facet has " + std::to_string(face.size()) + " vertices (needs 3)");
      if (face.size() > 3 && polygon_facets++ == 0) first_polygon_line = t.line[i];
      s.corner_vertex.insert(s.corner_vertex.end(), face.begin(), face.end());
      s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
      s.face_line.push_back(t.line[i]);
      face.clear();
      ++i;
    } else {
      ++i;  // facet, normal n n n, outer, loop, endfacet, endsolid [name]
    }
  }
  if (!face.empty()) throw MeshError(path, t.line.back(), "file ends inside a facet (truncated?)");
  if (s.face_line.empty() && s.positions.empty()) throw MeshError(path, "ASCII STL holds no facets");
  if (polygon_facets > 0)
    warnings.add(path, first_polygon_line, std::to_string(polygon_facets) +
                                               " facet(s) have more than 3 vertices (STL facets are triangles); read as polygons");
  return s;
}

void write_off_stl(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report) {
  const AttributeSet& a = mesh.attrs;
  const bool is_stl = format_of(path) == MeshFormat::STL;
  std::vector<std::string> lost;
  if (a.corner_uvs) lost.push_back("texture coordinates");
  if (a.vertex_normals || a.corner_normals) lost.push_back("normals");
  if (a.vertex_colors) lost.push_back("vertex colours");
  if (!lost.empty()) {
    std::string what;
    for (size_t k = 0; k < lost.size(); ++k) what += (k ? ", " : "") + lost[k];
    if (!opt.drop_attributes)
      throw MeshError(path, std::string(is_stl ? "STL" : "OFF") + " holds geometry only: writing it would drop " + what +
                                " (set " + field("WriteOptions::drop_attributes") + " to allow, or write .obj, .ply or .drc)");
    report.notes.push_back("dropped " + what);
  }
  if (is_stl && mesh.om.n_faces() == 0)
    throw MeshError(path, "STL holds triangles only and the mesh has no faces: nothing would be written (write .obj, .ply or .off)");
  if (is_stl) {
    // STL stores float32: a coordinate beyond float's range would be written as infinity, a file no reader accepts.
    for (auto v : mesh.om.vertices()) {
      const Vec3d& p = mesh.om.point(v);
      for (int d = 0; d < 3; ++d)
        if (!std::isfinite(static_cast<float>(p[d])))
          throw MeshError(path, "vertex " + std::to_string(v.idx()) + ": coordinate " + std::to_string(p[d]) +
                                    " is beyond the float32 range STL stores (write .obj, .ply or .off to keep it)");
    }
    size_t isolated = 0;
    for (auto v : mesh.om.vertices()) isolated += mesh.om.is_isolated(v);
    if (isolated > 0) report.notes.push_back("STL holds triangles only: " + std::to_string(isolated) + " isolated vertex(es) not written");
  }
  if (!is_stl) {
    // OFF by hand: OpenMesh's OFF writer goes through float and would lose the double positions.
    AtomicFile af(path);
    OutFile out(af);
    const PolyMesh& om = mesh.om;
    std::string buf = "OFF\n" + std::to_string(om.n_vertices()) + " " + std::to_string(om.n_faces()) + " " +
                      std::to_string(om.n_edges()) + "\n";
    for (auto v : om.vertices()) {
      const Vec3d& p = om.point(v);
      append_numbers(buf, p, 3);
      buf += '\n';
      if (buf.size() > (1 << 20)) out.write(buf), buf.clear();
    }
    for (auto f : om.faces()) {
      append_number(buf, static_cast<long long>(om.valence(f)));
      for (auto v : om.fv_range(f)) {
        buf += ' ';
        append_number(buf, static_cast<long long>(v.idx()));
      }
      buf += '\n';
      if (buf.size() > (1 << 20)) out.write(buf), buf.clear();
    }
    out.write(buf);
    out.close();
    af.commit();
    report.vertices_written = om.n_vertices();
    report.faces_written = om.n_faces();
    return;
  }
  // STL (float32 by definition) through OpenMesh's writer, on a plain triangulated copy.
  silence_openmesh();
  PolyMesh copy;
  copy.reserve(mesh.om.n_vertices(), mesh.om.n_edges(), mesh.om.n_faces());
  for (auto v : mesh.om.vertices()) copy.add_vertex(mesh.om.point(v));
  std::vector<OpenMesh::VertexHandle> vh;
  for (auto f : mesh.om.faces()) {
    vh.clear();
    for (auto v : mesh.om.fv_range(f)) vh.push_back(v);
    copy.add_face(vh);
  }
  const size_t before = copy.n_faces();
  copy.triangulate();
  report.faces_triangulated = copy.n_faces() - before;
  report.faces_written = copy.n_faces();
  report.vertices_written = copy.n_vertices();
  AtomicFile af(path);
  OpenMesh::IO::Options o = OpenMesh::IO::Options::Binary;
  if (!OpenMesh::IO::write_mesh(copy, af.temp_path(), o)) throw MeshError(path, "OpenMesh could not write the file");
  af.commit();
}

}  // namespace texmap
