// Two polygon soups (polygon_soup.h) held to each other array by array, as a fresh from_mesh leaves one: the same
// positions, faces, corners, corner halfedges and carried attributes, and nothing set that only the mapping sets.
#pragma once

#include "mapping/refine/polygon_soup.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace texmap {

inline void expect_same_soup(const Polygons& a, const BulkVector<int>& ha, const Polygons& b, const BulkVector<int>& hb) {
  EXPECT_EQ(a.P, b.P);
  EXPECT_EQ(a.nv, b.nv);
  EXPECT_EQ(std::vector<uint32_t>(a.offs.begin(), a.offs.end()), std::vector<uint32_t>(b.offs.begin(), b.offs.end()));
  EXPECT_EQ(std::vector<int>(a.cv.begin(), a.cv.end()), std::vector<int>(b.cv.begin(), b.cv.end()));
  EXPECT_EQ(std::vector<int>(ha.begin(), ha.end()), std::vector<int>(hb.begin(), hb.end()));
  EXPECT_EQ(a.attr_cn, b.attr_cn);
  EXPECT_EQ(a.old_uv, b.old_uv);
  EXPECT_EQ(a.attr_vn, b.attr_vn);
  EXPECT_EQ(a.color, b.color);
  EXPECT_TRUE(a.N.empty() && a.CN.empty() && a.on_axis.empty() && a.origin.empty() && a.splits.empty());
}

}  // namespace texmap
