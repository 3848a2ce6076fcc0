#include "far_topology.h"
#include "mapping/patch/bfr_types.h"

#include "mesh/diagnostics.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <map>

namespace texmap {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace {
// OpenSubdiv reports topology problems through a callback (printing them by default): keep them for the error.
thread_local std::string far_messages;
void collect_warning(const char* message) {
  if (!far_messages.empty()) far_messages += "; ";
  far_messages += message;
}
void collect(Far::ErrorType, const char* message) { collect_warning(message); }
}  // namespace

CageTopology build_cage_topology(const Mesh& cage, const SubdivOptions& opt, FVarContent fvar) {
  const bool fvar_uv = fvar == FVarContent::UV, fvar_any = fvar != FVarContent::None;
  const PolyMesh& om = cage.om;
  if (om.n_faces() == 0) throw MeshError(cage.source, "the cage has no faces");
  if (fvar_uv && !cage.attrs.corner_uvs)
    throw MeshError(cage.source, "face-varying UVs (" + field("TessellateOptions::face_varying_uv") + ") need UVs on the cage, and it has none (use patch UVs)");
  CageTopology t;
  bool all_tris = true;
  for (auto f : om.faces()) all_tris = all_tris && om.valence(f) == 3;
  switch (opt.scheme) {
    case SubdivOptions::Scheme::Auto: t.scheme = all_tris ? PatchScheme::Loop : PatchScheme::Catmark; break;
    case SubdivOptions::Scheme::Catmark: t.scheme = PatchScheme::Catmark; break;
    case SubdivOptions::Scheme::Loop: t.scheme = PatchScheme::Loop; break;
    case SubdivOptions::Scheme::Bilinear: t.scheme = PatchScheme::Bilinear; break;
  }
  if (t.scheme == PatchScheme::Loop && !all_tris) {
    for (auto f : om.faces())
      if (om.valence(f) != 3)
        throw MeshError(cage.source, "face " + std::to_string(f.idx()) + " has " + std::to_string(om.valence(f)) +
                                         " vertices: " + field("SubdivOptions::scheme") + " loop needs triangles only (use catmark or bilinear)");
  }
  std::vector<int> nverts(om.n_faces()), verts;
  std::vector<int> fvar_idx;
  verts.reserve(om.n_halfedges() / 2);
  // Face-varying values: one per distinct UV at each vertex.
  std::vector<std::map<std::pair<double, double>, int>> per_vertex(fvar_uv ? om.n_vertices() : 0);
  for (auto f : om.faces()) {
    int n = 0;
    for (auto h : om.fh_range(f)) {
      // The file's own vertex: Far sees the cage's topology as written, not the copies OpenMesh needed for faces on
      // non-manifold edges or faces repeating a vertex.
      const int v = cage.source_vertex.empty() ? om.to_vertex_handle(h).idx() : cage.source_vertex[om.to_vertex_handle(h).idx()];
      verts.push_back(v);
      ++n;
      if (fvar == FVarContent::DomainCorners) {
        fvar_idx.push_back(static_cast<int>(t.fvar_values.size()));
        t.fvar_values.emplace_back(0, 0);  // filled below, when the face's size is known
      } else if (fvar_uv) {
        const Vec2d uv = om.texcoord2D(h);
        auto it = per_vertex[v].emplace(std::make_pair(uv[0], uv[1]), static_cast<int>(t.fvar_values.size()));
        if (it.second) t.fvar_values.push_back(uv);
        fvar_idx.push_back(it.first->second);
      }
    }
    nverts[f.idx()] = n;
    if (fvar == FVarContent::DomainCorners)
      for (int k = 0; k < n; ++k) {
        double st[2];
        domain_corner(t.scheme, n, k, st);
        t.fvar_values[t.fvar_values.size() - n + k] = Vec2d(st[0], st[1]);
      }
  }
  Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(cage.file_vertices());
  desc.numFaces = static_cast<int>(om.n_faces());
  desc.numVertsPerFace = nverts.data();
  desc.vertIndicesPerFace = verts.data();
  std::vector<int> crease_pairs;
  std::vector<float> crease_w, corner_w;
  for (size_t i = 0; i < opt.crease_edges.size(); ++i) {
    crease_pairs.push_back(opt.crease_edges[i].first);
    crease_pairs.push_back(opt.crease_edges[i].second);
    crease_w.push_back(static_cast<float>(opt.crease_sharpness[i]));
  }
  for (double w : opt.corner_sharpness) corner_w.push_back(static_cast<float>(w));
  desc.numCreases = static_cast<int>(opt.crease_edges.size());
  desc.creaseVertexIndexPairs = crease_pairs.data();
  desc.creaseWeights = crease_w.data();
  desc.numCorners = static_cast<int>(opt.corner_vertices.size());
  desc.cornerVertexIndices = opt.corner_vertices.data();
  desc.cornerWeights = corner_w.data();
  for (int h : opt.hole_faces)
    if (h < 0 || h >= desc.numFaces)
      throw MeshError(cage.source, "hole tag: face " + std::to_string(h) + " out of range (" + std::to_string(desc.numFaces) + " faces)");
  desc.numHoles = static_cast<int>(opt.hole_faces.size());
  desc.holeIndices = opt.hole_faces.data();
  Far::TopologyDescriptor::FVarChannel channel;
  if (fvar_any) {
    channel.numValues = static_cast<int>(t.fvar_values.size());
    channel.valueIndices = fvar_idx.data();
    desc.numFVarChannels = 1;
    desc.fvarChannels = &channel;
  }
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(opt.boundary == SubdivOptions::Boundary::EdgeOnly ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                   : opt.boundary == SubdivOptions::Boundary::None ? Sdc::Options::VTX_BOUNDARY_NONE
                                                                                    : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  sdc.SetCreasingMethod(opt.creasing == SubdivOptions::Creasing::Chaikin ? Sdc::Options::CREASE_CHAIKIN : Sdc::Options::CREASE_UNIFORM);
  sdc.SetTriangleSubdivision(opt.triangles == SubdivOptions::Triangles::Smooth ? Sdc::Options::TRI_SUB_SMOOTH
                                                                               : Sdc::Options::TRI_SUB_CATMARK);
  static const Sdc::Options::FVarLinearInterpolation fv[] = {
      Sdc::Options::FVAR_LINEAR_NONE,          Sdc::Options::FVAR_LINEAR_CORNERS_ONLY, Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1,
      Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2, Sdc::Options::FVAR_LINEAR_BOUNDARIES,   Sdc::Options::FVAR_LINEAR_ALL};
  sdc.SetFVarLinearInterpolation(fvar == FVarContent::DomainCorners ? Sdc::Options::FVAR_LINEAR_ALL : fv[static_cast<int>(opt.fvar)]);
  const Sdc::SchemeType type = sdc_scheme(t.scheme);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  Factory::Options fo(type, sdc);
  fo.validateFullTopology = true;
  far_messages.clear();
  Far::SetErrorCallback(collect);
  Far::SetWarningCallback(collect_warning);
  t.refiner.reset(Factory::Create(desc, fo));
  Far::SetErrorCallback(nullptr);
  Far::SetWarningCallback(nullptr);
  if (!t.refiner) throw MeshError(cage.source, "OpenSubdiv rejected the cage's topology: " + far_messages);
  return t;
}

}  // namespace texmap
