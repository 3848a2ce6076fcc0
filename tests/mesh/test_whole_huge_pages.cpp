// whole_huge_pages.h: large arrays asked for so that glibc's mapping of them is whole 2 MB pages (then Linux places it
// on a 2 MB boundary and every page of it can be a transparent huge page), as the corner UVs are; and BulkVector's large
// arrays, mappings of their own on a 2 MB boundary, unmapped when freed.
#include "mesh/bulk_vector.h"
#include "mesh/mesh.h"
#include "mesh/whole_huge_pages.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <sys/mman.h>

#include <cstdint>
#include <vector>

namespace texmap {
namespace {

constexpr size_t kMiB = size_t(1) << 20;

TEST(WholeHugePages, BelowTheThresholdSizesAreKept) {
  for (size_t b : {size_t(0), size_t(1), size_t(4096), 31 * kMiB, 32 * kMiB - 1}) EXPECT_EQ(bytes_in_whole_huge_pages(b), b);
  EXPECT_EQ(count_in_whole_huge_pages(1000, 32), 1000u);
}

TEST(WholeHugePages, LargeSizesEndTheirHeaderedBlockOnTheNextTwoMegabytes) {
  // The request plus 32 bytes (room for glibc's header and rounding) is the smallest multiple of 2 MB that holds the
  // request and those 32 bytes.
  for (size_t b : {32 * kMiB, 32 * kMiB + 1, 96 * kMiB - 32, 96 * kMiB - 31, 96 * kMiB, size_t(100000007), size_t(3) << 30}) {
    const size_t r = bytes_in_whole_huge_pages(b);
    EXPECT_GE(r, b) << b;
    EXPECT_EQ((r + 32) % (2 * kMiB), 0u) << b;
    EXPECT_LT(r - b, 2 * kMiB) << b;
  }
  EXPECT_EQ(bytes_in_whole_huge_pages(96 * kMiB - 32), 96 * kMiB - 32);  // exactly fits
  EXPECT_EQ(bytes_in_whole_huge_pages(96 * kMiB - 31), 98 * kMiB - 32);  // one byte over: the next page
  // Counts: 6M OpenMesh edges of 32 bytes (183.1 MiB) -> as many as 184 MiB less the header room hold.
  const size_t n = count_in_whole_huge_pages(6000000, 32);
  EXPECT_GE(n, 6000000u);
  EXPECT_EQ(n, (184 * kMiB - 32) / 32);
}

// Does this kernel place an anonymous mapping whose length is a multiple of 2 MB on a 2 MB boundary (Linux 6.7 on)?
bool kernel_aligns_whole_huge_page_mappings() {
  const size_t len = 64 * kMiB;
  for (int tries = 0; tries < 4; ++tries) {
    void* m = mmap(nullptr, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) return false;
    const bool aligned = reinterpret_cast<uintptr_t>(m) % (2 * kMiB) == 0;
    munmap(m, len);
    if (!aligned) return false;
  }
  return true;
}

// Whether any mapping of this process covers address a (/proc/self/maps).
bool mapped(uintptr_t a) {
  std::ifstream in("/proc/self/maps");
  std::string line;
  while (std::getline(in, line)) {
    const size_t dash = line.find('-'), space = line.find(' ');
    const uintptr_t lo = std::stoull(line.substr(0, dash), nullptr, 16), hi = std::stoull(line.substr(dash + 1, space - dash - 1), nullptr, 16);
    if (a >= lo && a < hi) return true;
  }
  return false;
}

TEST(WholeHugePages, ABulkVectorsLargeArrayIsAMappingOfItsOwnOnAHugePageBoundaryUnmappedWhenFreed) {
  // 40 MB of doubles, an odd number of 4 KB pages: a mapping of its own (bulk_vector.h), trimmed to start on a 2 MB
  // boundary, so that its first 2 MB can be a huge page.
  const size_t n = (40 * kMiB + 3 * 4096) / sizeof(double);
  BulkVector<double> bulk;
  bulk.resize(n);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(bulk.data()) % (2 * kMiB), 0u) << "not on a 2 MB boundary: its first 2 MB are 4 KB pages";
  // The same array from std::allocator (glibc's own mapping, its 16-byte header first): not on a boundary, which is
  // what the trimming avoids. (Were it on one by chance, the check above would not show the allocator's part.)
  std::vector<double> plain(n);
  if (reinterpret_cast<uintptr_t>(plain.data()) % (2 * kMiB) == 0u) GTEST_SKIP() << "the plain array was aligned too, by chance";
  bulk.resize(2 * n);  // grown: the new block too, and the old one unmapped
  const uintptr_t at = reinterpret_cast<uintptr_t>(bulk.data());
  EXPECT_EQ(at % (2 * kMiB), 0u);
  bulk[2 * n - 1] = 1;
  EXPECT_TRUE(mapped(at) && mapped(at + (2 * n - 1) * sizeof(double)));
  bulk = BulkVector<double>();  // freed: its pages go back to the kernel at once (glibc's heap would keep them)
  EXPECT_FALSE(mapped(at) || mapped(at + (2 * n - 1) * sizeof(double)));
}

TEST(WholeHugePages, CornerUVsOfALargeMeshHaveRoomForSplitsInWholeHugePages) {
  PolyMesh om;
  om.resize(0, 1200000, 0);  // 2.4M halfedges: 38 MB of UVs (no connectivity needed for the property's array)
  request_corner_uvs(om);
  ASSERT_TRUE(om.has_halfedge_texcoords2D());
  const std::vector<Vec2d>& uv = om.property(om.halfedge_texcoords2D_pph()).data_vector();
  EXPECT_EQ(uv.size(), om.n_halfedges());
  EXPECT_GE(uv.capacity(), om.n_halfedges() + 6 * kRoomVertices);  // the poles' splits grow it in place
  const Vec2d* at = uv.data();
  request_corner_uvs(om);  // again: the same array
  EXPECT_EQ(om.property(om.halfedge_texcoords2D_pph()).data_vector().data(), at);
  if (kernel_aligns_whole_huge_page_mappings()) {
    EXPECT_EQ(reinterpret_cast<uintptr_t>(at) % (2 * kMiB), 16u);
  }
  // A small mesh's are OpenMesh's own, sized exactly.
  PolyMesh small;
  small.resize(0, 1000, 0);
  request_corner_uvs(small);
  EXPECT_EQ(small.property(small.halfedge_texcoords2D_pph()).data_vector().size(), 2000u);
}

}  // namespace
}  // namespace texmap
