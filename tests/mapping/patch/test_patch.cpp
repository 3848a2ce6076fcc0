// Bicubic patches: Bfr against the closed-form B-spline basis and against Far's PatchTable, the watertight
// tessellation and its atlas, face-varying UVs, and Bezier patch sets.
#include "mapping/patch/bezier_patches.h"
#include "tests/support/far_reference.h"
#include "mapping/patch/ngon_layout.h"
#include "mapping/patch/subdiv_patches.h"
#include "mapping/patch/tessellate_patches.h"
#include "mesh/diagnostics.h"
#include "mesh/mesh_soup.h"
#include "tests/support/patch_distance.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>

namespace texmap {
namespace {

Mesh mesh_of(std::vector<Vec3d> pts, const std::vector<std::vector<int>>& faces, const std::vector<Vec2d>* corner_uv = nullptr) {
  MeshSoup s;
  s.file = "test";
  s.positions = std::move(pts);
  for (const auto& f : faces) {
    for (int v : f) s.corner_vertex.push_back(v);
    s.face_offsets.push_back(static_cast<uint32_t>(s.corner_vertex.size()));
  }
  if (corner_uv) {
    s.uv_pool = *corner_uv;
    for (size_t k = 0; k < corner_uv->size(); ++k) s.corner_uv.push_back(static_cast<int64_t>(k));
  }
  Warnings w;
  return build_mesh(std::move(s), w);
}

// An n x n grid of quads over [0,n]^2 with a bumpy height (so no derivative is trivially zero).
double height(int i, int j) { return 0.4 * std::sin(1.3 * i + 0.7 * j) + 0.05 * ((i * 7 + j * 13) % 5); }
Mesh bumpy_grid(int n, bool with_uv = false) {
  std::vector<Vec3d> pts;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) pts.emplace_back(i, j, height(i, j));
  std::vector<std::vector<int>> faces;
  std::vector<Vec2d> uv;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      faces.push_back({j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i});
      // UV affine in the grid index (0.1 i + 0.02 j, 0.03 i + 0.1 j): B-splines reproduce it exactly.
      for (auto [a, b] : {std::pair{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}) uv.emplace_back(0.1 * a + 0.02 * b, 0.03 * a + 0.1 * b);
    }
  return mesh_of(pts, faces, with_uv ? &uv : nullptr);
}

void bspline(double x, double N[4], double D[4]) {
  N[0] = (1 - x) * (1 - x) * (1 - x) / 6;
  N[1] = (3 * x * x * x - 6 * x * x + 4) / 6;
  N[2] = (-3 * x * x * x + 3 * x * x + 3 * x + 1) / 6;
  N[3] = x * x * x / 6;
  D[0] = -(1 - x) * (1 - x) / 2;
  D[1] = (9 * x * x - 12 * x) / 6;
  D[2] = (-9 * x * x + 6 * x + 3) / 6;
  D[3] = x * x / 2;
}

size_t boundary_edges(const PolyMesh& om) {
  size_t n = 0;
  for (auto e : om.edges()) n += om.is_boundary(e);
  return n;
}

TEST(Patch, BfrEqualsTheClosedFormBSplineOnRegularFaces) {
  const int n = 7;
  const Mesh cage = bumpy_grid(n);
  const SubdivPatches sp(cage, SubdivOptions{}, false);
  EXPECT_EQ(sp.scheme(), PatchScheme::Catmark);
  auto ij = [&](int v) { return std::pair<int, int>{v % (n + 1), v / (n + 1)}; };
  double worst = 0;
  int tested = 0;
  for (size_t f = 0; f < sp.num_faces(); ++f) {
    const auto [i0, j0] = ij(sp.face_vertex(f, 0));
    const auto [i1, j1] = ij(sp.face_vertex(f, 1));
    const auto [i3, j3] = ij(sp.face_vertex(f, 3));
    bool interior = true;
    for (int k = 0; k < 4; ++k) {
      const auto [i, j] = ij(sp.face_vertex(f, k));
      interior = interior && i > 0 && i < n && j > 0 && j < n;
    }
    if (!interior) continue;
    const int dsi = i1 - i0, dsj = j1 - j0, dti = i3 - i0, dtj = j3 - j0;
    for (double s : {0.0, 0.21, 0.5, 0.83, 1.0})
      for (double t : {0.0, 0.37, 0.64, 1.0}) {
        double Ns[4], Ds[4], Nt[4], Dt[4];
        bspline(s, Ns, Ds);
        bspline(t, Nt, Dt);
        Vec3d P(0, 0, 0), Du(0, 0, 0), Dv(0, 0, 0);
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) {
            const int i = i0 + (a - 1) * dsi + (b - 1) * dti, j = j0 + (a - 1) * dsj + (b - 1) * dtj;
            const Vec3d c(i, j, height(i, j));
            P += Ns[a] * Nt[b] * c;
            Du += Ds[a] * Nt[b] * c;
            Dv += Ns[a] * Dt[b] * c;
          }
        LimitSample ls;
        const double st[2] = {s, t};
        sp.evaluate(f, st, ls);
        worst = std::max({worst, (ls.P - P).norm(), (ls.Du - Du).norm(), (ls.Dv - Dv).norm()});
        ++tested;
      }
  }
  EXPECT_EQ(tested, (n - 2) * (n - 2) * 20);
  EXPECT_LT(worst, 1e-12);
  std::printf("Bfr vs closed-form B-spline: worst |difference| %.3g over %d samples\n", worst, tested);
}

