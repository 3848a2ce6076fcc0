// Sizes for large arrays that make glibc's mapping of them whole 2 MB pages.
// glibc serves a block of 32 MiB or more (texmap's mmap threshold: cli/malloc_tunables.h) by an anonymous mapping of
// its own, its length the request plus 8 to 24 bytes of header rounded up to 4 KB. Linux places an anonymous mapping
// on a 2 MB boundary only when its length is a multiple of 2 MB; otherwise the block's first and last partial 2 MB are
// 4 KB pages, not transparent huge pages: up to 1022 page faults, each about 8.5 us on the project's virtual machines
// (tests/bench/bench_first_touch.cpp), where a whole 2 MB page costs 0.1 ms warm. Asking for a little more, so the
// mapping ends on a 2 MB multiple, makes every page of it huge. (Measured on the 2M-triangle `texmap project` job: the
// corner indices, OpenMesh's edges and the corner UVs had 1,600 such faults between them.)
#pragma once

#include <cstddef>

namespace texmap {

constexpr size_t kWholeHugePagesFrom = size_t(32) << 20;  // glibc's mmap threshold as texmap sets it
constexpr size_t kHugePageBytes = size_t(2) << 20;
constexpr size_t kMallocHeaderRoom = 32;  // at least glibc's header and its 16-byte rounding

// `bytes`, or (from the mmap threshold up) the largest request whose mapping is as many whole 2 MB pages as `bytes`
// needs.
constexpr size_t bytes_in_whole_huge_pages(size_t bytes) {
  if (bytes < kWholeHugePagesFrom) return bytes;
  return (bytes + kMallocHeaderRoom + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes - kMallocHeaderRoom;
}

// `bytes` rounded up to whole 2 MB pages: the length of a mapping of texmap's own (BulkVector's arrays, FileBytes' read).
constexpr size_t whole_huge_pages(size_t bytes) { return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes; }

// The number of elements of `size` bytes that fill those pages (at least n).
constexpr size_t count_in_whole_huge_pages(size_t n, size_t size) { return bytes_in_whole_huge_pages(n * size) / size; }

}  // namespace texmap
