// texmap lookup end to end: orientation (v = 0 at the bottom), filters, wrap, errors.
#include "mapping/texture/image.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texmap {
namespace {

TEST(CliLookup, BottomRowIsVZeroAndFiltersAgreeOnConstantRegions) {
  test::TempDir d;
  Image img;
  img.width = 2, img.height = 2, img.channels = 1;
  img.texels = {0.25f, 0.5f, 0.75f, 1.0f};  // row 0 (bottom): 0.25 0.5; row 1 (top): 0.75 1
  write_image(img, d.file("m.exr"));
  auto r = test::run(TEXMAP_BINARY, "lookup " + d.file("m.exr") + " --uv 0.25,0.25 --uv 0.75,0.75 --filter nearest --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FLOAT_EQ(j["lookups"][0]["value"][0].get<float>(), 0.25f);
  EXPECT_FLOAT_EQ(j["lookups"][1]["value"][0].get<float>(), 1.0f);
  // Bilinear at the centre: the mean of the four texels. Periodic wrap at u = 0, v = 0.25: between texels 1 and 0.
  r = test::run(TEXMAP_BINARY, "lookup " + d.file("m.exr") + " --uv 0.5,0.5 --filter bilinear");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0.5 0.5 0.625\n");
  r = test::run(TEXMAP_BINARY, "lookup " + d.file("m.exr") + " --uv 0,0.25 --filter bilinear --wrap periodic,clamp");
  EXPECT_EQ(r.out, "0 0.25 0.375\n");
  // A whole-map box: the mean.
  r = test::run(TEXMAP_BINARY, "lookup " + d.file("m.exr") + " --uv 0.5,0.5 --filter sat --footprint 1,0,0,1 --wrap periodic");
  EXPECT_EQ(r.out, "0.5 0.5 0.625\n");
}

TEST(CliLookup, Errors) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "lookup " + d.file("missing.png") + " --uv 0.5,0.5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.png"), std::string::npos);
  Image img;
  img.width = 1, img.height = 1, img.channels = 1;
  img.texels = {NAN};
  write_image(img, d.file("nan.exr"));
  r = test::run(TEXMAP_BINARY, "lookup " + d.file("nan.exr") + " --uv 0.5,0.5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("NaN"), std::string::npos);
  img.texels = {0.5f};
  write_image(img, d.file("ok.exr"));
  EXPECT_EQ(test::run(TEXMAP_BINARY, "lookup " + d.file("ok.exr") + " --uv 0.5").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "lookup " + d.file("ok.exr") + " --uv 0.5,0.5 --filter box").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "lookup " + d.file("ok.exr") + " --uv 0.5,0.5 --wrap repeat").exit_code, 2);
  EXPECT_EQ(test::run(TEXMAP_BINARY, "lookup " + d.file("ok.exr") + " --uv 0.5,0.5 --channel 3").exit_code, 2);
}

}  // namespace
}  // namespace texmap