// A disc of k quads around one centre vertex (valence k), non-planar, with a boundary.
Mesh fan(int k) {
  std::vector<Vec3d> pts{Vec3d(0, 0, 0.3)};
  for (int i = 0; i < 2 * k; ++i) {
    const double a = M_PI * i / k, r = i % 2 ? 0.8 : 1.0;
    pts.emplace_back(r * std::cos(a), r * std::sin(a), 0.2 * std::sin(3 * a));
  }
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < k; ++i) faces.push_back({0, 1 + 2 * i, 1 + (2 * i + 1) % (2 * k), 1 + (2 * i + 2) % (2 * k)});
  return mesh_of(pts, faces);
}

double bfr_vs_far(const Mesh& cage, const SubdivOptions& opt) {
  const SubdivPatches sp(cage, opt, false);
  const FarPatchEvaluator far(cage, opt);
  double worst = 0;
  for (size_t f = 0; f < sp.num_faces(); ++f)
    for (double s : {0.0, 0.1, 0.5, 0.9, 1.0})
      for (double t : {0.0, 0.3, 0.7, 1.0}) {
        const double st[2] = {s, t};
        LimitSample a, b;
        sp.evaluate(f, st, a);
        far.evaluate(static_cast<int>(f), s, t, b);
        worst = std::max({worst, (a.P - b.P).norm(), (a.Du - b.Du).norm(), (a.Dv - b.Dv).norm()});
      }
  return worst;
}

// Bfr against a third method: Far's uniform refinement with every refined point moved to its limit position
// (PrimvarRefiner::Limit), at the refined points' domain coordinates; `corners_only` keeps the points that are
// cage vertices or lie on the limit at the patch corners Bfr's approximations interpolate.
double bfr_vs_far_limit(const Mesh& cage, const SubdivOptions& opt, int level, bool corners_only) {
  const SubdivPatches sp(cage, opt, false);
  const UniformRefinement u = far_uniform(cage, opt, level, true);
  double worst = 0;
  for (size_t q = 0; q + 1 < u.offs.size(); ++q)
    for (int c = u.offs[q]; c < u.offs[q + 1]; ++c) {
      const Vec2d st = u.corner_st[c];
      if (corners_only && !((st[0] == 0 || st[0] == 1) && (st[1] == 0 || st[1] == 1))) continue;
      const double x[2] = {st[0], st[1]};
      LimitSample a;
      sp.evaluate(u.base_face[q], x, a);
      worst = std::max(worst, (a.P - u.points[u.cv[c]]).norm());
    }
  return worst;
}

TEST(Patch, BfrAgreesWithFarAtExtraordinaryVerticesAndBoundaries) {
  const double cube = bfr_vs_far(shapes::cube(), SubdivOptions{});  // valence 3, closed
  EXPECT_LT(cube, 1e-12);
  for (int k : {3, 5, 8}) {  // interior vertex of valence k, boundary all around
    const double d = bfr_vs_far(fan(k), SubdivOptions{});
    EXPECT_LT(d, 1e-12) << "valence " << k;
    // Edge-only boundaries: Far's PatchTable and Bfr differ near the boundary corners (valence-2 vertices, smooth
    // under edge-only), by up to 0.07 here; Far's exact limit positions of refined points side with Bfr, so they
    // are the reference: Bfr's approximation at level L interpolates the limit at the level-L points.
    SubdivOptions eo;
    eo.boundary = SubdivOptions::Boundary::EdgeOnly;
    const double eo_corners = bfr_vs_far_limit(fan(k), eo, 3, true);
    eo.approx_level_smooth = 3;
    const double eo_level3 = bfr_vs_far_limit(fan(k), eo, 3, false);
    EXPECT_LT(eo_corners, 1e-12) << "valence " << k;
    EXPECT_LT(eo_level3, 1e-12) << "valence " << k;
    // The approximation level is a measured speed/accuracy option: against the limit at level-6 points, level 4
    // is much closer than level 2.
    SubdivOptions l2, l4;
    l4.approx_level_smooth = 4;
    const double e2 = bfr_vs_far_limit(fan(k), l2, 6, false), e4 = bfr_vs_far_limit(fan(k), l4, 6, false);
    EXPECT_LT(e4, 0.5 * e2) << "valence " << k;
    std::printf("valence %d: Bfr vs Far PatchTable %.3g; edge-only vs Far limit points %.3g (corners), %.3g (level 3); "
                "level-6 limit points: approx level 2 %.3g, level 4 %.3g\n", k, d, eo_corners, eo_level3, e2, e4);
  }
  const double grid = bfr_vs_far(bumpy_grid(4), SubdivOptions{});  // boundaries and boundary corners
  EXPECT_LT(grid, 1e-6);
  std::printf("cube %.3g, grid with boundary %.3g\n", cube, grid);
}

