// texmap preview and --preview end to end: the PNGs exist with the requested size; errors leave nothing behind.
#include "mapping/texture/image.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliPreview, WritesPicturesOfTheRequestedSize) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "preview " + kData + "/cube.obj -o " + d.file("c.png") + " --size 120x80 --uv-layout " + d.file("uv.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image a = read_image(d.file("c.png"));
  EXPECT_EQ(a.width, 120);
  EXPECT_EQ(a.height, 80);
  const Image b = read_image(d.file("uv.png"));
  EXPECT_EQ(b.height, 512);
  r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("s.obj") + " --onto cylinder --preview " + d.file("s.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_image(d.file("s.png")).width, 800);
}

TEST(CliPreview, ErrorsLeaveNoFile) {
  test::TempDir d;
  // No UVs in the sphere: the layout is refused (exit 1) and no PNG is left.
  auto r = test::run(TEXMAP_BINARY, "preview " + kData + "/sphere.obj -o " + d.file("s.png") + " --uv-layout " + d.file("uv.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no UVs"), std::string::npos);
  EXPECT_FALSE(test::file_exists(d.file("uv.png")));
  r = test::run(TEXMAP_BINARY, "preview " + kData + "/cube.obj -o " + d.file("x.png") + " --size 10");
  EXPECT_EQ(r.exit_code, 2);
  r = test::run(TEXMAP_BINARY, "preview " + kData + "/cube.obj -o " + d.file("x.png") + " --texture " + d.file("none.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(test::file_exists(d.file("x.png")));
}

}  // namespace
}  // namespace texmap
