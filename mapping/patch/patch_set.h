// A set of parametric patches with shared topology: what `texmap patch` tessellates and maps (s -> u, t -> v).
//
// Two kinds implement it: the limit surface of a subdivision cage (OpenSubdiv Bfr, subdiv_patches.h) and bicubic
// Bezier patch sets read from .bpt files (bezier_patches.h). Each face has a parametric domain of one of the three
// kinds Bfr defines: a unit quad, a unit triangle (Loop), or an n-gon split into quad sub-faces (Catmull-Clark and
// bilinear n-gons); its vertices and edges are shared with its neighbours by index, so that a tessellation can
// share the points of a common edge and be watertight.
#pragma once

#include "mesh/mesh.h"

#include <cstddef>
#include <vector>

namespace texmap {

enum class PatchScheme { Catmark, Loop, Bilinear };
const char* to_string(PatchScheme s);

// Position and first derivatives of a patch at parametric (s, t) of its face's domain.
struct LimitSample {
  Vec3d P{0, 0, 0}, Du{0, 0, 0}, Dv{0, 0, 0};
  // The unit normal Du x Dv / |Du x Dv| (the patch's own orientation); zero if the derivatives are degenerate.
  Vec3d unit_normal() const;
};

class PatchSet {
 public:
  virtual ~PatchSet() = default;
  virtual PatchScheme scheme() const = 0;  // fixes each face's domain kind with its size (see Bfr::Parameterization)
  virtual size_t num_faces() const = 0;
  virtual size_t num_vertices() const = 0;
  virtual size_t num_edges() const = 0;
  virtual int face_size(size_t f) const = 0;
  // Corner k of face f and edge k (from corner k to corner k+1): shared indices.
  virtual int face_vertex(size_t f, int k) const = 0;
  virtual int face_edge(size_t f, int k) const = 0;
  // True when edge k of face f runs from the edge's second vertex to its first (the edge's points are stored from
  // its first vertex).
  virtual bool face_edge_reversed(size_t f, int k) const = 0;
  // A collapsed edge (both ends the same point, as at the top of a teapot's lid): its points are all one vertex.
  virtual bool edge_collapsed(size_t e) const { return false; }
  // False for a face that has no surface (a subdivision hole, or a boundary face with boundary interpolation
  // none): it is part of the topology and is neither evaluated nor tessellated.
  virtual bool face_has_surface(size_t f) const { return true; }
  // Thread-safe evaluation at domain coordinates st of face f.
  virtual void evaluate(size_t f, const double st[2], LimitSample& out) const = 0;
  // The face's face-varying UV at st, when the set carries one (subdivision cages with --uv face-varying).
  virtual bool has_face_varying_uv() const { return false; }
  // With d_ds, d_dt: the UV's derivatives with respect to s and t.
  virtual Vec2d face_varying_uv(size_t f, const double st[2], Vec2d* d_ds = nullptr, Vec2d* d_dt = nullptr) const {
    return Vec2d(0, 0);
  }
};

// Domain coordinates of corner k of a face (Bfr's parameterization).
void domain_corner(PatchScheme scheme, int face_size, int k, double st[2]);

}  // namespace texmap
