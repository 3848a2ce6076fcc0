// Stanford PLY reading (ASCII, binary little- and big-endian) and writing.
//
// Written here rather than through OpenMesh's PLY reader because that reader does not take `texture_u/texture_v`
// or per-corner `texcoord` lists, and cannot tell a truncated file or a header count larger than the file from a
// good one; here every such problem names the element and its index.
#include "formats.h"

#include "atomic_file.h"
#include "file_bytes.h"
#include "text_number.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

namespace texmap {
namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool ply_type(const std::string& s, PlyType& t) {
  static const std::map<std::string, PlyType> m = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},     {"uchar", PlyType::UInt8},   {"uint8", PlyType::UInt8},
      {"short", PlyType::Int16},   {"int16", PlyType::Int16},   {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},
      {"int", PlyType::Int32},     {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},   {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64}, {"float64", PlyType::Float64}};
  auto it = m.find(s);
  if (it == m.end()) return false;
  t = it->second;
  return true;
}
size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
  PlyType type = PlyType::Float32;
};
struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> props;
};

enum class Encoding { Ascii, BinaryLE, BinaryBE };

class Body {
 public:
  Body(const std::string& file, const char* p, const char* end, Encoding enc, long first_line)
      : file_(file), p_(p), end_(end), enc_(enc), line_(first_line) {}

