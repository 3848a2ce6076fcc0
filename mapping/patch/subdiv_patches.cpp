#include "subdiv_patches.h"

#include "far_topology.h"
#include "mesh/diagnostics.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <mutex>
#include <shared_mutex>
#include <limits>

namespace texmap {

namespace Bfr = OpenSubdiv::Bfr;
namespace Far = OpenSubdiv::Far;

SubdivOptions::Scheme parse_scheme(const std::string& s) {
  if (s == "auto") return SubdivOptions::Scheme::Auto;
  if (s == "catmark") return SubdivOptions::Scheme::Catmark;
  if (s == "loop") return SubdivOptions::Scheme::Loop;
  if (s == "bilinear") return SubdivOptions::Scheme::Bilinear;
  throw UsageError(field("SubdivOptions::scheme") + " " + s + ": expected catmark, loop, bilinear or auto");
}

SubdivOptions::Boundary parse_boundary(const std::string& s) {
  if (s == "edge-only") return SubdivOptions::Boundary::EdgeOnly;
  if (s == "edge-and-corner") return SubdivOptions::Boundary::EdgeAndCorner;
  if (s == "none") return SubdivOptions::Boundary::None;
  throw UsageError(field("SubdivOptions::boundary") + " " + s + ": expected edge-only, edge-and-corner or none");
}

static const char* const kFVarNames[] = {"none", "corners-only", "corners-plus1", "corners-plus2", "boundaries", "all"};

SubdivOptions::FVarLinear parse_fvar_linear(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (s == kFVarNames[i]) return static_cast<SubdivOptions::FVarLinear>(i);
  throw UsageError(field("SubdivOptions::fvar") + " " + s + ": expected none, corners-only, corners-plus1, corners-plus2, boundaries or all");
}

const char* to_string(SubdivOptions::Boundary b) {
  switch (b) {
    case SubdivOptions::Boundary::EdgeOnly: return "edge-only";
    case SubdivOptions::Boundary::EdgeAndCorner: return "edge-and-corner";
    case SubdivOptions::Boundary::None: return "none";
  }
  return "?";
}
const char* to_string(SubdivOptions::FVarLinear f) { return kFVarNames[static_cast<int>(f)]; }

struct SubdivPatches::Impl {
  CageTopology topo;
  std::vector<Bfr::Surface<double>> surf, fvar_surf;
  std::vector<std::vector<double>> points, fvar_points;  // patch points per face (3 or 2 doubles each)
  std::vector<int> first_corner;                           // face -> offset into the level's face-vertex arrays
  std::vector<char> has_surface;  // per face
  size_t regular = 0, without_surface = 0;
};

SubdivPatches::SubdivPatches(const Mesh& cage, const SubdivOptions& opt, bool face_varying_uv) : impl_(new Impl) {
  Impl& m = *impl_;
  m.topo = build_cage_topology(cage, opt, face_varying_uv ? FVarContent::UV : FVarContent::None);
  const Far::TopologyRefiner& refiner = *m.topo.refiner;
  // Caching on, in Bfr's thread-safe cache: faces whose neighbourhoods have the same topology (all the faces around a
  // pole, most of a regular grid) share one irregular patch tree. Without it a valence-360 pole's 360 faces each held
  // their own (1.6 GB for 720 faces).
  Bfr::SurfaceFactory::Options fo;
  fo.EnableCaching(true);
  fo.SetApproxLevelSmooth(opt.approx_level_smooth);
  fo.SetApproxLevelSharp(std::max(opt.approx_level_sharp, opt.approx_level_smooth));  // Bfr caps smooth at sharp
  if (face_varying_uv) fo.SetDefaultFVarID(0);
  using Cache = Bfr::SurfaceFactoryCacheThreaded<std::shared_mutex, std::shared_lock<std::shared_mutex>,
                                                 std::unique_lock<std::shared_mutex>>;
  const Bfr::RefinerSurfaceFactory<Cache> factory(refiner, fo);
  const size_t nf = cage.om.n_faces();
  m.surf.resize(nf);
  m.points.resize(nf);
  if (face_varying_uv) m.fvar_surf.resize(nf), m.fvar_points.resize(nf);
  std::vector<double> P(3 * cage.om.n_vertices());
  for (auto v : cage.om.vertices())
    for (int k = 0; k < 3; ++k) P[3 * v.idx() + k] = cage.om.point(v)[k];
  std::vector<double> UV;
  for (const Vec2d& uv : m.topo.fvar_values) UV.push_back(uv[0]), UV.push_back(uv[1]);
  std::vector<char> failed(nf, 0);
  m.has_surface.assign(nf, 1);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 64), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t f = r.begin(); f < r.end(); ++f) {
      const int fi = static_cast<int>(f);
      if (!factory.FaceHasLimitSurface(fi)) {
        m.has_surface[f] = 0;
        continue;
      }
      if (!factory.InitVertexSurface(fi, &m.surf[f])) {
        failed[f] = 1;
        continue;
      }
      m.points[f].resize(3 * m.surf[f].GetNumPatchPoints());
      m.surf[f].PreparePatchPoints(P.data(), 3, m.points[f].data(), 3);
      if (face_varying_uv) {
        if (!factory.InitFaceVaryingSurface(fi, &m.fvar_surf[f])) {
          failed[f] = 2;
          continue;
        }
        m.fvar_points[f].resize(2 * m.fvar_surf[f].GetNumPatchPoints());
        m.fvar_surf[f].PreparePatchPoints(UV.data(), 2, m.fvar_points[f].data(), 2);
      }
    }
  });
  for (size_t f = 0; f < nf; ++f) {
    if (failed[f])
      throw MeshError(cage.source, "face " + std::to_string(f) + ": OpenSubdiv has no limit surface for it" +
                                       (failed[f] == 2 ? " (face-varying UVs)" : ""));
    if (!m.has_surface[f]) {
      ++m.without_surface;
      continue;
    }
    m.regular += m.surf[f].IsRegular();
  }
}