TEST(Patch, CreasesAndCornersChangeTheSurfaceAsOpenSubdivDefines) {
  // An infinitely sharp crease on a cube edge makes the limit pass through the crease's limit curve: the crease's
  // endpoints then interpolate toward the cage edge; an infinitely sharp corner makes the limit hit the vertex.
  Mesh cage = shapes::cube();
  SubdivOptions corner;
  corner.corner_vertices = {0};
  corner.corner_sharpness = {10};
  const SubdivPatches smooth(cage, SubdivOptions{}, false), sharp(cage, corner, false);
  const Vec3d v0 = cage.om.point(OpenMesh::VertexHandle(0));
  // Find a face and corner at vertex 0.
  for (size_t f = 0; f < sharp.num_faces(); ++f)
    for (int k = 0; k < 4; ++k)
      if (sharp.face_vertex(f, k) == 0) {
        double st[2];
        domain_corner(PatchScheme::Catmark, 4, k, st);
        LimitSample a, b;
        sharp.evaluate(f, st, a);
        smooth.evaluate(f, st, b);
        EXPECT_LT((a.P - v0).norm(), 1e-12);
        EXPECT_GT((b.P - v0).norm(), 0.1);
        EXPECT_LT((bfr_vs_far(cage, corner)), 1e-6);
        return;
      }
  FAIL() << "no face at vertex 0";
}

TEST(Patch, TessellationOfAClosedCageIsClosedAndSharesEveryEdgePoint) {
  const Mesh cage = shapes::torus(8, 6);
  const SubdivPatches sp(cage, SubdivOptions{}, false);
  const PatchAtlas atlas = layout_atlas(sp.num_faces(), 1024, 4);
  for (int rate : {1, 3, 6}) {
    TessellateOptions o;
    o.rate = rate;
    o.atlas = &atlas;
    const PatchTessellation t = tessellate_patches(sp, o, "torus");
    const PolyMesh& om = t.mesh.om;
    EXPECT_EQ(boundary_edges(om), 0u) << "rate " << rate;
    // V + E (r - 1) + F (r - 1)^2 points: every shared point made once.
    const size_t V = sp.num_vertices(), E = sp.num_edges(), F = sp.num_faces();
    EXPECT_EQ(om.n_vertices(), V + E * (rate - 1) + F * (rate - 1) * (rate - 1)) << "rate " << rate;
    EXPECT_EQ(om.n_faces(), 2 * F * rate * rate);
    // Every output vertex lies on the limit surface: evaluated points, so the Euler characteristic of a torus is 0.
    EXPECT_EQ(static_cast<long>(om.n_vertices()) - static_cast<long>(om.n_edges()) + static_cast<long>(om.n_faces()), 0);
  }
}

TEST(Patch, QuadsKeepBfrsQuadsAndTheSamePoints) {
  const Mesh cage = shapes::torus(8, 6);
  const SubdivPatches sp(cage, SubdivOptions{}, false);
  const PatchAtlas atlas = layout_atlas(sp.num_faces(), 1024, 4);
  TessellateOptions o;
  o.rate = 3;
  o.quads = true;
  o.atlas = &atlas;
  const PatchTessellation t = tessellate_patches(sp, o, "torus");
  const PolyMesh& om = t.mesh.om;
  EXPECT_EQ(om.n_faces(), sp.num_faces() * 9);
  for (auto f : om.faces()) ASSERT_EQ(om.valence(f), 4u);
  EXPECT_EQ(om.n_vertices(), sp.num_vertices() + sp.num_edges() * 2 + sp.num_faces() * 4);
  EXPECT_EQ(boundary_edges(om), 0u);
  // With a tolerance: mixed rates leave triangles in the transitions, still closed, tolerance met at the quads'
  // centres and edge midpoints.
  o.tolerance = 0.002;
  const PatchTessellation u = tessellate_patches(sp, o, "torus");
  size_t quads = 0;
  for (auto f : u.mesh.om.faces()) quads += u.mesh.om.valence(f) == 4;
  EXPECT_GT(quads, u.mesh.om.n_faces() / 2);
  EXPECT_EQ(boundary_edges(u.mesh.om), 0u);
  EXPECT_TRUE(u.report.tolerance_reached);
  EXPECT_LE(u.report.max_error, 0.002);
}

