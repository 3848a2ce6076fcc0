// The library prints nothing and names no command-line flag: its messages name the caller's field
// ({{Struct::field}}), and each command says its own flag for it.
#include "mapping/patch/patch_atlas.h"
#include "mesh/diagnostics.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(LibraryMessages, NameFieldsNotFlags) {
  try {
    layout_atlas(100, 16, 7);
    FAIL() << "no room for 100 tiles in 16 texels";
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("{{PatchAtlas::gutter}}"), std::string::npos) << m;
    EXPECT_EQ(m.find("--"), std::string::npos) << m;
  }
}

TEST(LibraryMessages, SourcesOfTheLibrariesNameNoFlagAndPrintNothing) {
  // Every string literal in mesh/ and mapping/ (comments aside): no "--flag"; no printf, puts, cout or cerr.
  const std::regex flag("\"[^\"\\n]*--[a-z][a-z-]*"), print("(^|[^n])printf\\(|std::cout|std::cerr|\\bputs\\(|fputs\\(");
  size_t files = 0;
  for (const char* dir : {"mesh", "mapping"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TEXMAP_SOURCE_DIR) + "/" + dir)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".h") continue;
      ++files;
      std::ifstream in(e.path());
      int n = 0;
      for (std::string line; std::getline(in, line);) {
        ++n;
        const size_t c = line.find("//");
        const std::string code = c == std::string::npos ? line : line.substr(0, c);
        EXPECT_FALSE(std::regex_search(code, flag)) << e.path() << ":" << n << ": " << line;
        EXPECT_FALSE(std::regex_search(code, print)) << e.path() << ":" << n << ": " << line;
      }
    }
  EXPECT_GT(files, 50u);
}

TEST(LibraryMessages, EachCommandSaysItsOwnFlag) {
  // The same atlas limit: patch calls its gutter --gutter, bump --limit calls it --atlas-gutter (it was told --gutter).
  test::TempDir d;
  const std::string cage = kData + "/creased_cube.obj";
  auto r = test::run(TEXMAP_BINARY, "patch " + cage + " -o " + d.file("p.obj") + " --atlas-size 16 --gutter 7");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("smaller --gutter"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("{{"), std::string::npos) << r.err;
  r = test::run(TEXMAP_BINARY, "bump " + cage + " --limit --map " + kData + "/height.png --atlas-size 16 --atlas-gutter 7 -o " + d.file("b.obj"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("smaller --atlas-gutter"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--atlas-size"), std::string::npos) << r.err;
  // A projection field, through project's own flags.
  r = test::run(TEXMAP_BINARY, "project " + kData + "/sphere.obj -o " + d.file("s.obj") + " --onto sphere --axis 0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--axis must be a non-zero finite vector"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace texmap
