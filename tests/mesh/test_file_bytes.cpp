// FileBytes against the bytes written: files on both sides of the 16 MB line between a mapping of the file and a
// parallel read into huge pages (lengths that are no multiple of its 8 MB blocks or 2 MB pages), every byte value,
// and the errors, which name the file.
#include "mesh/diagnostics.h"
#include "mesh/file_bytes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace texmap {
namespace {

std::string random_bytes(size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::string s(n, '\0');
  for (size_t i = 0; i < n; i += 8) {
    const uint64_t r = rng();
    for (size_t k = 0; k < 8 && i + k < n; ++k) s[i + k] = static_cast<char>(r >> (8 * k));
  }
  return s;
}

TEST(FileBytes, EveryByteAsWrittenOnBothSidesOfTheReadLine) {
  test::TempDir d;
  const size_t mb = size_t(1) << 20;
  for (const size_t n : {size_t(0), size_t(1), size_t(4096), 16 * mb - 1, 16 * mb, 16 * mb + 1, 25 * mb + 12345}) {
    const std::string want = random_bytes(n, static_cast<unsigned>(n));
    const std::string path = d.file("f" + std::to_string(n));
    test::write_text(path, want);
    const FileBytes f(path);
    ASSERT_EQ(f.view().size(), n) << n;
    EXPECT_TRUE(f.view() == want) << "bytes differ in a file of " << n << " bytes";
  }
}

TEST(FileBytes, ErrorsNameTheFile) {
  test::TempDir d;
  const std::string missing = d.file("missing.obj");
  try {
    FileBytes f(missing);
    FAIL() << "a missing file was read";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
  try {
    FileBytes f(d.path());
    FAIL() << "a folder was read";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace texmap