  // Reads one value of type t; `what` names the element for a truncation message.
  double read(PlyType t, const std::string& what) {
    if (enc_ == Encoding::Ascii) return read_ascii(what);
    const size_t n = type_size(t);
    if (static_cast<size_t>(end_ - p_) < n)
      throw MeshError(file_, "file ends inside " + what + " (truncated, or the header counts more elements than the file holds)");
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if (enc_ == Encoding::BinaryBE) std::reverse(b, b + n);
    switch (t) {
      case PlyType::Int8: return static_cast<int8_t>(b[0]);
      case PlyType::UInt8: return b[0];
      case PlyType::Int16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::UInt16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::Int32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::UInt32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }
  long line() const { return enc_ == Encoding::Ascii ? line_ : -1; }
  // The line the next record starts on (ASCII), -1 for binary.
  long record_line() {
    if (enc_ != Encoding::Ascii) return -1;
    skip_space();
    return line_;
  }
  bool at_end() {
    if (enc_ == Encoding::Ascii) skip_space();
    return p_ >= end_;
  }

 private:
  void skip_space() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
  }
  double read_ascii(const std::string& what) {
    skip_space();
    if (p_ >= end_)
      throw MeshError(file_, line_, "file ends inside " + what + " (truncated, or the header counts more elements than the file holds)");
    double x;
    if (!parse_number(p_, end_, x)) throw MeshError(file_, line_, what + ": expected a number");
    if (p_ < end_ && !(*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n'))
      throw MeshError(file_, line_, what + ": expected a number");
    return x;
  }
  const std::string& file_;
  const char* p_;
  const char* end_;
  Encoding enc_;
  long line_;
};


}  // namespace

MeshSoup read_ply_soup(const std::string& path, Warnings& warnings) {
  const FileBytes file(path);
  const std::string_view data = file.view();
  MeshSoup s;
  s.file = path;
  // ---- Header ----
  size_t pos = 0;
  long line = 0;
  auto next_line = [&](std::string& out) {
    if (pos >= data.size()) return false;
    size_t e = data.find('\n', pos);
    if (e == std::string_view::npos) e = data.size();
    out.assign(data.substr(pos, e - pos));
    if (!out.empty() && out.back() == '\r') out.pop_back();
    pos = e + 1;
    ++line;
    return true;
  };
  std::string l;
  if (!next_line(l) || l != "ply") throw MeshError(path, 1, "not a PLY file (first line is not 'ply')");
  Encoding enc = Encoding::Ascii;
  bool have_format = false, ended = false;
  std::vector<Element> elems;
  size_t unknown_lines = 0;
  long first_unknown = 0;
  std::string first_unknown_text;
  while (next_line(l)) {
    std::vector<std::string> tok;
    {
      size_t i = 0;
      while (i < l.size()) {
        while (i < l.size() && (l[i] == ' ' || l[i] == '\t')) ++i;
        size_t j = i;
        while (j < l.size() && l[j] != ' ' && l[j] != '\t') ++j;
        if (j > i) tok.push_back(l.substr(i, j - i));
        i = j;
      }
    }
    if (tok.empty()) continue;
    if (tok[0] == "end_header") {
      ended = true;
      break;
    }
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "format") {
      if (tok.size() < 2) throw MeshError(path, line, "bad format line");
      if (tok[1] == "ascii") enc = Encoding::Ascii;
      else if (tok[1] == "binary_little_endian") enc = Encoding::BinaryLE;
      else if (tok[1] == "binary_big_endian") enc = Encoding::BinaryBE;
      else throw MeshError(path, line, "unknown PLY format '" + excerpt(tok[1], 40) + "'");
      have_format = true;
    } else if (tok[0] == "element") {
      long long n;
      const char* b = tok.size() == 3 ? tok[2].data() : nullptr;
      if (!b || !parse_integer(b, b + tok[2].size(), n) || n < 0)
        throw MeshError(path, line, "bad element line (expected 'element NAME COUNT')");
      elems.push_back({tok[1], static_cast<size_t>(n), {}});
    } else if (tok[0] == "property") {
      if (elems.empty()) throw MeshError(path, line, "property before any element");
      Property p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.is_list = true;
        if (!ply_type(tok[2], p.count_type) || !ply_type(tok[3], p.type))
          throw MeshError(path, line, "unknown property type in list property");
        p.name = tok[4];
      } else if (tok.size() == 3) {
        if (!ply_type(tok[1], p.type)) throw MeshError(path, line, "unknown property type '" + tok[1] + "'");
        p.name = tok[2];
      } else {
        throw MeshError(path, line, "bad property line");
      }
      elems.back().props.push_back(p);
    } else {
      // Not a PLY keyword: read as a comment, with a warning. Blender 2.47's exporter wrote its "Created by
      // Blender3D 247 ..." line without the "comment" keyword (assimp's Wuson.ply); every other reader reads such
      // files, and the header's element and property lines, which say what the body holds, are unaffected.
      if (unknown_lines++ == 0) first_unknown = line, first_unknown_text = excerpt(l, 60);
    }
  }
  if (unknown_lines)
    warnings.add(path, first_unknown, std::to_string(unknown_lines) + " header line(s) that are no PLY keyword read as comments (first: '" +
                                          first_unknown_text + "')");
  if (!ended) throw MeshError(path, "header has no 'end_header' (truncated?)");
  if (!have_format) throw MeshError(path, "header has no 'format' line");

  // One vertex and one face element at most: a second one would mix its attributes into the first one's arrays.
  for (size_t i = 0; i < elems.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if ((elems[i].name == "vertex" || elems[i].name == "face") && elems[i].name == elems[j].name)
        throw MeshError(path, "the header declares element '" + elems[i].name + "' twice");
  for (const Element& e : elems)
    if ((e.name == "vertex" || e.name == "face") && e.props.empty() && e.count > 0)
      throw MeshError(path, "element '" + e.name + "' has no properties (a " + e.name + " needs " +
                                (e.name == "vertex" ? "x, y, z" : "vertex_indices") + ")");
  // Header counts larger than the file can hold are caught before allocating anything: every record of an element
  // takes at least its minimum size, and all the elements share one body.
  const size_t body_bytes = data.size() - std::min(pos, data.size());
  size_t min_total = 0;
  for (const Element& e : elems) {
    size_t min_record = 0;
    for (const Property& p : e.props) min_record += enc == Encoding::Ascii ? 2 : (p.is_list ? type_size(p.count_type) : type_size(p.type));
    if (min_record > 0 && e.count > body_bytes / min_record + 1)
      throw MeshError(path, "header says " + std::to_string(e.count) + " " + excerpt(e.name, 40) + " elements, more than the " +
                                std::to_string(body_bytes) + "-byte body can hold");
    min_total += min_record * e.count;
    if (enc != Encoding::Ascii && min_total > body_bytes + 1)  // ASCII: the record that runs out is named instead
      throw MeshError(path, "header counts more elements than the " + std::to_string(body_bytes) +
                                "-byte body can hold (truncated?)");
  }

  Body body(path, data.data() + std::min(pos, data.size()), data.data() + data.size(), enc, line + 1);
  size_t ignored_props = 0;
  std::string ignored_example;
  bool corner_texcoords = false;
  for (const Element& e : elems) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    // Map vertex property names to slots.
    enum Slot { X, Y, Z, NX, NY, NZ, U, V, R, G, B, A, NONE };
    std::vector<int> slot(e.props.size(), NONE);
    bool has_n = false, has_uv = false, has_c = false, c_float = false;
    if (is_vertex) {
      for (size_t i = 0; i < e.props.size(); ++i) {
        const std::string& n = e.props[i].name;
        int sl = NONE;
        if (n == "x") sl = X; else if (n == "y") sl = Y; else if (n == "z") sl = Z;
        else if (n == "nx") sl = NX; else if (n == "ny") sl = NY; else if (n == "nz") sl = NZ;
        else if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") sl = U;
        else if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") sl = V;
        else if (n == "red" || n == "diffuse_red") sl = R;
        else if (n == "green" || n == "diffuse_green") sl = G;
        else if (n == "blue" || n == "diffuse_blue") sl = B;
        else if (n == "alpha" || n == "diffuse_alpha") sl = A;
        if (e.props[i].is_list) sl = NONE;
        slot[i] = sl;
        has_n |= sl == NX;
        has_uv |= sl == U;
        has_c |= sl == R;
        if (sl == R) c_float = e.props[i].type == PlyType::Float32 || e.props[i].type == PlyType::Float64;
        if (sl == A) s.color_alpha = true;
        if (sl == NONE) {
          ++ignored_props;
          ignored_example = "vertex." + n;
        }
      }
      s.positions.reserve(e.count + kRoomVertices);  // (they become the mesh's points: mesh.h)
      if (has_n) s.vertex_normals.reserve(e.count);
      if (has_uv) s.vertex_uvs.reserve(e.count);
      if (has_c) s.colors.reserve(e.count);
    }
    if (e.props.empty()) continue;  // an element without properties holds no data, whatever its count
    for (size_t r = 0; r < e.count; ++r) {
      const std::string what = e.name + " " + std::to_string(r) + " of " + std::to_string(e.count);
      const long rec_line = body.record_line();
      double val[NONE] = {0, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255, 255};
      bool face_done = false;
      for (size_t i = 0; i < e.props.size(); ++i) {
        const Property& p = e.props[i];
        if (p.is_list) {
          const double cnt = body.read(p.count_type, what);
          if (!(cnt >= 0) || cnt > 1e6) throw MeshError(path, body.line(), what + ": bad list length");
          const size_t n = static_cast<size_t>(cnt);
          if (is_face && !face_done && (p.name == "vertex_indices" || p.name == "vertex_index")) {
            for (size_t k = 0; k < n; ++k) {
              const double idx = body.read(p.type, what);
              // Range-checked before the conversion (a float index may be NaN, huge or fractional).
              if (!(idx >= 0 && idx < 9.0e15) || idx != std::floor(idx))
                throw MeshError(path, body.line(), what + ": vertex index " + std::to_string(idx) +
                                                       " is not a vertex number (a whole number >= 0)");
              s.corner_vertex.push_back(static_cast<int64_t>(idx));
            }
            s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
            if (enc == Encoding::Ascii) s.face_line.push_back(rec_line);
            face_done = true;
          } else if (is_face && p.name == "texcoord") {
            corner_texcoords = true;
            for (size_t k = 0; k + 1 < n + 1 && k < n / 2; ++k) {
              const double u = body.read(p.type, what), v = body.read(p.type, what);
              s.corner_uv.push_back(static_cast<int64_t>(s.uv_pool.size()));
              s.uv_pool.emplace_back(u, v);
            }
            if (n % 2) body.read(p.type, what);
          } else {
            for (size_t k = 0; k < n; ++k) body.read(p.type, what);
            if (r == 0) {
              ++ignored_props;
              ignored_example = e.name + "." + p.name;
            }
          }
        } else {
          const double x = body.read(p.type, what);
          if (is_vertex && slot[i] != NONE) val[slot[i]] = x;
          else if (r == 0 && !is_vertex) {
            ++ignored_props;
            ignored_example = e.name + "." + p.name;
          }
        }
      }
      if (is_vertex) {
        s.positions.emplace_back(val[X], val[Y], val[Z]);
        if (enc == Encoding::Ascii) s.position_line.push_back(rec_line);
        if (has_n) s.vertex_normals.emplace_back(val[NX], val[NY], val[NZ]);
        if (has_uv) s.vertex_uvs.emplace_back(val[U], val[V]);
        if (has_c) {
          Vec4uc c;
          for (int k = 0; k < 4; ++k) {
            double x = val[R + k];
            if (c_float && k < 3) x *= 255.0;
            else if (c_float && k == 3 && s.color_alpha) x *= 255.0;
            if (!std::isfinite(x)) throw MeshError(path, body.line(), what + ": colour is not finite");
            c[k] = static_cast<unsigned char>(std::lround(std::clamp(x, 0.0, 255.0)));
          }
          s.colors.push_back(c);
        }
      }
      if (is_face && !face_done) throw MeshError(path, body.line(), what + ": face has no vertex_indices list");
      if (is_face && corner_texcoords && s.corner_uv.size() != s.corner_vertex.size())
        throw MeshError(path, body.line(), what + ": texcoord list length does not match the face's vertex count");
    }
  }
  if (!body.at_end()) warnings.add(path, "data after the last element ignored");
  if (ignored_props > 0)
    warnings.add(path, std::to_string(ignored_props) + " PLY propert(ies) not kept (e.g. '" + excerpt(ignored_example) + "')");
  if (!s.vertex_uvs.empty() && corner_texcoords) s.vertex_uvs.clear();  // per-corner UVs win
  return s;
}