TEST(Patch, AtlasTilesAreDisjointInsideTheUnitSquareAndHoldTheirFacesCorners) {
  const Mesh cage = shapes::torus(7, 5);  // 35 faces: a 6 x 6 grid with one row partly empty
  const SubdivPatches sp(cage, SubdivOptions{}, false);
  for (int gutter : {0, 3}) {
    const PatchAtlas atlas = layout_atlas(sp.num_faces(), 512, gutter);
    ASSERT_EQ(atlas.tiles.size(), sp.num_faces());
    for (size_t a = 0; a < atlas.tiles.size(); ++a) {
      const AtlasTile& A = atlas.tiles[a];
      EXPECT_GE(A.u0, 0);
      EXPECT_GE(A.v0, 0);
      EXPECT_LE(A.u1, 1);
      EXPECT_LE(A.v1, 1);
      EXPECT_LT(A.u0, A.u1);
      EXPECT_LT(A.v0, A.v1);
      for (size_t b = a + 1; b < atlas.tiles.size(); ++b) {
        const AtlasTile& B = atlas.tiles[b];
        // Separated by at least the gutter (in texels) along u or v.
        const double gap = std::max(std::max(B.u0 - A.u1, A.u0 - B.u1), std::max(B.v0 - A.v1, A.v0 - B.v1)) * 512;
        EXPECT_GE(gap, gutter - 1e-9) << a << " " << b;
      }
    }
    TessellateOptions o;
    o.tolerance = 0.002;
    o.atlas = &atlas;
    const PatchTessellation t = tessellate_patches(sp, o, "torus");
    const PolyMesh& om = t.mesh.om;
    for (auto f : om.faces()) {
      const AtlasTile& T = atlas.tiles[t.base_face[f.idx()]];
      for (auto h : om.fh_range(f)) {
        const Vec2d uv = om.texcoord2D(h);
        EXPECT_TRUE(uv[0] >= T.u0 && uv[0] <= T.u1 && uv[1] >= T.v0 && uv[1] <= T.v1) << "face " << f.idx();
      }
    }
  }
  EXPECT_THROW(layout_atlas(1000, 64, 2), UsageError);
}

TEST(Patch, ToleranceModeMeetsItsToleranceAndKeepsFlatRegionsCoarse) {
  // A grid that is flat on one half (z = 0) and curved on the other.
  const int n = 6;
  std::vector<Vec3d> pts;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) pts.emplace_back(i, j, i > 3 ? 0.5 * (i - 3) * (i - 3) * std::cos(j) : 0.0);
  std::vector<std::vector<int>> faces;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) faces.push_back({j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i});
  const Mesh cage = mesh_of(pts, faces);
  const SubdivPatches sp(cage, SubdivOptions{}, false);
  const PatchAtlas atlas = layout_atlas(sp.num_faces(), 1024, 2);
  for (double tol : {0.01, 0.001}) {
    TessellateOptions o;
    o.tolerance = tol;
    o.atlas = &atlas;
    const PatchTessellation t = tessellate_patches(sp, o, "grid");
    EXPECT_TRUE(t.report.tolerance_reached);
    EXPECT_LE(t.report.max_error, tol);
    const double dense = test::facet_distance(sp, t, atlas);
    EXPECT_LE(dense, 1.5 * tol) << "tolerance " << tol;
    // Faces far from the curved half stay at two triangles.
    std::map<int, int> per_face;
    for (int bf : t.base_face) ++per_face[bf];
    EXPECT_EQ(per_face[0], 2);
    EXPECT_GT(per_face[n - 1], 8);
    std::printf("tolerance %g: %zu triangles, reported %.3g, dense %.3g\n", tol, t.report.faces_out, t.report.max_error, dense);
  }
}

