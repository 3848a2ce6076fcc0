// RGBA maps are data: texmap reads the texels a PNG stores and writes the texels it holds, whatever the alpha. The
// reference PNG is written byte by byte here (stored deflate blocks, CRC and Adler checksums computed in the test),
// and what texmap writes is read back raw by oiiotool (skipped without it).
#include "mapping/texture/image.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace texmap {
namespace {

uint32_t crc32(const std::string& bytes) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

std::string be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// An 8-bit RGBA PNG of `w` x `h` pixels (rows top first), its image data in one stored (uncompressed) deflate block.
std::string rgba_png(int w, int h, const std::vector<uint8_t>& rgba) {
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw += '\0';  // filter: none
    for (int x = 0; x < w * 4; ++x) raw += static_cast<char>(rgba[static_cast<size_t>(y) * w * 4 + x]);
  }
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  const uint16_t len = static_cast<uint16_t>(raw.size()), nlen = static_cast<uint16_t>(~len);
  std::string z = "\x78\x01";
  z += '\x01';  // final block, stored
  z += {static_cast<char>(len & 0xFF), static_cast<char>(len >> 8), static_cast<char>(nlen & 0xFF), static_cast<char>(nlen >> 8)};
  z += raw + be32((b << 16) | a);
  const std::string ihdr = be32(static_cast<uint32_t>(w)) + be32(static_cast<uint32_t>(h)) + std::string("\x08\x06\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

TEST(ImageAlpha, AnRgbaPngReadsAsTheBytesItStores) {
  test::TempDir d;
  // Top row: half-transparent orange, opaque; bottom row: nearly transparent white, fully transparent grey.
  const std::vector<uint8_t> px = {200, 100, 50, 128, 10, 20, 30, 255, 255, 255, 255, 3, 90, 90, 90, 0};
  test::write_text(d.file("a.png"), rgba_png(2, 2, px));
  const Image img = read_image(d.file("a.png"));
  ASSERT_EQ(img.width, 2);
  ASSERT_EQ(img.height, 2);
  ASSERT_EQ(img.channels, 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      for (int c = 0; c < 4; ++c)  // texmap's row 0 is the bottom one
        EXPECT_NEAR(img.at(x, 1 - y, c), px[static_cast<size_t>((y * 2 + x) * 4 + c)] / 255.0, 1e-7) << x << "," << y << " channel " << c;
}

TEST(ImageAlpha, AnRgbaPngIsWrittenWithTheTexelsAsTheyAre) {
  test::TempDir d;
  Image img;
  img.width = 2, img.height = 1, img.channels = 4;
  img.texels = {0.25f, 0.5f, 0.75f, 0.5f, 1.0f, 0.2f, 0.0f, 0.0f};  // the second: colour under zero alpha
  for (bool bits16 : {false, true}) {
    const std::string path = d.file(bits16 ? "w16.png" : "w8.png");
    write_image(img, path, bits16);
    const Image back = read_image(path);
    const float q = bits16 ? 1.0f / 65535 : 1.0f / 255;
    for (size_t i = 0; i < img.texels.size(); ++i) EXPECT_NEAR(back.texels[i], img.texels[i], 0.5f * q + 1e-7f) << i << (bits16 ? " 16-bit" : " 8-bit");
  }
  // The stored values, read raw by OpenImageIO's own tool.
  const auto r = test::run("oiiotool", "--iconfig oiio:UnassociatedAlpha 1 --dumpdata " + d.file("w8.png"));
  if (r.exit_code != 0) GTEST_SKIP() << "oiiotool not available: " << r.err;
  EXPECT_NE(r.out.find("Pixel (0, 0): 64 128 191 128"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Pixel (1, 0): 255 51 0 0"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace texmap
