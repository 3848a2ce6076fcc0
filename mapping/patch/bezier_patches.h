// Bicubic Bezier patch sets (the Utah teapot's .bpt text format: the number of patches, then per patch a line
// "3 3" and 16 lines "x y z", row by row), evaluated directly in Bernstein form, as a PatchSet.
//
// Convention: control point cp[i][j] is row i, column j; P(s, t) = sum_ij B_i(t) B_j(s) cp[i][j], so s runs along a
// row and t across rows; the corners (0,0), (1,0), (1,1), (0,1) are cp[0][0], cp[0][3], cp[3][3], cp[3][0].
// Topology by welding: corners that are the same point are one vertex; two patch edges with the same four control
// points (in either direction) are one edge, so the tessellation shares their points and is watertight where the
// patches meet exactly. An edge whose four control points coincide is collapsed (a teapot's lid and bottom): its
// points are one vertex, and there the derivative along the edge (zero) is replaced by the limit of its direction
// (the mixed derivative, which Du approaches as t leaves the edge), so the normal is the limit normal.
#pragma once

#include "mapping/patch/patch_set.h"

#include <array>
#include <string>
#include <vector>

namespace texmap {

struct BezierPatch {
  std::array<std::array<Vec3d, 4>, 4> cp;  // [row][column]
};

// Throws MeshError naming the file and line for a malformed file.
std::vector<BezierPatch> read_bpt(const std::string& path);

// Writes patches in the same format (for samples and tests; atomic).
void write_bpt(const std::vector<BezierPatch>& patches, const std::string& path);

// The patch's point and derivatives at (s, t), without the collapsed-edge rule; second derivatives optional.
void evaluate_bezier(const BezierPatch& p, double s, double t, Vec3d& P, Vec3d& Ds, Vec3d& Dt, Vec3d* Dst = nullptr);

class BezierPatches final : public PatchSet {
 public:
  explicit BezierPatches(std::vector<BezierPatch> patches);
  PatchScheme scheme() const override { return PatchScheme::Catmark; }  // every face a unit quad
  size_t num_faces() const override { return patches_.size(); }
  size_t num_vertices() const override { return num_vertices_; }
  size_t num_edges() const override { return edge_collapsed_.size(); }
  int face_size(size_t) const override { return 4; }
  int face_vertex(size_t f, int k) const override { return vertex_[f][k]; }
  int face_edge(size_t f, int k) const override { return edge_[f][k]; }
  bool face_edge_reversed(size_t f, int k) const override { return reversed_[f][k]; }
  bool edge_collapsed(size_t e) const override { return edge_collapsed_[e]; }
  void evaluate(size_t f, const double st[2], LimitSample& out) const override;
  const std::vector<BezierPatch>& patches() const { return patches_; }
  size_t collapsed_edges() const;

 private:
  std::vector<BezierPatch> patches_;
  std::vector<double> scale_;  // per patch: size of its control net, for the degeneracy test
  std::vector<std::array<int, 4>> vertex_, edge_;
  std::vector<std::array<char, 4>> reversed_;
  std::vector<char> edge_collapsed_;
  size_t num_vertices_ = 0;
};

}  // namespace texmap
