// Texture lookup: filters against closed forms (constant, linear ramp), summed areas against brute force, the
// mip pyramid against its definition, wrap modes, tiny maps, and loading through OpenImageIO.
#include "mapping/texture/texture.h"
#include "mesh/diagnostics.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace texmap {
namespace {

Image make_image(int w, int h, int ch, const std::function<float(int, int, int)>& f) {
  Image img;
  img.width = w, img.height = h, img.channels = ch;
  img.texels.resize(static_cast<size_t>(w) * h * ch);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < ch; ++c) img.at(x, y, c) = f(x, y, c);
  return img;
}

const Filter kFilters[] = {Filter::Nearest, Filter::Bilinear, Filter::Trilinear, Filter::SAT, Filter::EWA};
const Wrap kWraps[] = {Wrap::Periodic, Wrap::Clamp, Wrap::Mirror, Wrap::Black};

std::vector<Footprint> footprints() {
  return {{0, 0, 0, 0},           {0.001, 0, 0, 0.001}, {0.05, 0, 0, 0.05},   {0.3, 0.1, -0.02, 0.04},
          {0.5, 0.5, -0.5, 0.5}, {2.0, 0, 0, 3.0},     {0.01, 0.2, 0.003, 0}};
}

TEST(Texture, ConstantMapGivesTheConstant) {
  const Texture t0(make_image(37, 21, 2, [](int, int, int c) { return c ? -2.5f : 0.75f; }));
  for (Wrap w : kWraps) {
    Texture t(t0.image(), {w, w});
    for (Filter f : kFilters)
      for (const Footprint& fp : footprints())
        for (double u : {0.0, 0.3, 0.999, -0.5, 7.25})
          for (double v : {0.0, 0.5, 1.0, 3.3}) {
            // Black reads zero past the edges: only footprints well inside the map are constant there.
            const double reach = std::abs(fp.dudx) + std::abs(fp.dudy) + std::abs(fp.dvdx) + std::abs(fp.dvdy) + 0.1;
            if (w == Wrap::Black && (u - reach < 0 || u + reach > 1 || v - reach < 0 || v + reach > 1)) continue;
            float out[2];
            t.lookup(f, u, v, fp, out);
            ASSERT_NEAR(out[0], 0.75f, 2e-6) << to_string(f) << " " << to_string(w) << " u " << u << " v " << v;
            ASSERT_NEAR(out[1], -2.5f, 5e-6) << to_string(f) << " " << to_string(w);
          }
  }
}

TEST(Texture, LinearRampExactForSymmetricFootprints) {
  // f = a + b x + c y at texel centres: every symmetric filter reproduces it at the footprint's centre.
  const int W = 256, H = 128;
  const Texture t(make_image(W, H, 1, [](int x, int y, int) { return 0.25f + 0.01f * (x + 0.5f) - 0.02f * (y + 0.5f); }));
  auto exact = [&](double u, double v) { return 0.25 + 0.01 * u * W - 0.02 * v * H; };
  // EWA sums Gaussian weights over the texels inside its ellipse; those texels are not placed symmetrically about
  // an arbitrary centre, so on a ramp it errs by the weights' centroid offset (a fraction of a texel of its level):
  // checked to a tenth of the footprint's width in texels times the slope.
  for (Filter f : {Filter::Bilinear, Filter::Trilinear, Filter::SAT, Filter::EWA})
    for (const Footprint& fp : {Footprint{0, 0, 0, 0}, Footprint{4.0 / W, 0, 0, 4.0 / H}, Footprint{16.0 / W, 0, 0, 16.0 / H},
                                Footprint{8.0 / W, 2.0 / H, -1.0 / W, 3.0 / H}})
      for (double u : {0.3, 0.5, 0.61})
        for (double v : {0.35, 0.5, 0.6}) {
          float out;
          t.lookup(f, u, v, fp, &out);
          const double width = std::max(1.0, (std::abs(fp.dudx) + std::abs(fp.dudy)) * W);
          const double tol = f == Filter::EWA ? 0.1 * width * 0.02 : 2e-5;
          EXPECT_NEAR(out, exact(u, v), tol) << to_string(f) << " u " << u << " v " << v;
        }
}