// ---- Writing ----
namespace {

// Per-vertex attributes can't hold two UVs (or normals) at one vertex: split such vertices, one copy per distinct
// corner value, so seams stay exact. Returns the output vertex of every halfedge (corner) and the source vertex of
// every output vertex.
struct SplitVertices {
  std::vector<int> out_of_corner;     // indexed by halfedge
  std::vector<int> source_of_output;  // indexed by output vertex
};

SplitVertices split_for_per_vertex(const Mesh& mesh) {
  const PolyMesh& om = mesh.om;
  const bool uv = mesh.attrs.corner_uvs, cn = mesh.attrs.corner_normals;
  const bool dd = mesh.attrs.corner_derivatives && mesh.corner_du.size() == om.n_halfedges();
  SplitVertices sv;
  sv.out_of_corner.assign(om.n_halfedges(), -1);
  sv.source_of_output.resize(om.n_vertices());
  for (size_t i = 0; i < om.n_vertices(); ++i) sv.source_of_output[i] = static_cast<int>(i);
  std::vector<OpenMesh::HalfedgeHandle> reps;  // one corner per distinct value at this vertex
  for (auto v : om.vertices()) {
    reps.clear();
    for (auto h : om.vih_range(v)) {
      if (om.is_boundary(h)) continue;
      int found = -1;
      for (size_t j = 0; j < reps.size(); ++j) {
        const auto r = reps[j];
        if ((!uv || om.texcoord2D(r) == om.texcoord2D(h)) && (!cn || om.normal(r) == om.normal(h)) &&
            (!dd || (mesh.corner_du[r.idx()] == mesh.corner_du[h.idx()] && mesh.corner_dv[r.idx()] == mesh.corner_dv[h.idx()]))) {
          found = sv.out_of_corner[r.idx()];
          break;
        }
      }
      if (found < 0) {
        if (reps.empty()) {
          found = v.idx();
        } else {
          found = static_cast<int>(sv.source_of_output.size());
          sv.source_of_output.push_back(v.idx());
        }
        reps.push_back(h);
      }
      sv.out_of_corner[h.idx()] = found;
    }
  }
  return sv;
}

}  // namespace

