// The texmap binary end to end: exit codes, messages on stderr, JSON on stdout, refusing to overwrite the input.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliIO, HelpAndUsageErrors) {
  auto r = test::run(TEXMAP_BINARY, "--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("convert"), std::string::npos);
  // The help's list of mesh formats is every extension the library reads (glTF was missing from it once).
  const size_t formats = r.out.find("Meshes:");
  ASSERT_NE(formats, std::string::npos) << r.out;
  const std::string line = r.out.substr(formats, r.out.find('\n', formats) - formats);
  for (const char* ext : {".obj", ".ply", ".off", ".stl", ".drc", ".gltf", ".glb"}) {
    EXPECT_NO_THROW(format_of(std::string("x") + ext)) << ext;
    EXPECT_NE(line.find(std::string(ext) + " "), std::string::npos) << ext << " not in: " << line;
  }
  r = test::run(TEXMAP_BINARY, "convert --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--draco-position-bits"), std::string::npos);
  r = test::run(TEXMAP_BINARY, "");
  EXPECT_EQ(r.exit_code, 2);
  r = test::run(TEXMAP_BINARY, "info");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("texmap: error:"), std::string::npos);
  r = test::run(TEXMAP_BINARY, "convert " + kData + "/cube.obj /tmp/x.xyz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown mesh format"), std::string::npos);
}

TEST(CliIO, InfoJsonOnStdout) {
  auto r = test::run(TEXMAP_BINARY, "info " + kData + "/torus.off --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["genus"], 1);
  EXPECT_EQ(j["vertices"], 24 * 12);
  EXPECT_EQ(j["faces_by_size"]["4"], 24 * 12);
  r = test::run(TEXMAP_BINARY, "info " + kData + "/cube.obj");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("corner UVs"), std::string::npos);
  EXPECT_NE(r.out.find("6 quads"), std::string::npos);
}

TEST(CliIO, ConvertRefusesInputAsOutputAndDroppingAttributes) {
  test::TempDir d;
  const std::string in = d.file("cube.obj");
  test::write_text(in, test::read_text(kData + "/cube.obj"));
  const std::string before = test::read_text(in);
  auto r = test::run(TEXMAP_BINARY, "convert " + in + " " + in);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--in-place"), std::string::npos);
  EXPECT_EQ(test::read_text(in), before);
  r = test::run(TEXMAP_BINARY, "convert " + in + " " + d.file("c.stl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--drop-attributes"), std::string::npos);
  EXPECT_FALSE(test::file_exists(d.file("c.stl")));
  r = test::run(TEXMAP_BINARY, "convert " + in + " " + d.file("c.stl") + " --drop-attributes");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::file_exists(d.file("c.stl")));
  r = test::run(TEXMAP_BINARY, "convert " + in + " " + in + " --in-place");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CliIO, ConvertDracoReportsQuantizationError) {
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "convert " + kData + "/cube.obj " + d.file("c.drc") +
                                        " --draco-position-bits 8 --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Cube of side 1, 8 bits: step 1/255, error at most half a step per axis.
  const double pe = j["draco_error"]["position"];
  EXPECT_LE(pe, 0.5 / 255 * std::sqrt(3.0) + 1e-7);
  EXPECT_EQ(j["faces_written"], 12);
  r = test::run(TEXMAP_BINARY, "info " + d.file("c.drc") + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["attributes"]["corner_uvs"], true);
}

}  // namespace
}  // namespace texmap
