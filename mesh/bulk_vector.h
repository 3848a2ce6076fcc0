// A std::vector whose resize(n) leaves new elements of trivial types uninitialized (default-initialized) instead of
// zeroing them. For the large per-corner arrays that a parallel loop fills completely right after: value-initializing
// them is a serial memset, and on a 2M-triangle job the first touch of those pages (the kernel zeroes each one) was a
// tenth of the run on one core while the other waited. With this, the parallel loop that fills them touches them first.
// Only for arrays every element of which is written before it is read.
//
// Arrays of 4 MB or more are mappings of their own (huge pages), unmapped when freed, not blocks of glibc's heap: the
// heap keeps what is freed under its 32 MB threshold (cli/malloc_tunables.h) for later blocks, but a large array made
// later (a mesh's corner UVs, 96 MB of 2M triangles, a mapping of glibc's own) cannot use it, so what a stage freed
// stayed resident beside it at the job's peak. Mapped and unmapped, the pages go back to the kernel, which hands them
// out again first.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace texmap {

// A mapping of at least `bytes` bytes (huge pages where the kernel allows), or std::bad_alloc; and its release.
void* map_bulk(size_t bytes);
void unmap_bulk(void* p, size_t bytes);
constexpr size_t kMapBulkBytes = size_t(4) << 20;  // arrays this large (in bytes) are mapped

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  using std::allocator<T>::allocator;
  DefaultInitAllocator() noexcept = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;  // default-initialization: nothing for trivial types
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  T* allocate(size_t n) {
    if (n >= kMapBulkBytes / sizeof(T)) {
      if (n > static_cast<size_t>(-1) / sizeof(T)) throw std::bad_alloc();
      return static_cast<T*>(map_bulk(n * sizeof(T)));
    }
    return std::allocator<T>::allocate(n);
  }
  void deallocate(T* p, size_t n) noexcept {
    if (n >= kMapBulkBytes / sizeof(T)) unmap_bulk(p, n * sizeof(T));
    else std::allocator<T>::deallocate(p, n);
  }
};

template <class T>
using BulkVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace texmap