TEST(Texture, SummedAreaRectanglesEqualBruteForceExactly) {
  std::mt19937 rng(9);
  const Image img = make_image(13, 7, 1, [&](int, int, int) { return static_cast<float>(rng() % 100); });
  const SummedAreaTable sat(img);
  std::uniform_int_distribution<long> R(-30, 40);
  for (Wrap w : kWraps)
    for (int trial = 0; trial < 300; ++trial) {
      long x0 = R(rng), x1 = R(rng), y0 = R(rng), y1 = R(rng);
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      double brute = 0;
      for (long y = y0; y < y1; ++y)
        for (long x = x0; x < x1; ++x) {
          const long xi = wrap_index(x, 13, w), yi = wrap_index(y, 7, w);
          if (xi >= 0 && yi >= 0) brute += img.at(static_cast<int>(xi), static_cast<int>(yi), 0);
        }
      double got;
      sat.rect_sum(x0, x1, y0, y1, {w, w}, &got);
      ASSERT_EQ(got, brute) << to_string(w) << " [" << x0 << "," << x1 << ")x[" << y0 << "," << y1 << ")";
    }
}

TEST(Texture, BoxIntegralOfBilinearMatchesDenseIntegration) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> U(0, 1);
  const Image img = make_image(9, 6, 1, [&](int, int, int) { return U(rng); });
  for (Wrap w : {Wrap::Periodic, Wrap::Clamp, Wrap::Mirror}) {
    const Texture t(img, {w, w});
    std::uniform_real_distribution<double> P(-0.7, 1.6);
    for (int trial = 0; trial < 20; ++trial) {
      double u0 = P(rng), u1 = P(rng), v0 = P(rng), v1 = P(rng);
      if (u0 > u1) std::swap(u0, u1);
      if (v0 > v1) std::swap(v0, v1);
      if (u1 - u0 < 0.05 || v1 - v0 < 0.05) continue;
      // Midpoint rule on a fine grid of the bilinear reconstruction (error O(h^2) on each smooth piece).
      const int n = 600;
      double acc = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          float s;
          t.bilinear(0, u0 + (i + 0.5) * (u1 - u0) / n, v0 + (j + 0.5) * (v1 - v0) / n, &s);
          acc += s;
        }
      float got;
      t.box_average(u0, u1, v0, v1, &got);
      EXPECT_NEAR(got, acc / (n * n), 2e-4) << to_string(w);
    }
  }
}

TEST(Texture, MipLevelsAverageTwoByTwoBlocks) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> U(-1, 1);
  const Texture t(make_image(13, 6, 1, [&](int, int, int) { return U(rng); }));
  const auto& L = t.pyramid();
  // 13x6 -> 7x3 -> 4x2 -> 2x1 -> 1x1
  ASSERT_EQ(L.size(), 5u);
  EXPECT_EQ(L[1].width, 7);
  EXPECT_EQ(L[1].height, 3);
  EXPECT_EQ(L.back().width, 1);
  EXPECT_EQ(L.back().height, 1);
  for (size_t k = 1; k < L.size(); ++k)
    for (int y = 0; y < L[k].height; ++y)
      for (int x = 0; x < L[k].width; ++x) {
        double s = 0;
        int n = 0;
        for (int yy = 2 * y; yy <= std::min(2 * y + 1, L[k - 1].height - 1); ++yy)
          for (int xx = 2 * x; xx <= std::min(2 * x + 1, L[k - 1].width - 1); ++xx) s += L[k - 1].at(xx, yy, 0), ++n;
        ASSERT_NEAR(L[k].at(x, y, 0), s / n, 1e-6);
      }
}