SubdivPatches::~SubdivPatches() = default;

PatchScheme SubdivPatches::scheme() const { return impl_->topo.scheme; }
size_t SubdivPatches::num_faces() const { return impl_->surf.size(); }
size_t SubdivPatches::num_vertices() const { return impl_->topo.refiner->GetLevel(0).GetNumVertices(); }
size_t SubdivPatches::num_edges() const { return impl_->topo.refiner->GetLevel(0).GetNumEdges(); }
int SubdivPatches::face_size(size_t f) const {
  return impl_->topo.refiner->GetLevel(0).GetFaceVertices(static_cast<int>(f)).size();
}
int SubdivPatches::face_vertex(size_t f, int k) const {
  return impl_->topo.refiner->GetLevel(0).GetFaceVertices(static_cast<int>(f))[k];
}
int SubdivPatches::face_edge(size_t f, int k) const {
  return impl_->topo.refiner->GetLevel(0).GetFaceEdges(static_cast<int>(f))[k];
}
bool SubdivPatches::face_edge_reversed(size_t f, int k) const {
  const auto& level = impl_->topo.refiner->GetLevel(0);
  const int e = level.GetFaceEdges(static_cast<int>(f))[k];
  return level.GetEdgeVertices(e)[0] != level.GetFaceVertices(static_cast<int>(f))[k];
}

void SubdivPatches::evaluate(size_t f, const double st[2], LimitSample& out) const {
  if (!impl_->has_surface[f]) {  // a hole: no surface to evaluate (callers skip these faces)
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.P = out.Du = out.Dv = Vec3d(nan, nan, nan);
    return;
  }
  impl_->surf[f].Evaluate(st, impl_->points[f].data(), 3, out.P.data(), out.Du.data(), out.Dv.data());
}

bool SubdivPatches::has_face_varying_uv() const { return !impl_->fvar_surf.empty(); }

Vec2d SubdivPatches::face_varying_uv(size_t f, const double st[2], Vec2d* d_ds, Vec2d* d_dt) const {
  Vec2d uv(0, 0), du(0, 0), dv(0, 0);
  impl_->fvar_surf[f].Evaluate(st, impl_->fvar_points[f].data(), 2, uv.data(), du.data(), dv.data());
  if (d_ds) *d_ds = du;
  if (d_dt) *d_dt = dv;
  return uv;
}

size_t SubdivPatches::irregular_faces() const { return num_faces() - impl_->regular - impl_->without_surface; }
bool SubdivPatches::face_has_surface(size_t f) const { return impl_->has_surface[f] != 0; }
size_t SubdivPatches::faces_without_surface() const { return impl_->without_surface; }

}  // namespace texmap