// The displaced limit surface (what displace --limit tessellates) as a PatchSet of its own, for the dense check:
// P + d(P) N^, evaluated independently of the tessellator's code path. (A height that is a function of the point is
// the same on both sides of every shared edge; a map that differs across tiles is averaged there instead.)
class DisplacedSurface final : public PatchSet {
 public:
  DisplacedSurface(const PatchSet& base, std::function<double(const Vec3d&)> d) : base_(base), d_(std::move(d)) {}
  PatchScheme scheme() const override { return base_.scheme(); }
  size_t num_faces() const override { return base_.num_faces(); }
  size_t num_vertices() const override { return base_.num_vertices(); }
  size_t num_edges() const override { return base_.num_edges(); }
  int face_size(size_t f) const override { return base_.face_size(f); }
  int face_vertex(size_t f, int k) const override { return base_.face_vertex(f, k); }
  int face_edge(size_t f, int k) const override { return base_.face_edge(f, k); }
  bool face_edge_reversed(size_t f, int k) const override { return base_.face_edge_reversed(f, k); }
  void evaluate(size_t f, const double st[2], LimitSample& out) const override {
    base_.evaluate(f, st, out);
    out.P += d_(out.P) * out.unit_normal();
  }

 private:
  const PatchSet& base_;
  std::function<double(const Vec3d&)> d_;
};

TEST(Patch, DisplacedLimitSurfaceMeetsTheTolerance) {
  const Mesh cage = shapes::torus(8, 6);
  const SubdivPatches sp(cage, SubdivOptions{}, false);
  const PatchAtlas atlas = layout_atlas(sp.num_faces(), 1024, 4);
  // Ripples along x: 4 periods per unit, amplitude 0.02.
  auto d = [](const Vec3d& p) { return 0.02 * std::sin(2 * M_PI * 4 * p[0]); };
  const DisplacedSurface ds(sp, d);
  for (double tol : {0.004, 0.001}) {
    TessellateOptions o;
    o.tolerance = tol;
    o.atlas = &atlas;
    o.displacement = [&d](const Vec2d&, double, const LimitSample& s) { return d(s.P); };
    const PatchTessellation t = tessellate_patches(sp, o, "torus");
    EXPECT_TRUE(t.report.tolerance_reached);
    const double dense = test::facet_distance(ds, t, atlas);
    EXPECT_LE(dense, 1.5 * tol) << "tolerance " << tol;
    EXPECT_EQ(boundary_edges(t.mesh.om), 0u);
    // Without the displacement the same tolerance needs far fewer faces: the map asked for the rest.
    TessellateOptions plain = o;
    plain.displacement = nullptr;
    EXPECT_LT(tessellate_patches(sp, plain, "torus").report.faces_out * 2, t.report.faces_out);
    std::printf("displaced, tolerance %g: %zu faces, dense distance %.3g\n", tol, t.report.faces_out, dense);
  }
}

TEST(Patch, FaceVaryingUVsReproduceAnAffineLayoutOnRegularFaces) {
  const int n = 6;
  const Mesh cage = bumpy_grid(n, true);
  SubdivOptions o;
  o.fvar = SubdivOptions::FVarLinear::None;  // fully smooth UVs: B-splines reproduce an affine function exactly
  const SubdivPatches sp(cage, o, true);
  ASSERT_TRUE(sp.has_face_varying_uv());
  double worst = 0;
  for (size_t f = 0; f < sp.num_faces(); ++f) {
    const int v0 = sp.face_vertex(f, 0), v1 = sp.face_vertex(f, 1), v3 = sp.face_vertex(f, 3);
    const int i0 = v0 % (n + 1), j0 = v0 / (n + 1);
    if (i0 == 0 || j0 == 0 || i0 >= n - 1 || j0 >= n - 1) continue;
    const int di = v1 % (n + 1) - i0, dj = v1 / (n + 1) - j0, ei = v3 % (n + 1) - i0, ej = v3 / (n + 1) - j0;
    for (double s : {0.0, 0.3, 1.0})
      for (double t : {0.2, 0.9}) {
        const double st[2] = {s, t};
        Vec2d d_ds, d_dt;
        const Vec2d uv = sp.face_varying_uv(f, st, &d_ds, &d_dt);
        const double a = i0 + s * di + t * ei, b = j0 + s * dj + t * ej;
        worst = std::max(worst, (uv - Vec2d(0.1 * a + 0.02 * b, 0.03 * a + 0.1 * b)).norm());
        worst = std::max(worst, (d_ds - Vec2d(0.1 * di + 0.02 * dj, 0.03 * di + 0.1 * dj)).norm());
      }
  }
  EXPECT_LT(worst, 1e-12);
  // Through the tessellation: the output corners carry those UVs, and O_u, O_v satisfy [Du Dv] = [O_u O_v] J.
  TessellateOptions to;
  to.rate = 2;
  to.face_varying_uv = true;
  const PatchTessellation t = tessellate_patches(sp, to, "grid");
  EXPECT_TRUE(t.mesh.attrs.corner_uvs);
  EXPECT_FALSE(t.corner_Ou.empty());
  EXPECT_THROW(SubdivPatches(bumpy_grid(3, false), o, true), MeshError);
  // O_u, O_v in closed form: on a flat grid under the bilinear scheme with linear face-varying UVs, uv = M (x, y),
  // M = [0.1 0.02; 0.03 0.1], so dP/du and dP/dv are the columns of M^-1.
  const int m = 4;
  std::vector<Vec3d> flat;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) flat.emplace_back(i, j, 0);
  std::vector<std::vector<int>> faces;
  std::vector<Vec2d> uv;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      faces.push_back({j * (m + 1) + i, j * (m + 1) + i + 1, (j + 1) * (m + 1) + i + 1, (j + 1) * (m + 1) + i});
      for (auto [a, b] : {std::pair{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}) uv.emplace_back(0.1 * a + 0.02 * b, 0.03 * a + 0.1 * b);
    }
  SubdivOptions bl;
  bl.scheme = SubdivOptions::Scheme::Bilinear;
  bl.fvar = SubdivOptions::FVarLinear::All;
  const SubdivPatches fp(mesh_of(flat, faces, &uv), bl, true);
  to.rate = 3;
  const PatchTessellation ft = tessellate_patches(fp, to, "flat");
  const double det = 0.1 * 0.1 - 0.02 * 0.03;
  const Vec3d Ou(0.1 / det, -0.03 / det, 0), Ov(-0.02 / det, 0.1 / det, 0);
  double frame_err = 0;
  for (auto h : ft.mesh.om.halfedges()) {
    if (ft.mesh.om.is_boundary(h)) continue;
    frame_err = std::max({frame_err, (ft.corner_Ou[h.idx()] - Ou).norm(), (ft.corner_Ov[h.idx()] - Ov).norm()});
  }
  EXPECT_LT(frame_err, 1e-9 * Ou.norm());
}

