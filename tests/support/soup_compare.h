// Two polygon soups (polygon_soup.h) held to each other array by array, as a fresh from_mesh leaves one: the same
// positions, faces, corners and carried attributes, and nothing set that only the mapping sets; and a soup's corners
// against a walk of its mesh's halfedge loops (the order the projection's direct UV writer relies on).
#pragma once

#include "mapping/refine/polygon_soup.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace texmap {

inline void expect_same_soup(const Polygons& a, const Polygons& b) {
  EXPECT_EQ(a.P, b.P);
  EXPECT_EQ(a.nv, b.nv);
  EXPECT_EQ(std::vector<uint32_t>(a.offs.begin(), a.offs.end()), std::vector<uint32_t>(b.offs.begin(), b.offs.end()));
  EXPECT_EQ(std::vector<int>(a.cv.begin(), a.cv.end()), std::vector<int>(b.cv.begin(), b.cv.end()));
  EXPECT_EQ(a.attr_cn, b.attr_cn);
  EXPECT_EQ(a.old_uv, b.old_uv);
  EXPECT_EQ(a.attr_vn, b.attr_vn);
  EXPECT_EQ(a.color, b.color);
  EXPECT_TRUE(a.N.empty() && a.CN.empty() && a.on_axis.empty() && a.origin.empty() && a.splits.empty());
}

// Face f's corners are its halfedge loop from halfedge_handle(f) in `next` order: corner k's vertex is the walk's
// halfedge's, and its UV (when the mesh has them) that halfedge's.
inline void expect_corners_walk_the_faces(const Mesh& m, const Polygons& g) {
  const PolyMesh& om = m.om;
  ASSERT_EQ(g.faces(), om.n_faces());
  uint32_t k = 0;
  for (size_t f = 0; f < om.n_faces(); ++f) {
    ASSERT_EQ(g.offs[f], k) << "face " << f;
    auto h = om.halfedge_handle(OpenMesh::FaceHandle(static_cast<int>(f)));
    const auto h0 = h;
    do {
      ASSERT_LT(k, g.cv.size());
      EXPECT_EQ(g.cv[k], om.to_vertex_handle(h).idx()) << "face " << f << " corner " << k;
      if (m.attrs.corner_uvs) {
        EXPECT_EQ(g.old_uv[k], om.texcoord2D(h)) << "face " << f << " corner " << k;
      }
      ++k;
      h = om.next_halfedge_handle(h);
    } while (h != h0);
  }
  EXPECT_EQ(g.offs[om.n_faces()], k);
  EXPECT_EQ(g.cv.size(), k);
}

}  // namespace texmap
