#include "tests/support/far_reference.h"

#include "mapping/patch/far_topology.h"

#include <algorithm>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>

namespace texmap {

namespace Far = OpenSubdiv::Far;

namespace {
template <int N>
struct Prim {  // the point type Far's templates interpolate
  double x[N];
  void Clear(void* = nullptr) {
    for (double& v : x) v = 0;
  }
  void AddWithWeight(const Prim& p, double w) {
    for (int k = 0; k < N; ++k) x[k] += w * p.x[k];
  }
};
using P3 = Prim<3>;
using P2 = Prim<2>;
}  // namespace

struct FarPatchEvaluator::Impl {
  CageTopology topo;
  std::unique_ptr<Far::PatchTable> table;
  std::unique_ptr<Far::PatchMap> map;
  std::vector<P3> points;
};

FarPatchEvaluator::FarPatchEvaluator(const Mesh& cage, const SubdivOptions& opt) : impl_(new Impl) {
  const int smooth_isolation = opt.approx_level_smooth, sharp_isolation = std::max(opt.approx_level_sharp, smooth_isolation);
  Impl& m = *impl_;
  m.topo = build_cage_topology(cage, opt, FVarContent::None);
  Far::TopologyRefiner& refiner = *m.topo.refiner;
  // As Bfr: smooth irregular features approximated at one level, sharp ones at another, infinitely sharp creases
  // as regular patches.
  Far::TopologyRefiner::AdaptiveOptions ao(sharp_isolation);
  ao.secondaryLevel = smooth_isolation;
  ao.useInfSharpPatch = true;
  refiner.RefineAdaptive(ao);
  Far::PatchTableFactory::Options po(sharp_isolation);
  po.useInfSharpPatch = true;
  po.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  po.SetPatchPrecision<double>();
  po.SetFVarPatchPrecision<double>();
  m.table.reset(Far::PatchTableFactory::Create(refiner, po));
  const int nref = refiner.GetNumVerticesTotal(), nloc = m.table->GetNumLocalPoints();
  m.points.resize(nref + nloc);
  for (auto v : cage.om.vertices())
    for (int k = 0; k < 3; ++k) m.points[v.idx()].x[k] = cage.om.point(v)[k];
  Far::PrimvarRefinerReal<double> pr(refiner);
  P3* src = m.points.data();
  for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
    P3* dst = src + refiner.GetLevel(level - 1).GetNumVertices();
    pr.Interpolate(level, src, dst);
    src = dst;
  }
  // ComputeLocalPointValues() assumes float stencils; the table was built in double.
  if (nloc) m.table->GetLocalPointStencilTable<double>()->UpdateValues(m.points.data(), m.points.data() + nref);
  m.map.reset(new Far::PatchMap(*m.table));
}

FarPatchEvaluator::~FarPatchEvaluator() = default;

size_t FarPatchEvaluator::num_patches() const { return impl_->table->GetNumPatchesTotal(); }

void FarPatchEvaluator::evaluate(int face, double s, double t, LimitSample& out) const {
  const Impl& m = *impl_;
  const Far::PatchTable::PatchHandle* h = m.map->FindPatch(face, s, t);
  out = LimitSample{};
  if (!h) return;
  double wP[20], wDs[20], wDt[20];
  m.table->EvaluateBasis(*h, s, t, wP, wDs, wDt);
  const Far::ConstIndexArray cvs = m.table->GetPatchVertices(*h);
  for (int i = 0; i < cvs.size(); ++i) {
    const P3& p = m.points[cvs[i]];
    for (int k = 0; k < 3; ++k) {
      out.P[k] += wP[i] * p.x[k];
      out.Du[k] += wDs[i] * p.x[k];
      out.Dv[k] += wDt[i] * p.x[k];
    }
  }
}

UniformRefinement far_uniform(const Mesh& cage, const SubdivOptions& opt, int level, bool limit) {
  CageTopology topo = build_cage_topology(cage, opt, FVarContent::DomainCorners);
  Far::TopologyRefiner& refiner = *topo.refiner;
  Far::TopologyRefiner::UniformOptions uo(level);
  uo.fullTopologyInLastLevel = true;
  refiner.RefineUniform(uo);
  std::vector<P3> pts(refiner.GetNumVerticesTotal());
  std::vector<P2> fv(refiner.GetNumFVarValuesTotal(0));
  for (auto v : cage.om.vertices())
    for (int k = 0; k < 3; ++k) pts[v.idx()].x[k] = cage.om.point(v)[k];
  for (size_t i = 0; i < topo.fvar_values.size(); ++i) fv[i].x[0] = topo.fvar_values[i][0], fv[i].x[1] = topo.fvar_values[i][1];
  Far::PrimvarRefinerReal<double> pr(refiner);
  P3* src = pts.data();
  P2* fsrc = fv.data();
  for (int l = 1; l <= level; ++l) {
    P3* dst = src + refiner.GetLevel(l - 1).GetNumVertices();
    P2* fdst = fsrc + refiner.GetLevel(l - 1).GetNumFVarValues(0);
    pr.Interpolate(l, src, dst);
    pr.InterpolateFaceVarying(l, fsrc, fdst, 0);
    src = dst, fsrc = fdst;
  }
  const Far::TopologyLevel& last = refiner.GetLevel(level);
  UniformRefinement u;
  std::vector<P3> lim;
  if (limit) {
    lim.resize(last.GetNumVertices());
    P3* limit_dst = lim.data();
    pr.Limit(src, limit_dst);
    src = lim.data();
  }
  u.points.resize(last.GetNumVertices());
  for (int v = 0; v < last.GetNumVertices(); ++v) u.points[v] = Vec3d(src[v].x[0], src[v].x[1], src[v].x[2]);
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fvs = last.GetFaceVertices(f), fvv = last.GetFaceFVarValues(f, 0);
    for (int k = 0; k < fvs.size(); ++k) {
      u.cv.push_back(fvs[k]);
      u.corner_st.emplace_back(fsrc[fvv[k]].x[0], fsrc[fvv[k]].x[1]);
    }
    u.offs.push_back(static_cast<int>(u.cv.size()));
    int parent = f;
    for (int l = level; l > 0; --l) parent = refiner.GetLevel(l).GetFaceParentFace(parent);
    u.base_face.push_back(parent);
    u.hole.push_back(last.IsFaceHole(f) ? 1 : 0);
  }
  return u;
}

}  // namespace texmap
