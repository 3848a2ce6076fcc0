// Hostile files (each built here from its description in issue 14, a few bytes each): every one is a clear error
// naming the file (exit 1), or a correct read, within 2 s and 256 MB; never a crash, a hang or an allocation out of
// proportion to the file.
#include "mapping/texture/image.h"
#include "tests/support/test_util.h"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sys/stat.h>

namespace texmap {
namespace {

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Exit 1, the file named on stderr, `expect` in the message, under 2 s and 256 MB.
void expect_refused(const std::string& args, const std::string& file, const std::string& expect) {
  const test::MeasuredRun r = test::run_measured(TEXMAP_BINARY, args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
  EXPECT_LT(r.seconds, 2.0) << args;
  EXPECT_LT(r.peak_kb, 256 * 1024) << args;
  EXPECT_LT(r.err.size(), 1000u) << "a message echoes too much of the file";
}

const char* kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(Hostile, Ply) {
  test::TempDir d;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  // Two vertex elements: the second one's normals (or colours) would be indexed by the first one's vertices.
  write_bytes(d.file("two_n.ply"), head + "element vertex 3\nproperty float nx\nproperty float ny\nproperty float nz\n"
                                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                   "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 1\n0 0 1\n3 0 1 2\n");
  expect_refused("info " + d.file("two_n.ply"), d.file("two_n.ply"), "element 'vertex' twice");
  write_bytes(d.file("two_c.ply"), head + "element vertex 1\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                                   "end_header\n0 0 0\n1 0 0\n0 1 0\n9 9 9\n");
  expect_refused("info " + d.file("two_c.ply"), d.file("two_c.ply"), "element 'vertex' twice");
  // An element with no properties and a count of 4e9 (hung), a vertex count of 1e8 from 72 bytes (6 GB).
  write_bytes(d.file("noprop.ply"), head + "element junk 4000000000\nend_header\n0 0 0\n1 0 0\n0 1 0\n");
  const test::MeasuredRun r = test::run_measured(TEXMAP_BINARY, "info " + d.file("noprop.ply") + " --json -");
  EXPECT_EQ(r.exit_code, 0) << r.err;  // the junk element holds no data: the three vertices are read
  EXPECT_LT(r.seconds, 2.0);
  EXPECT_NE(r.out.find("\"vertices\": 3,"), std::string::npos) << r.out.substr(0, 300);
  const std::string big = "ply\nformat ascii 1.0\nelement vertex 100000000\nend_header\n";
  write_bytes(d.file("big.ply"), big);
  expect_refused("info " + d.file("big.ply"), d.file("big.ply"), "no properties");
  write_bytes(d.file("big3.ply"), "ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\n"
                                  "property float z\nend_header\n0 0 0\n");
  expect_refused("info " + d.file("big3.ply"), d.file("big3.ply"), "more than the");
  // A float vertex index of NaN (was cast to an integer: undefined behaviour), and one of 1e300.
  write_bytes(d.file("nan.ply"), head + "element face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 nan\n");
  expect_refused("info " + d.file("nan.ply"), d.file("nan.ply"), "is not a vertex number");
  write_bytes(d.file("huge.ply"), head + "element face 1\nproperty list uchar double vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1e300\n");
  expect_refused("info " + d.file("huge.ply"), d.file("huge.ply"), "is not a vertex number");
}

TEST(Hostile, Obj) {
  test::TempDir d;
  write_bytes(d.file("min.obj"), std::string(kTri) + "f 1 2 -9223372036854775808\n");
  expect_refused("info " + d.file("min.obj"), d.file("min.obj"), "out of range");
  write_bytes(d.file("crease.obj"), std::string(kTri) + "t crease 1000000000/1/0 1 2 3\n");  // 8 GB from 56 bytes
  expect_refused("info " + d.file("crease.obj"), d.file("crease.obj"), "more arguments than the line holds");
  write_bytes(d.file("tagidx.obj"), std::string(kTri) + "t corner 1/1/0 10000000000 1\n");
  expect_refused("info " + d.file("tagidx.obj"), d.file("tagidx.obj"), "integers 0 .. 2147483647");
  write_bytes(d.file("digits.obj"), std::string(kTri) + "t crease " + std::string(400, '9') + "/1/0 1 2 3\n");
  expect_refused("info " + d.file("digits.obj"), d.file("digits.obj"), "tag 'crease'");
  // A line of a megabyte is not echoed whole.
  write_bytes(d.file("long.obj"), std::string(kTri) + std::string(1 << 20, 'x') + "\n");
  const test::MeasuredRun r = test::run_measured(TEXMAP_BINARY, "info " + d.file("long.obj"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("unknown statement"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 1000u);
}

TEST(Hostile, FaceWithAMillionCorners) {
  // A polygon of 10^6 corners with one vertex repeated in the middle: the repeated-vertex check is sorted, not
  // quadratic (it hung before).
  test::TempDir d;
  const int n = 1000000;
  std::string s;
  s.reserve(40u * n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    s += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
  }
  s += "f";
  for (int i = 1; i <= n; ++i) s += " " + std::to_string(i == n / 2 ? 7 : i);
  s += "\n";
  write_bytes(d.file("ngon.obj"), s);
  expect_refused("info " + d.file("ngon.obj"), d.file("ngon.obj"), "vertex 7 appears twice");
}

TEST(Hostile, BptOffStl) {
  test::TempDir d;
  write_bytes(d.file("big.bpt"), "10000000\n3 3\n");  // 3.8 GB from 13 bytes before
  expect_refused("patch " + d.file("big.bpt") + " -o " + d.file("o.obj"), d.file("big.bpt"), "more than the");
  write_bytes(d.file("big.off"), "OFF\n9223372036854775807 6148914691236517205 0\n0 0 0\n");  // the size check overflowed
  expect_refused("info " + d.file("big.off"), d.file("big.off"), "more than the file holds");
  write_bytes(d.file("big2.off"), "OFF\n3 3074457345618258603 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("info " + d.file("big2.off"), d.file("big2.off"), "more than the file holds");
  // STL facets are triangles: 4 vertices are read with a warning, 2 are an error.
  const std::string quad = "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid q\n";
  write_bytes(d.file("quad.stl"), quad);
  const test::MeasuredRun r = test::run_measured(TEXMAP_BINARY, "info " + d.file("quad.stl") + " --json -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("more than 3 vertices"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"4\": 1"), std::string::npos) << r.out;
  write_bytes(d.file("two.stl"), "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid q\n");
  expect_refused("info " + d.file("two.stl"), d.file("two.stl"), "facet has 2 vertices");
}

TEST(Hostile, StreamsAndDevices) {
  test::TempDir d;
  ASSERT_EQ(mkfifo(d.file("fifo.obj").c_str(), 0600), 0);  // waited forever for a writer
  expect_refused("info " + d.file("fifo.obj"), d.file("fifo.obj"), "not a regular file");
  std::filesystem::create_symlink("/dev/zero", d.file("zero.bpt"));  // was read without limit
  expect_refused("patch " + d.file("zero.bpt") + " -o " + d.file("o.obj"), d.file("zero.bpt"), "not a regular file");
  std::filesystem::create_symlink("/dev/zero", d.file("zero.png"));
  expect_refused("lookup " + d.file("zero.png") + " --uv 0.5,0.5", d.file("zero.png"), "not a regular file");
}

// A Draco mesh with a colour attribute of `components` components (overflowed a 4-value buffer on the stack).
std::string draco_with_colour(int components) {
  draco::TriangleSoupMeshBuilder b;
  b.Start(1);
  const int pa = b.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int ca = b.AddAttribute(draco::GeometryAttribute::COLOR, components, draco::DT_UINT8);
  const float p[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  std::vector<uint8_t> c(components, 200);
  b.SetAttributeValuesForFace(pa, draco::FaceIndex(0), p[0], p[1], p[2]);
  b.SetAttributeValuesForFace(ca, draco::FaceIndex(0), c.data(), c.data(), c.data());
  auto m = b.Finalize();
  draco::Encoder enc;
  enc.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
  draco::EncoderBuffer out;
  EXPECT_TRUE(enc.EncodeMeshToBuffer(*m, &out).ok());
  return std::string(out.data(), out.size());
}

// 133 bytes found by mutating a 2-triangle edgebreaker file: decoded in process, Draco took 8 s and 270 MB on it.
const unsigned char kHungryDraco[] = {
    0x44, 0x52, 0x41, 0x43, 0x4f, 0x02, 0x02, 0x01, 0x01, 0x00, 0x00, 0x00, 0x04, 0x02, 0x01, 0x02, 0x00, 0x00,
    0x01, 0x1f, 0xff, 0x01, 0x11, 0xff, 0x01, 0x11, 0x02, 0xff, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x09,
    0x03, 0x00, 0x00, 0x02, 0x01, 0x03, 0x09, 0x02, 0x00, 0x01, 0x02, 0x01, 0x01, 0xfe, 0x00, 0x03, 0x03, 0x01,
    0x30, 0x01, 0x10, 0x03, 0x00, 0x24, 0x82, 0x4a, 0x04, 0x00, 0x00, 0x00, 0x00, 0xff, 0x07, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3f, 0x0b, 0x05, 0x01,
    0x01, 0x00, 0x03, 0x03, 0x01, 0x30, 0x01, 0x10, 0x03, 0x00, 0x24, 0x82, 0x26, 0x00, 0x02, 0x00, 0x00, 0x7f,
    0x80, 0x02, 0x80, 0x70, 0x00, 0x00, 0x00, 0x00, 0xff, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x80, 0x3f, 0x0a
};

TEST(Hostile, Draco) {
  test::TempDir d;
  for (int n : {8, 127}) {
    const std::string f = d.file("colour" + std::to_string(n) + ".drc");
    write_bytes(f, draco_with_colour(n));
    expect_refused("info " + f, f, "COLOR attribute has " + std::to_string(n) + " components");
  }
  write_bytes(d.file("grey.drc"), draco_with_colour(1));  // one component is a grey colour, read
  EXPECT_EQ(test::run_measured(TEXMAP_BINARY, "info " + d.file("grey.drc")).exit_code, 0);
  write_bytes(d.file("hungry.drc"), std::string(reinterpret_cast<const char*>(kHungryDraco), sizeof kHungryDraco));
  expect_refused("info " + d.file("hungry.drc"), d.file("hungry.drc"), "the limit for a 133-byte file");
  // CI's fuzz find: Draco's texture-coordinate predictor spins for 8.7 s on it in process; refused at the limit.
  write_bytes(d.file("slow.drc"),
              test::read_text(std::string(TEXMAP_SOURCE_DIR) + "/tests/fuzz/regressions/drc/decoder_slow_texcoords_133_bytes.drc"));
  expect_refused("info " + d.file("slow.drc"), d.file("slow.drc"), "Draco decoding took longer than 1.5 s");  // (the limit hit)
}

TEST(Hostile, Writers) {
  test::TempDir d;
  // Positions spanning 6e38 (past float range for Draco's quantization): refused before anything is written.
  write_bytes(d.file("wide.obj"), "v -3e38 0 0\nv 3e38 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_refused("convert " + d.file("wide.obj") + " " + d.file("wide.drc"), d.file("wide.drc"), "too wide for Draco");
  EXPECT_FALSE(test::file_exists(d.file("wide.drc")));
  const test::MeasuredRun raw = test::run_measured(TEXMAP_BINARY, "convert " + d.file("wide.obj") + " " + d.file("raw.drc") +
                                                                      " --draco-position-bits 0");
  EXPECT_EQ(raw.exit_code, 0) << raw.err;  // unquantized float32 holds them
  EXPECT_EQ(test::run_measured(TEXMAP_BINARY, "info " + d.file("raw.drc")).exit_code, 0);
  // A coordinate of 1e300: STL (float32) and Draco cannot hold it.
  write_bytes(d.file("far.obj"), "v 1e300 0 0\nv 0 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_refused("convert " + d.file("far.obj") + " " + d.file("far.stl"), d.file("far.stl"), "beyond the float32 range");
  expect_refused("convert " + d.file("far.obj") + " " + d.file("far.drc"), d.file("far.drc"), "beyond the float32 range");
  EXPECT_FALSE(test::file_exists(d.file("far.stl")));
  // A mesh without faces is no STL.
  write_bytes(d.file("points.obj"), "v 0 0 0\nv 1 0 0\n");
  expect_refused("convert " + d.file("points.obj") + " " + d.file("points.stl"), d.file("points.stl"), "no faces");
  EXPECT_FALSE(test::file_exists(d.file("points.stl")));
}

// A PNG that declares w x h (8-bit RGB) and holds 16 bytes of image data: signature, IHDR, IDAT, IEND, with CRCs.
std::string png_header(uint32_t w, uint32_t h) {
  auto be32 = [](uint32_t x) { return std::string{char(x >> 24), char(x >> 16), char(x >> 8), char(x)}; };
  auto chunk = [&](const std::string& type_and_data) {
    uint32_t crc = 0xffffffffu;  // CRC-32 of the chunk type and data, as PNG defines it
    for (unsigned char c : type_and_data) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return be32(static_cast<uint32_t>(type_and_data.size() - 4)) + type_and_data + be32(crc ^ 0xffffffffu);
  };
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR" + be32(w) + be32(h) + std::string("\x08\x02\x00\x00\x00", 5)) +
         chunk("IDAT" + std::string(16, '\0')) + chunk("IEND");
}

TEST(Hostile, Images) {
  test::TempDir d;
  // A truncated JPEG (head -c 5000) is an error, never a map of constant grey.
  Image img;
  img.width = img.height = 256, img.channels = 3;
  img.texels.resize(256 * 256 * 3);
  std::mt19937 rng(5);
  for (float& t : img.texels) t = std::uniform_real_distribution<float>(0, 1)(rng);
  write_image(img, d.file("noise.jpg"));
  const std::string jpg = test::read_text(d.file("noise.jpg"));
  ASSERT_GT(jpg.size(), 10000u);
  write_bytes(d.file("cut.jpg"), jpg.substr(0, 5000));
  EXPECT_EQ(test::run_measured(TEXMAP_BINARY, "lookup " + d.file("noise.jpg") + " --uv 0.5,0.5").exit_code, 0);
  expect_refused("lookup " + d.file("cut.jpg") + " --uv 0.5,0.5", d.file("cut.jpg"), "cannot read image");
  // Headers declaring 20000 x 20000 (4-13 GB allocated before a pixel was read).
  write_bytes(d.file("big.ppm"), "P6\n20000 20000\n255\n");
  expect_refused("lookup " + d.file("big.ppm") + " --uv 0.5,0.5", d.file("big.ppm"), "20000 x 20000");
  write_bytes(d.file("big.png"), png_header(20000, 20000));
  expect_refused("lookup " + d.file("big.png") + " --uv 0.5,0.5", d.file("big.png"), "20000 x 20000");
  write_bytes(d.file("big2.ppm"), "P5\n8000 8000\n255\n");  // under the absolute limit, far beyond the file
  expect_refused("lookup " + d.file("big2.ppm") + " --uv 0.5,0.5", d.file("big2.ppm"), "more than a 17-byte file can hold");
  // IFF data named .png reached OpenImageIO's IFF reader (heap corruption): only the PNG reader sees it now.
  write_bytes(d.file("iff.png"), std::string("FOR4\0\0\0\x40" "CIMGTBHD\0\0\0\x20", 20) + std::string(64, '\x7f'));
  expect_refused("lookup " + d.file("iff.png") + " --uv 0.5,0.5", d.file("iff.png"), "Not a PNG file");
  // An OpenEXR header whose string attribute declares 1.9 GB (OpenEXR allocated 2 GB over 5 s; found by the fuzzer).
  {
    std::string exr("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);
    exr += std::string("rSoftware\0string\0", 17) + std::string("\x54\x00\x00\x74", 4) + std::string(64, 'x');
    write_bytes(d.file("attr.exr"), exr);
    expect_refused("lookup " + d.file("attr.exr") + " --uv 0.5,0.5", d.file("attr.exr"), "more than the");
  }
  // A JPEG whose Photoshop APP13 (IPTC) record claims more bytes than its marker holds: OpenImageIO 2.4 read past the
  // marker (AddressSanitizer, found by the fuzzer). Refused before OpenImageIO opens it; a well-formed block still reads.
  {
    Image px;
    px.width = px.height = 8, px.channels = 3;
    px.texels.assign(8 * 8 * 3, 0.5f);
    write_image(px, d.file("plain.jpg"));
    const std::string plain = test::read_text(d.file("plain.jpg"));
    ASSERT_EQ(plain.substr(0, 2), "\xFF\xD8");
    auto with_iptc = [&](int record_size, const std::string& data) {
      std::string block = std::string("Photoshop 3.0\0" "8BIM\x04\x04\0\0\0\0", 24);
      const size_t segment = 5 + data.size();
      block += static_cast<char>(segment >> 8), block += static_cast<char>(segment & 0xFF);
      block += std::string("\x1C\x02\x78", 3);
      block += static_cast<char>(record_size >> 8), block += static_cast<char>(record_size & 0xFF);
      block += data;
      const size_t len = block.size() + 2;
      std::string marker = "\xFF\xED";
      marker += static_cast<char>(len >> 8), marker += static_cast<char>(len & 0xFF);
      return plain.substr(0, 2) + marker + block + plain.substr(2);
    };
    write_bytes(d.file("iptc_ok.jpg"), with_iptc(5, "hello"));
    EXPECT_EQ(read_image(d.file("iptc_ok.jpg")).width, 8);
    write_bytes(d.file("iptc_bad.jpg"), with_iptc(84, "hello"));
    expect_refused("lookup " + d.file("iptc_bad.jpg") + " --uv 0.5,0.5", d.file("iptc_bad.jpg"), "IPTC record declares 84 bytes");
    // The fuzzer's own input (its first byte chose the extension).
    const std::string found = test::read_text(std::string(TEXMAP_SOURCE_DIR) + "/tests/fuzz/regressions/image/jpeg_iptc_record_past_marker.bin");
    write_bytes(d.file("found.jpg"), found.substr(1));
    expect_refused("lookup " + d.file("found.jpg") + " --uv 0.5,0.5", d.file("found.jpg"), "APP13");
  }
  write_bytes(d.file("map.iff"), "FOR4");
  expect_refused("lookup " + d.file("map.iff") + " --uv 0.5,0.5", d.file("map.iff"), "not an image format texmap reads");
}

}  // namespace
}  // namespace texmap