TEST(Patch, LoopTriangles) {
  const Mesh tri = shapes::uv_sphere(8, 5, 1.0, Vec3d(0, 0, 0), true);
  const SubdivPatches sp(tri, SubdivOptions{}, false);  // auto: all triangles -> Loop
  EXPECT_EQ(sp.scheme(), PatchScheme::Loop);
  const PatchAtlas atlas = layout_atlas(sp.num_faces(), 2048, 2);
  TessellateOptions o;
  o.rate = 4;
  o.atlas = &atlas;
  const PatchTessellation t = tessellate_patches(sp, o, "sphere");
  EXPECT_EQ(boundary_edges(t.mesh.om), 0u);
  EXPECT_EQ(t.mesh.om.n_faces(), sp.num_faces() * 16);
  // Loop's limit of a sphere-like cage stays near the unit sphere, inside it (subdivision shrinks).
  for (auto v : t.mesh.om.vertices()) EXPECT_LT(t.mesh.om.point(v).norm(), 1.0 + 1e-9);
}

// Bfr's sub-face convention that the n-gon layout relies on: sub-face k's normalized (1, x) is sub-face k+1's (x, 1)
// (the spoke from edge k's midpoint to the centre), and (0, 0) is corner k.
TEST(Patch, NGonSubFacesMeetAsTheLayoutAssumes) {
  // A non-planar pentagon and a triangle (both irregular under Catmull-Clark) sharing an edge.
  std::vector<Vec3d> pts{Vec3d(0, 0, 0), Vec3d(1, 0, 0.2), Vec3d(1.3, 1, 0), Vec3d(0.5, 1.6, 0.3), Vec3d(-0.3, 1, 0), Vec3d(0.5, -1, 0.1)};
  const Mesh cage = mesh_of(pts, {{0, 1, 2, 3, 4}, {0, 5, 1}});
  const SubdivPatches sp(cage, SubdivOptions{}, false);
  ASSERT_EQ(sp.scheme(), PatchScheme::Catmark);
  for (size_t f = 0; f < 2; ++f) {
    const int n = sp.face_size(f);
    const NGonLayout L(PatchScheme::Catmark, n);
    ASSERT_FALSE(L.identity());
    for (int k = 0; k < n; ++k)
      for (double x : {0.0, 0.3, 1.0}) {
        double a[2], b[2];
        const double pa[2] = {1, x}, pb[2] = {x, 1};
        L.subface_point(k, pa, a);
        L.subface_point((k + 1) % n, pb, b);
        LimitSample A, B;
        sp.evaluate(f, a, A);
        sp.evaluate(f, b, B);
        EXPECT_LT((A.P - B.P).norm(), 1e-12) << "face " << f << " sub-face " << k << " x " << x;
        // The layout is continuous there too, and inverts.
        EXPECT_LT((L.to_layout(a) - L.to_layout(b)).norm(), 1e-12);
        double back[2];
        L.to_domain(L.to_layout(a), back);
        LimitSample C;
        sp.evaluate(f, back, C);
        EXPECT_LT((C.P - A.P).norm(), 1e-9);
      }
  }
  // Tessellated: watertight, and no UV triangle flipped (the layout keeps the face's winding).
  const PatchAtlas atlas = layout_atlas(2, 1024, 4);
  for (double tol : {0.0, 0.002}) {
    TessellateOptions o;
    o.rate = 5;
    o.tolerance = tol;
    o.atlas = &atlas;
    const PatchTessellation t = tessellate_patches(sp, o, "ngon");
    const PolyMesh& om = t.mesh.om;
    const size_t boundary = boundary_edges(om);
    size_t flipped = 0;
    for (auto fh : om.faces()) {
      Vec2d uv[3];
      int k = 0;
      for (auto h : om.fh_range(fh)) uv[k++] = om.texcoord2D(h);
      const Vec2d e1 = uv[1] - uv[0], e2 = uv[2] - uv[0];
      flipped += e1[0] * e2[1] - e1[1] * e2[0] <= 0;
    }
    EXPECT_EQ(flipped, 0u) << "tolerance " << tol;
    // The boundary: the 6 outer cage edges at 5 segments each; the shared edge is interior.
    if (tol > 0) {
      EXPECT_TRUE(t.report.tolerance_reached);
      EXPECT_LE(t.report.max_error, tol);
    } else {
      EXPECT_EQ(boundary, 6u * 5);
    }
  }
}

