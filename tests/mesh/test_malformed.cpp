// Every broken file of tests/data/malformed gives a MeshError naming the file (and line or element), never a crash;
// through the CLI, exit code 1 and the message on stderr.
#include "mesh/mesh_io.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace texmap {
namespace {

struct Case {
  const char* file;
  const char* expect;  // substring of the message
  long line;           // expected line, or -1 when not a text-line error
};

const Case kCases[] = {
    {"bad_index.obj", "vertex index 9001 is out of range (file has 3 vertices)", 4},
    {"bad_negative_index.obj", "vertex index -4 is out of range", 4},
    {"nan_vertex.obj", "not finite", 2},
    {"two_vertex_face.obj", "face has 2 vertices", 3},
    {"repeated_vertex.obj", "vertex 1 appears twice", 5},
    {"bad_number.obj", "cannot read vertex", 2},
    {"bad_uv_index.obj", "texture coordinate index 5 is out of range", 5},
    {"empty.obj", "the file is empty (0 bytes)", -1},
    {"empty.ply", "the file is empty (0 bytes)", -1},
    {"empty.off", "the file is empty (0 bytes)", -1},
    {"empty.stl", "the file is empty (0 bytes)", -1},
    {"empty.drc", "the file is empty (0 bytes)", -1},
    {"empty.glb", "the file is empty (0 bytes)", -1},
    {"comments_only.obj", "holds no vertices", -1},
    {"garbage.obj", "", -1},
    {"garbage.ply", "", -1},
    {"truncated.ply", "body can hold", -1},
    {"truncated_ascii.ply", "file ends inside vertex 2 of 3", 12},
    {"huge_count.ply", "more than the", -1},
    {"truncated.stl", "header says 10 triangles, file holds 1", -1},
    {"truncated_ascii.stl", "file ends inside a facet", -1},
    {"wrong_counts.off", "more than the file holds", 2},
    {"bad_index.off", "vertex index 7 is out of range (file has 3 vertices)", 6},
    {"bad_index.ply", "vertex index 3 is out of range", 13},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

class Malformed : public ::testing::TestWithParam<Case> {};

TEST_P(Malformed, ReaderThrowsNamedError) {
  const Case& c = GetParam();
  const std::string path = std::string(TEXMAP_TEST_DATA_DIR) + "/malformed/" + c.file;
  ASSERT_TRUE(test::file_exists(path)) << path;
  Warnings w;
  try {
    read_mesh(path, w);
    FAIL() << c.file << " was accepted";
  } catch (const MeshError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
    if (c.line > 0) { EXPECT_EQ(e.diagnostic().line, c.line) << msg; }
  }
}

TEST_P(Malformed, CliExitsOneWithMessage) {
  const Case& c = GetParam();
  const std::string path = std::string(TEXMAP_TEST_DATA_DIR) + "/malformed/" + c.file;
  test::RunResult r = test::run(TEXMAP_BINARY, "info '" + path + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("texmap: error: " + path, 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(kCases), [](const auto& param_info) {
  std::string n = param_info.param.file;
  for (char& ch : n)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

}  // namespace
}  // namespace texmap

namespace texmap {
namespace {

// Seeded mutations of the sample files (bytes changed, cut, inserted, truncated): every one is read or rejected
// with a MeshError, nothing else escapes and nothing crashes or hangs.
TEST(Malformed, MutatedSamplesGiveMeshErrorOrAMesh) {
  std::mt19937 rng(1234);
  test::TempDir d;
  const std::vector<std::string> files = {"cube.obj", "sphere.obj", "cylinder.ply", "torus.off"};
  int rejected = 0, read = 0;
  for (int it = 0; it < 200; ++it) {
    const std::string f = files[it % files.size()];
    std::string data = test::read_text(std::string(TEXMAP_DATA_DIR) + "/" + f);
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits && !data.empty(); ++e) {
      const size_t i = rng() % data.size();
      switch (rng() % 4) {
        case 0: data[i] = static_cast<char>(rng() % 256); break;
        case 1: data.erase(i, 1 + rng() % 50); break;
        case 2: data.insert(i, std::string("-1e999nan/ \n").substr(rng() % 6, 1 + rng() % 5)); break;
        default: data.resize(i); break;
      }
    }
    const std::string path = d.file("m" + f.substr(f.find('.')));
    test::write_text(path, data);
    Warnings w;
    try {
      read_mesh(path, w);
      ++read;
    } catch (const MeshError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 20);
  EXPECT_GT(read, 0);
}

}  // namespace
}  // namespace texmap