void write_ply(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report) {
  const PolyMesh& om = mesh.om;
  const AttributeSet& a = mesh.attrs;
  const SplitVertices sv = split_for_per_vertex(mesh);
  const size_t nout = sv.source_of_output.size();
  // Attribute values per output vertex: taken from any one of its corners (they agree by construction).
  std::vector<Vec2d> uv(a.corner_uvs ? nout : 0);
  std::vector<Vec3d> nrm((a.corner_normals || a.vertex_normals) ? nout : 0);
  const bool dd = a.corner_derivatives && mesh.corner_du.size() == om.n_halfedges();
  std::vector<Vec3d> du(dd ? nout : 0), dv(dd ? nout : 0);
  for (auto h : om.halfedges()) {
    const int o = sv.out_of_corner[h.idx()];
    if (o < 0) continue;
    if (dd) du[o] = mesh.corner_du[h.idx()], dv[o] = mesh.corner_dv[h.idx()];
    if (a.corner_uvs) uv[o] = om.texcoord2D(h);
    if (a.corner_normals) nrm[o] = om.normal(h);
  }
  if (a.vertex_normals && !a.corner_normals)
    for (size_t o = 0; o < nout; ++o) nrm[o] = om.normal(OpenMesh::VertexHandle(sv.source_of_output[o]));
  report.vertices_split = nout - om.n_vertices();
  report.vertices_written = nout;
  report.faces_written = om.n_faces();

  AtomicFile af(path);
  OutFile out(af);
  std::string h = "ply\nformat ";
  h += opt.ply_ascii ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
  h += "comment written by texmap\n";
  if (dd) h += "comment du_*, dv_*: the patch's derivatives in its parameters s, t at the corner\n";
  if (report.vertices_split) h += "comment " + std::to_string(report.vertices_split) + " vertices split at UV/normal seams\n";
  h += "element vertex " + std::to_string(nout) + "\n";
  h += "property double x\nproperty double y\nproperty double z\n";
  if (!nrm.empty()) h += "property double nx\nproperty double ny\nproperty double nz\n";
  if (!uv.empty()) h += "property double u\nproperty double v\n";
  if (dd) {
    for (const char* n : {"du_x", "du_y", "du_z", "dv_x", "dv_y", "dv_z"}) h += std::string("property double ") + n + "\n";
  }
  if (a.vertex_colors) {
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (a.color_alpha) h += "property uchar alpha\n";
  }
  h += "element face " + std::to_string(om.n_faces()) + "\n";
  h += "property list uchar int vertex_indices\nend_header\n";
  out.write(h);

  std::string buf;
  buf.reserve(1 << 20);
  auto put = [&](const void* p, size_t n) { buf.append(static_cast<const char*>(p), n); };
  auto num = [&](double x) {
    if (opt.ply_ascii) {
      append_number(buf, x);
      buf += ' ';
    } else {
      put(&x, 8);
    }
  };
  for (size_t o = 0; o < nout; ++o) {
    const OpenMesh::VertexHandle v(sv.source_of_output[o]);
    const Vec3d& p = om.point(v);
    num(p[0]), num(p[1]), num(p[2]);
    if (!nrm.empty()) num(nrm[o][0]), num(nrm[o][1]), num(nrm[o][2]);
    if (!uv.empty()) num(uv[o][0]), num(uv[o][1]);
    if (dd) num(du[o][0]), num(du[o][1]), num(du[o][2]), num(dv[o][0]), num(dv[o][1]), num(dv[o][2]);
    if (a.vertex_colors) {
      const Vec4uc c = om.color(v);
      const int nc = a.color_alpha ? 4 : 3;
      for (int k = 0; k < nc; ++k) {
        if (opt.ply_ascii) {
          append_number(buf, static_cast<long long>(c[k]));
          buf += ' ';
        } else {
          put(&c[k], 1);
        }
      }
    }
    if (opt.ply_ascii) buf.back() = '\n';
    if (buf.size() > (1 << 20) - 256) out.write(buf), buf.clear();
  }
  for (auto f : om.faces()) {
    const size_t n = om.valence(f);
    if (n > 255) throw MeshError(path, "face " + std::to_string(f.idx()) + " has more than 255 vertices");
    const unsigned char n8 = static_cast<unsigned char>(n);
    if (opt.ply_ascii) {
      append_number(buf, static_cast<long long>(n));
    } else {
      put(&n8, 1);
    }
    for (auto he : om.fh_range(f)) {
      const int32_t o = sv.out_of_corner[he.idx()];
      if (opt.ply_ascii) {
        buf += ' ';
        append_number(buf, static_cast<long long>(o));
      } else {
        put(&o, 4);
      }
    }
    if (opt.ply_ascii) buf += '\n';
    if (buf.size() > (1 << 20) - 256) out.write(buf), buf.clear();
  }
  out.write(buf);
  out.close();
  af.commit();
}

}  // namespace texmap