// ---- Bezier patches ----

BezierPatch patch_from(const std::function<Vec3d(int i, int j)>& f) {
  BezierPatch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.cp[i][j] = f(i, j);
  return p;
}

TEST(Bezier, CornersInterpolateTheCornerControlPoints) {
  const BezierPatch p = patch_from([](int i, int j) { return Vec3d(j + 0.1 * i * i, i, std::sin(i + 2.0 * j)); });
  const BezierPatches set({p});
  const double c[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Vec3d want[4] = {p.cp[0][0], p.cp[0][3], p.cp[3][3], p.cp[3][0]};
  for (int k = 0; k < 4; ++k) {
    LimitSample s;
    set.evaluate(0, c[k], s);
    EXPECT_EQ(s.P, want[k]) << "corner " << k;
  }
  // Edge derivative at a corner: 3 (cp[0][1] - cp[0][0]) along s.
  LimitSample s;
  set.evaluate(0, c[0], s);
  EXPECT_LT((s.Du - 3 * (p.cp[0][1] - p.cp[0][0])).norm(), 1e-12);
  EXPECT_LT((s.Dv - 3 * (p.cp[1][0] - p.cp[0][0])).norm(), 1e-12);
  // Against a finite difference in the interior.
  const double st[2] = {0.3, 0.6}, sh[2] = {0.3 + 1e-6, 0.6}, th[2] = {0.3, 0.6 + 1e-6};
  LimitSample a, b, d;
  set.evaluate(0, st, a);
  set.evaluate(0, sh, b);
  set.evaluate(0, th, d);
  EXPECT_LT(((b.P - a.P) / 1e-6 - a.Du).norm(), 1e-5);
  EXPECT_LT(((d.P - a.P) / 1e-6 - a.Dv).norm(), 1e-5);
}

TEST(Bezier, AFlatPatchStaysFlat) {
  const BezierPatch p = patch_from([](int i, int j) { return Vec3d(j + 0.3 * std::sin(i * j), i + 0.2 * j * j, 0); });
  const BezierPatches set({p});
  const PatchAtlas atlas = layout_atlas(1, 256, 0);
  TessellateOptions o;
  o.tolerance = 1e-4;
  o.atlas = &atlas;
  const PatchTessellation t = tessellate_patches(set, o, "flat");
  for (auto v : t.mesh.om.vertices()) {
    EXPECT_EQ(t.mesh.om.point(v)[2], 0.0);
    EXPECT_NEAR(std::abs(t.mesh.om.normal(v)[2]), 1.0, 1e-12);
  }
}

TEST(Bezier, CollapsedRowsGiveFiniteLimitNormalsAndOneApexVertex) {
  // A teapot-lid-like patch: row 0 collapsed to the apex, a dome around it.
  const BezierPatch p = patch_from([](int i, int j) {
    const double r = i / 3.0, a = M_PI / 2 * j / 3.0;
    return Vec3d(r * std::cos(a), r * std::sin(a), 1 - r * r);
  });
  const BezierPatches set({p});
  EXPECT_EQ(set.collapsed_edges(), 1u);
  for (double s : {0.0, 0.4, 1.0}) {
    const double st[2] = {s, 0.0}, near[2] = {s, 1e-5};
    LimitSample a, b;
    set.evaluate(0, st, a);
    set.evaluate(0, near, b);
    const Vec3d n = a.unit_normal(), m = b.unit_normal();
    ASSERT_TRUE(std::isfinite(n[0]) && n.norm() > 0.5) << "s " << s;
    EXPECT_GT(dot(n, m), 0.999) << "s " << s;  // the limit of the normals next to the apex
  }
  const PatchAtlas atlas = layout_atlas(1, 256, 0);
  TessellateOptions o;
  o.rate = 5;
  o.atlas = &atlas;
  const PatchTessellation t = tessellate_patches(set, o, "lid");
  EXPECT_GT(t.report.collapsed_facets, 0u);
  EXPECT_EQ(t.report.degenerate_normals, 0u);
  size_t at_apex = 0;
  for (auto v : t.mesh.om.vertices()) at_apex += t.mesh.om.point(v) == p.cp[0][0];
  EXPECT_EQ(at_apex, 1u);
}

TEST(Bezier, SharedEdgesWeldAndTheBptFormatRoundTrips) {
  // Two patches sharing an edge (the second's first column is the first's last column, reversed in direction).
  const BezierPatch a = patch_from([](int i, int j) { return Vec3d(j, i, 0.1 * i * j); });
  const BezierPatch b = patch_from([&](int i, int j) { return j == 0 ? a.cp[i][3] : Vec3d(3 + j, i, 0.2 * i - 0.05 * j); });
  test::TempDir dir;
  write_bpt({a, b}, dir.file("two.bpt"));
  const std::vector<BezierPatch> back = read_bpt(dir.file("two.bpt"));
  ASSERT_EQ(back.size(), 2u);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(back[1].cp[i][j], b.cp[i][j]);
  const BezierPatches set(back);
  EXPECT_EQ(set.num_vertices(), 6u);
  EXPECT_EQ(set.num_edges(), 7u);
  const PatchAtlas atlas = layout_atlas(2, 256, 2);
  TessellateOptions o;
  o.rate = 4;
  o.atlas = &atlas;
  const PatchTessellation t = tessellate_patches(set, o, "two");
  EXPECT_EQ(t.mesh.om.n_vertices(), 2u * 25 - 5);
  test::write_text(dir.file("bad.bpt"), "1\n3 3\n0 0 0\n1 0 0\n");
  try {
    read_bpt(dir.file("bad.bpt"));
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.bpt"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("control point 2 of patch 0"), std::string::npos) << e.what();
  }
  test::write_text(dir.file("deg.bpt"), "1\n2 2\n");
  EXPECT_THROW(read_bpt(dir.file("deg.bpt")), MeshError);
}

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

TEST(PatchAtlasUdim, FacesSpreadOverTilesWithoutCrossingAnEdge) {
  for (int udim : {1, 3, 10}) {
    const size_t faces = 100;
    const PatchAtlas a = layout_atlas(faces, 1024, 4, udim);
    ASSERT_EQ(a.tiles.size(), faces);
    std::vector<int> per(11, 0);
    for (size_t f = 0; f < faces; ++f) {
      const AtlasTile& t = a.tiles[f];
      const int k = static_cast<int>(std::floor(t.u0));
      // Inside one UDIM tile, with the gutter's half (2 texels of 1024) from its edges.
      EXPECT_GE(t.u0 - k, 2.0 / 1024 - 1e-12) << udim << " " << f;
      EXPECT_LE(t.u1 - k, 1 - 2.0 / 1024 + 1e-12) << udim << " " << f;
      EXPECT_GE(t.v0, 2.0 / 1024 - 1e-12);
      EXPECT_LE(t.v1, 1 - 2.0 / 1024 + 1e-12);
      ASSERT_LT(k, udim);
      ++per[k];
      for (size_t g = 0; g < f; ++g) {  // no two faces' tiles overlap
        const AtlasTile& o = a.tiles[g];
        const bool apart = t.u1 <= o.u0 || o.u1 <= t.u0 || t.v1 <= o.v0 || o.v1 <= t.v0;
        EXPECT_TRUE(apart) << udim << ": faces " << f << " and " << g;
      }
    }
    const int per_tile = static_cast<int>((faces + udim - 1) / udim);
    for (int k = 0; k < udim; ++k) EXPECT_EQ(per[k], std::min<int>(per_tile, static_cast<int>(faces) - k * per_tile)) << udim << " tile " << k;
  }
  EXPECT_THROW(layout_atlas(10, 1024, 4, 11), UsageError);
}

}  // namespace
}  // namespace texmap
