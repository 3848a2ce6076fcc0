// The limit surface of a subdivision cage as a PatchSet: OpenSubdiv's Far::TopologyRefiner for the topology and
// Bfr::Surface per face for exact evaluation (regular faces are single B-spline patches; faces at extraordinary
// vertices, creases and boundaries are Bfr's irregular patches). Face-varying UVs through Bfr's face-varying
// surfaces. OpenSubdiv types stay in the .cpp.
#pragma once

#include "mapping/patch/patch_set.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace texmap {

struct SubdivOptions {
  enum class Scheme { Auto, Catmark, Loop, Bilinear };
  enum class Boundary { EdgeOnly, EdgeAndCorner, None };  // OpenSubdiv's VTX_BOUNDARY_EDGE_ONLY / _EDGE_AND_CORNER / _NONE
  enum class Creasing { Uniform, Chaikin };               // Sdc::Options::CREASE_UNIFORM / CREASE_CHAIKIN
  enum class Triangles { Catmark, Smooth };               // Sdc::Options::TRI_SUB_CATMARK / TRI_SUB_SMOOTH
  // OpenSubdiv's FVAR_LINEAR_NONE, _CORNERS_ONLY, _CORNERS_PLUS1, _CORNERS_PLUS2, _BOUNDARIES, _ALL
  enum class FVarLinear { None, CornersOnly, CornersPlus1, CornersPlus2, Boundaries, All };
  Scheme scheme = Scheme::Auto;  // Auto: Loop when every face is a triangle, else Catmull-Clark
  Boundary boundary = Boundary::EdgeAndCorner;
  FVarLinear fvar = FVarLinear::CornersPlus1;
  Creasing creasing = Creasing::Uniform;
  Triangles triangles = Triangles::Catmark;
  // Semi-sharp creases (vertex pairs of cage edges) and corners, sharpness 0..10 (10 = infinitely sharp).
  std::vector<std::pair<int, int>> crease_edges;
  std::vector<double> crease_sharpness;
  std::vector<int> corner_vertices;
  std::vector<double> corner_sharpness;
  // Faces that are holes (t hole): part of the topology (their neighbours' limit is unchanged) with no surface.
  std::vector<int> hole_faces;
  // Bfr's approximation of irregular faces (OpenSubdiv's defaults 2 and 6): the refinement level around smooth
  // irregular features (extraordinary vertices, smooth boundary corners) and around sharp ones, below which a
  // Gregory patch stands in for the exact limit. Higher is closer to the limit and slower to set up.
  int approx_level_smooth = 2;
  int approx_level_sharp = 6;
};

SubdivOptions::Scheme parse_scheme(const std::string& s);           // catmark|loop|bilinear|auto
SubdivOptions::Boundary parse_boundary(const std::string& s);       // edge-only|edge-and-corner|none
SubdivOptions::FVarLinear parse_fvar_linear(const std::string& s);  // none|corners-only|corners-plus1|...|all
const char* to_string(SubdivOptions::Boundary b);
const char* to_string(SubdivOptions::FVarLinear f);

class SubdivPatches final : public PatchSet {
 public:
  // Throws MeshError (naming the cage's file and face) when OpenSubdiv rejects the topology, and when
  // `face_varying_uv` is asked of a cage without UVs.
  SubdivPatches(const Mesh& cage, const SubdivOptions& opt, bool face_varying_uv);
  ~SubdivPatches() override;

  PatchScheme scheme() const override;
  size_t num_faces() const override;
  size_t num_vertices() const override;
  size_t num_edges() const override;
  int face_size(size_t f) const override;
  int face_vertex(size_t f, int k) const override;
  int face_edge(size_t f, int k) const override;
  bool face_edge_reversed(size_t f, int k) const override;
  void evaluate(size_t f, const double st[2], LimitSample& out) const override;
  bool has_face_varying_uv() const override;
  Vec2d face_varying_uv(size_t f, const double st[2], Vec2d* d_ds = nullptr, Vec2d* d_dt = nullptr) const override;

  size_t irregular_faces() const;  // faces with a surface that is not a single regular patch
  // Faces without a limit surface: holes, and with --boundary none the faces on the boundary.
  bool face_has_surface(size_t f) const override;
  size_t faces_without_surface() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace texmap
