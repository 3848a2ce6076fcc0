// A std::vector whose resize(n) leaves new elements of trivial types uninitialized (default-initialized) instead of
// zeroing them. For the large per-corner arrays that a parallel loop fills completely right after: value-initializing
// them is a serial memset, and on a 2M-triangle job the first touch of those pages (the kernel zeroes each one) was a
// tenth of the run on one core while the other waited. With this, the parallel loop that fills them touches them first.
// Only for arrays every element of which is written before it is read.
#pragma once

#include "whole_huge_pages.h"

#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace texmap {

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
  // Large arrays are asked for in whole huge pages (whole_huge_pages.h); the vector uses only the n it asked for.
  T* allocate(size_t n) { return static_cast<T*>(::operator new(bytes_in_whole_huge_pages(n * sizeof(T)))); }
  void deallocate(T* p, size_t) noexcept { ::operator delete(p); }  // (unsized: clang declares the sized one only with -fsized-deallocation)
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;  // default-initialization: nothing for trivial types
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using BulkVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace texmap