TEST(Texture, WrapModesAtAndPastTheEdges) {
  // 4 texels in u with values 0 1 2 3 (one row). Nearest at u = k + 0.6 (texel 2 of the period) etc.
  const Image img = make_image(4, 1, 1, [](int x, int, int) { return static_cast<float>(x); });
  auto at = [&](Wrap w, double u) {
    Texture t(img, {w, Wrap::Clamp});
    float o;
    t.nearest(u, 0.5, &o);
    return o;
  };
  EXPECT_EQ(at(Wrap::Periodic, 0.0), 0);
  EXPECT_EQ(at(Wrap::Periodic, 1.0), 0);    // u = 1 is the start of the next period
  EXPECT_EQ(at(Wrap::Periodic, -0.5), 2);   // texel -2 -> 2
  EXPECT_EQ(at(Wrap::Periodic, 7.25), 1);   // texel 29 -> 1
  EXPECT_EQ(at(Wrap::Clamp, 1.0), 3);
  EXPECT_EQ(at(Wrap::Clamp, -0.5), 0);
  EXPECT_EQ(at(Wrap::Clamp, 7.25), 3);
  EXPECT_EQ(at(Wrap::Mirror, 1.0), 3);      // texel 4 -> 3 (0 1 2 3 3 2 1 0)
  EXPECT_EQ(at(Wrap::Mirror, -0.5), 1);     // texel -2 -> 1
  EXPECT_EQ(at(Wrap::Mirror, 7.25), 2);     // texel 29 = 3 * 8 + 5 -> 2
  EXPECT_EQ(at(Wrap::Black, 1.0), 0);
  EXPECT_EQ(at(Wrap::Black, -0.5), 0);
  EXPECT_EQ(at(Wrap::Black, 0.8), 3);
  // v likewise on a column.
  const Image col = make_image(1, 4, 1, [](int, int y, int) { return static_cast<float>(y); });
  Texture tv(col, {Wrap::Clamp, Wrap::Mirror});
  float o;
  tv.nearest(0.5, 7.25, &o);
  EXPECT_EQ(o, 2);
  // Bilinear across the periodic seam: u = 0 is halfway between texel 3 (at 7/8 - 1) and texel 0 (at 1/8).
  Texture tp(img, {Wrap::Periodic, Wrap::Clamp});
  tp.bilinear(0, 0.0, 0.5, &o);
  EXPECT_NEAR(o, 1.5, 1e-6);
}

TEST(Texture, TinyMapsAndWholeMapFootprints) {
  const Texture one(make_image(1, 1, 1, [](int, int, int) { return 0.4f; }), {Wrap::Periodic, Wrap::Periodic});
  for (Filter f : kFilters) {
    float o;
    one.lookup(f, 0.3, -2.0, {1, 0, 0, 1}, &o);
    EXPECT_NEAR(o, 0.4f, 1e-7) << to_string(f);
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> U(0, 1);
  const Image img = make_image(16, 8, 1, [&](int, int, int) { return U(rng); });
  double mean = 0;
  for (float x : img.texels) mean += x;
  mean /= img.texels.size();
  const Texture t(img, {Wrap::Periodic, Wrap::Periodic});
  float o;
  // A footprint the size of the whole map gives the map's mean (periodic: the bilinear reconstruction over one
  // period integrates to the texel mean exactly).
  t.sat_box(0.37, 0.81, {1, 0, 0, 1}, &o);
  EXPECT_NEAR(o, mean, 1e-6);
  t.trilinear(0.37, 0.81, {1, 0, 0, 1}, &o);
  EXPECT_NEAR(o, mean, 1e-6);  // the 1 x 1 top level
  const Texture row(make_image(5, 1, 1, [](int x, int, int) { return static_cast<float>(x); }), {Wrap::Periodic, Wrap::Clamp});
  for (Filter f : kFilters) {
    row.lookup(f, 0.5, 0.5, {0.01, 0, 0, 0.01}, &o);
    EXPECT_NEAR(o, 2.0, 1e-5) << to_string(f);  // texel 2's centre, a footprint of 1/20 texel: its value
  }
}

TEST(Texture, ReadsThroughOpenImageIOWithVUpAndRejectsNaN) {
  test::TempDir d;
  // 2 x 2, rows given bottom (v = 0) first.
  Image img = make_image(2, 2, 3, [](int x, int y, int c) { return static_cast<float>(10 * y + x + 0.1 * c); });
  write_image(img, d.file("a.exr"));
  const Image back = read_image(d.file("a.exr"));
  ASSERT_EQ(back.width, 2);
  ASSERT_EQ(back.channels, 3);
  for (size_t i = 0; i < img.texels.size(); ++i) EXPECT_FLOAT_EQ(back.texels[i], img.texels[i]);
  write_image(img, d.file("a.png"));  // 8 bit: values clamp to [0, 1]
  const Image p = read_image(d.file("a.png"));
  EXPECT_FLOAT_EQ(p.at(0, 0, 0), 0.0f);       // bottom-left stays bottom-left
  EXPECT_FLOAT_EQ(p.at(1, 0, 0), 1.0f);
  img.at(1, 0, 2) = NAN;
  write_image(img, d.file("nan.exr"));
  try {
    read_image(d.file("nan.exr"));
    FAIL() << "NaN accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x 1, y 1 from the top, channel 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_image(d.file("missing.png")), MeshError);
}

}  // namespace
}  // namespace texmap
