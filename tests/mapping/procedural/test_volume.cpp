// Volumes: slices read back exactly, multi-page files, trilinear exactness on a ramp, the 3-D pyramid's box averages,
// and solid colours from a volume.
#include "mapping/procedural/solid_texture.h"
#include "mesh/diagnostics.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace texmap {
namespace {

std::vector<Image> ramp_slices(int nx, int ny, int nz) {
  std::vector<Image> s(nz);
  for (int z = 0; z < nz; ++z) {
    s[z].width = nx, s[z].height = ny, s[z].channels = 1;
    s[z].texels.resize(static_cast<size_t>(nx) * ny);
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        s[z].at(x, y, 0) = static_cast<float>(0.1 * (x + 0.5) / nx + 0.3 * (y + 0.5) / ny + 0.5 * (z + 0.5) / nz);
  }
  return s;
}

TEST(Volume, TrilinearIsExactOnARampAndThePyramidAverages) {
  const Volume v(ramp_slices(8, 6, 5), "ramp");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0.11, 0.89);  // inside the outermost voxel centres
  for (int i = 0; i < 500; ++i) {
    const Vec3d w(U(rng), U(rng), U(rng));
    EXPECT_NEAR(v.sample(w), 0.1 * w[0] + 0.3 * w[1] + 0.5 * w[2], 1e-6);
  }
  const auto& L = v.levels();
  ASSERT_EQ(L[1].nx, 4);
  ASSERT_EQ(L[1].ny, 3);
  ASSERT_EQ(L[1].nz, 3);  // 5 -> 3: the last voxel averages one slice
  EXPECT_EQ(L.back().nx * L.back().ny * L.back().nz, 1);
  // Level 1 voxel (1, 2, 2): the x pair 2..3, y pair 4..5, z only slice 4.
  double s = 0;
  for (int x = 2; x <= 3; ++x)
    for (int y = 4; y <= 5; ++y) s += L[0].at(x, y, 4);
  EXPECT_NEAR(L[1].at(1, 2, 2), s / 4, 1e-6);
  // A footprint as wide as the volume reads the top level; for power-of-two sizes every level weighs its voxels
  // equally, so that is the mean.
  const Volume p2(ramp_slices(8, 8, 8), "ramp8");
  double mean = 0;
  for (float x : p2.levels()[0].v) mean += x;
  mean /= p2.levels()[0].v.size();
  EXPECT_NEAR(p2.sample(Vec3d(0.3, 0.6, 0.2), 10.0), mean, 1e-6);
}

TEST(Volume, ReadsNumberedSlicesAndMultiPageFiles) {
  test::TempDir d;
  const auto slices = ramp_slices(4, 4, 3);
  for (int z = 0; z < 3; ++z) write_image(slices[z], d.file("ct_" + std::to_string(100 + z).substr(1) + ".exr"));
  const Volume v = read_volume(d.file("ct_%02d.exr"));
  ASSERT_EQ(v.levels()[0].nz, 3);
  EXPECT_FLOAT_EQ(v.levels()[0].at(1, 2, 2), slices[2].at(1, 2, 0));
  EXPECT_THROW(read_volume(d.file("ct_%s.exr")), UsageError);
  EXPECT_THROW(read_volume(d.file("none_%02d.exr")), MeshError);
  // Multi-page TIFF made with OpenImageIO's own tool (from Debian's openimageio-tools, installed by setup.sh).
  const std::string cmd = "oiiotool " + d.file("ct_00.exr") + " " + d.file("ct_01.exr") + " " + d.file("ct_02.exr") +
                          " --siappendall -d float -o " + d.file("stack.tif") + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Volume t = read_volume(d.file("stack.tif"));
  ASSERT_EQ(t.levels()[0].nz, 3);
  EXPECT_FLOAT_EQ(t.levels()[0].at(3, 0, 1), slices[1].at(3, 0, 0));
}

TEST(Volume, SolidColoursFromAVolume) {
  SolidOptions so;
  so.volume = std::make_shared<const Volume>(ramp_slices(16, 16, 16), "ramp");
  Mesh g = shapes::grid(4, 4);  // z = 0 plane in [0,1]^2: texture w = (x, y, 0)
  for (auto v : g.om.vertices()) g.om.set_point(v, g.om.point(v) * 0.5 + Vec3d(0.25, 0.25, 0.5));
  bake_solid_color(g, SolidTexture(so));
  for (auto v : g.om.vertices()) {
    const Vec3d p = g.om.point(v);
    // Band-limited by the edge length (0.125 -> level 1 of 16^3, still a ramp): the ramp value at p.
    const double want = 0.1 * p[0] + 0.3 * p[1] + 0.5 * p[2];
    EXPECT_NEAR(g.om.color(v)[0], want * 255, 1.0);
  }
}

}  // namespace
}  // namespace texmap
