#include "bulk_vector.h"

#include "whole_huge_pages.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <cstdint>
#include <cstdlib>

namespace texmap {

#if defined(__linux__)
// Mapped with a huge page's worth more than asked and trimmed to a huge-page boundary at both ends, so that every
// page of it can be a huge one (a bare mmap is only 4 KB-aligned; 4 KB faults cost several times more here).
void* map_bulk(size_t bytes) {
  if (bytes > static_cast<size_t>(-1) - 2 * kHugePageBytes) throw std::bad_alloc();
  const size_t size = whole_huge_pages(bytes);
  void* m = mmap(nullptr, size + kHugePageBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) throw std::bad_alloc();
  const uintptr_t base = reinterpret_cast<uintptr_t>(m);
  const uintptr_t start = whole_huge_pages(base);  // (the first 2 MB boundary in the mapping)
  if (start > base) munmap(m, start - base);
  if (base + kHugePageBytes > start) munmap(reinterpret_cast<void*>(start + size), base + kHugePageBytes - start);
  madvise(reinterpret_cast<void*>(start), size, MADV_HUGEPAGE);  // (advisory: 4 KB pages if refused)
  return reinterpret_cast<void*>(start);
}

void unmap_bulk(void* p, size_t bytes) { munmap(p, whole_huge_pages(bytes)); }
#else
void* map_bulk(size_t bytes) {
  void* p = std::malloc(bytes);
  if (!p) throw std::bad_alloc();
  return p;
}
void unmap_bulk(void* p, size_t) { std::free(p); }
#endif

}  // namespace texmap
