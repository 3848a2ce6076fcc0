// UDIM maps: lookups go to the tile of (u, v) at (u, v) inside it, no filter blends across a tile edge (checked
// against each tile read alone with clamped edges), missing tiles are errors naming the file or read as the value
// given, and the three naming schemes find their files.
#include "mapping/texture/image.h"
#include "mapping/texture/udim_texture.h"
#include "mesh/diagnostics.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace texmap {
namespace {

Image ramp(int w, int h, float lo, float hi) {
  Image img;
  img.width = w, img.height = h, img.channels = 1;
  img.texels.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y, 0) = lo + (hi - lo) * (x + 0.5f) / w;
  return img;
}

TEST(UdimTexture, LookupsStayInsideTheirTile) {
  // Tile 1001 ramps 0 -> 1 along u, tile 1002 is 5 -> 6, tile 1011 (one row up) is 10 -> 11.
  std::vector<std::pair<int, Image>> tiles = {{1002, ramp(32, 16, 5, 6)}, {1001, ramp(32, 16, 0, 1)}, {1011, ramp(32, 16, 10, 11)}};
  const Texture t(tiles, -1.0f);
  EXPECT_TRUE(t.tiled());
  EXPECT_EQ(t.tile_ids(), (std::vector<int>{1001, 1002, 1011}));
  // Each tile alone, clamped: the reference for every filter on both sides of the edges.
  const Texture a(ramp(32, 16, 0, 1), WrapMode{Wrap::Clamp, Wrap::Clamp}), b(ramp(32, 16, 5, 6), WrapMode{Wrap::Clamp, Wrap::Clamp}),
      c(ramp(32, 16, 10, 11), WrapMode{Wrap::Clamp, Wrap::Clamp});
  const Footprint wide{0.2, 0.05, -0.03, 0.25};  // far wider than a texel: would cross the edge without the tiles
  for (Filter f : {Filter::Nearest, Filter::Bilinear, Filter::Trilinear, Filter::SAT, Filter::EWA}) {
    for (double u : {0.001, 0.5, 0.999}) {
      float got = 0, want = 0;
      t.lookup(f, u, 0.5, wide, &got);
      a.lookup(f, u, 0.5, wide, &want);
      EXPECT_EQ(got, want) << to_string(f) << " u " << u;
      EXPECT_LE(got, 1.0f);  // never pulled toward tile 1002's 5..6
      t.lookup(f, 1.0 + u, 0.5, wide, &got);
      b.lookup(f, u, 0.5, wide, &want);
      EXPECT_EQ(got, want) << to_string(f) << " u " << 1 + u;
      EXPECT_GE(got, 5.0f);
      t.lookup(f, u, 1.0 + 0.999, wide, &got);
      c.lookup(f, u, 0.999, wide, &want);
      EXPECT_EQ(got, want) << to_string(f) << " v 1.999";
    }
    // A tile with no image, and UVs outside every tile, read the missing value.
    float got = 0;
    t.lookup(f, 2.5, 0.5, wide, &got);
    EXPECT_EQ(got, -1.0f);
    t.lookup(f, -0.5, 0.5, wide, &got);
    EXPECT_EQ(got, -1.0f);
    t.lookup(f, 10.5, 0.5, wide, &got);
    EXPECT_EQ(got, -1.0f);
  }
}

TEST(UdimTexture, TilesOfDifferentChannelCountsAreRefused) {
  Image rgb = ramp(4, 4, 0, 1);
  rgb.channels = 3;
  rgb.texels.resize(4 * 4 * 3);
  std::vector<std::pair<int, Image>> tiles = {{1001, ramp(4, 4, 0, 1)}, {1002, rgb}};
  EXPECT_THROW(Texture(tiles, 0.0f), UsageError);
}

TEST(UdimTexture, PatternsFindTheirFilesAndNameAMissingOne) {
  test::TempDir d;
  write_image(ramp(8, 8, 0, 1), d.file("a.1001.exr"));
  write_image(ramp(8, 8, 2, 3), d.file("a.1012.exr"));
  write_image(ramp(8, 8, 0, 1), d.file("b_u1_v1.exr"));
  write_image(ramp(8, 8, 0, 1), d.file("b_u3_v2.exr"));
  write_image(ramp(8, 8, 0, 1), d.file("b_u11_v1.exr"));  // no 11th column: not a tile
  write_image(ramp(8, 8, 0, 1), d.file("c_0_0.exr"));
  write_image(ramp(8, 8, 0, 1), d.file("c_2_1.exr"));
  auto ids = [](const std::vector<std::pair<int, std::string>>& f) {
    std::vector<int> v;
    for (const auto& x : f) v.push_back(x.first);
    return v;
  };
  EXPECT_EQ(ids(udim_tile_files(d.file("a.<UDIM>.exr"))), (std::vector<int>{1001, 1012}));
  EXPECT_EQ(ids(udim_tile_files(d.file("b_<UVTILE>.exr"))), (std::vector<int>{1001, 1013}));  // u3_v2: column 2, row 1
  EXPECT_EQ(ids(udim_tile_files(d.file("c_<u>_<v>.exr"))), (std::vector<int>{1001, 1013}));
  const Texture t = read_texture(d.file("a.<UDIM>.exr"), WrapMode{}, {1001, 1012});
  float v = 0;
  t.lookup(Filter::Bilinear, 1.5, 1.5, Footprint{}, &v);  // tile 1012 at its centre: 2.5
  EXPECT_NEAR(v, 2.5f, 1e-6);
  try {
    read_texture(d.file("a.<UDIM>.exr"), WrapMode{}, {1001, 1002});
    ADD_FAILURE() << "a missing tile was accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("a.1002.exr"), std::string::npos) << e.what();
  }
  const Texture m = read_texture(d.file("a.<UDIM>.exr"), WrapMode{}, {1001, 1002}, 0.5f);
  m.lookup(Filter::EWA, 1.5, 0.5, Footprint{0.1, 0, 0, 0.1}, &v);
  EXPECT_EQ(v, 0.5f);
  EXPECT_THROW(read_texture(d.file("none.<UDIM>.exr"), WrapMode{}), MeshError);
}

}  // namespace
}  // namespace texmap
