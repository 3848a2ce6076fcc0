// Draco (.drc) reading and writing. Draco meshes are triangle meshes with float32 attributes: polygons are
// fan-triangulated on write (counted in the report), and positions, UVs and normals are quantized as the options say.
#include "formats.h"

#include "atomic_file.h"
#include "file_bytes.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace texmap {

MeshSoup read_drc_soup(const std::string& path, Warnings& warnings) {
  const FileBytes file(path);
  const std::string_view data = file.view();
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
  if (dm->num_attributes() > (1 + !!tex + !!nrm + !!col))
    warnings.add(path, std::to_string(dm->num_attributes() - (1 + !!tex + !!nrm + !!col)) + " Draco attribute(s) not kept");

  MeshSoup s;
  s.file = path;
  // One vertex per distinct position value (Draco splits points wherever any attribute differs).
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
      s.colors[pos->mapped_index(p).value()] = c;
    }
  }
  const size_t nf = dm->num_faces();
  s.corner_vertex.reserve(nf * 3);
  if (tex) s.corner_uv.reserve(nf * 3);
  if (nrm) s.corner_normal.reserve(nf * 3);
  for (draco::FaceIndex f(0); f < static_cast<uint32_t>(nf); ++f) {
    const auto& face = dm->face(f);
    for (int k = 0; k < 3; ++k) {
      s.corner_vertex.push_back(pos->mapped_index(face[k]).value());
      if (tex) s.corner_uv.push_back(tex->mapped_index(face[k]).value());
      if (nrm) s.corner_normal.push_back(nrm->mapped_index(face[k]).value());
    }
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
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

void configure(draco::Encoder& enc, const WriteOptions& opt) {
  if (opt.draco_position_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::POSITION, opt.draco_position_bits);
  if (opt.draco_texcoord_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, opt.draco_texcoord_bits);
  if (opt.draco_normal_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, opt.draco_normal_bits);
  if (opt.draco_color_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::COLOR, opt.draco_color_bits);
  enc.SetSpeedOptions(opt.draco_speed, opt.draco_speed);
}

}  // namespace

void write_drc(const Mesh& mesh, const std::string& path, const WriteOptions& opt, WriteReport& report) {
  auto check_bits = [&](int bits, const char* what) {
    if (bits < 0 || bits > 30) throw UsageError(std::string("--draco-") + what + "-bits must be 0 (off) or 1..30");
  };
  check_bits(opt.draco_position_bits, "position");
  check_bits(opt.draco_texcoord_bits, "texcoord");
  check_bits(opt.draco_normal_bits, "normal");
  if (opt.draco_speed < 0 || opt.draco_speed > 10) throw UsageError("--draco-speed must be 0..10");
  const PolyMesh& om = mesh.om;
  size_t extra = 0;
  const auto tris = fan_triangles(om, extra);
  report.faces_triangulated = extra;
  report.faces_written = tris.size();
  std::unique_ptr<draco::Mesh> dm = to_draco(mesh, tris);
  if (!dm) throw MeshError(path, "Draco could not build the mesh");
  draco::Encoder enc;
  configure(enc, opt);
  draco::EncoderBuffer out;
  draco::Status st = enc.EncodeMeshToBuffer(*dm, &out);
  if (!st.ok()) throw MeshError(path, "Draco encoding failed: " + st.error_msg_string());
  report.vertices_written = dm->GetNamedAttribute(draco::GeometryAttribute::POSITION)->size();

  // Measure the error quantization introduced, corner by corner. Edgebreaker reorders faces and points, so the
  // measurement decodes a sequential encoding with the same quantization (same quantized values, order kept).
  draco::Encoder seq;
  configure(seq, opt);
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
              const double c = std::clamp(dot(a.normalized(), b.normalized()), -1.0, 1.0);
              dn = std::max(dn, std::acos(c) * 180.0 / M_PI);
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
  OutFile f(af.temp_path(), path);
  f.write(out.data(), out.size());
  f.close();
  af.commit();
}

}  // namespace texmap
