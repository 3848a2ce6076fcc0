// Text formatted in parallel and written in order. Formatting numbers (17 significant digits each) is most of
// writing a large OBJ or ASCII PLY; items are cut into blocks, a window of blocks is formatted by TBB's threads at
// once, and the window is written in order before the next: the output is byte-identical to a serial writer's and
// memory stays bounded by the window.
#pragma once

#include "atomic_file.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <future>
#include <memory>
#include <string_view>
#include <vector>

namespace texmap {

// One block's text, written through a raw pointer: room(k) makes room for k more bytes and returns where they go,
// commit(p) ends the text at p. (std::string's += per character and per number was a sixth of writing a large OBJ;
// this buffer grows by doubling, is never zero-filled, and is reused from window to window.)
class TextBlock {
 public:
  char* room(size_t k) {
    if (size_ + k > cap_) {
      const size_t cap = std::max(2 * cap_, size_ + k + 4096);
      std::unique_ptr<char[]> d(new char[cap]);
      if (size_) std::memcpy(d.get(), data_.get(), size_);
      data_ = std::move(d), cap_ = cap;
    }
    return data_.get() + size_;
  }
  void commit(char* end) {
    size_ = static_cast<size_t>(end - data_.get());
    if (size_ > cap_) std::abort();  // written past the room asked for: a writer's bug, never a file written from it
  }
  void append(std::string_view s) {
    char* p = room(s.size());
    std::memcpy(p, s.data(), s.size());
    commit(p + s.size());
  }
  void clear() { size_ = 0; }
  const char* data() const { return data_.get(); }
  size_t size() const { return size_; }

 private:
  std::unique_ptr<char[]> data_;
  size_t size_ = 0, cap_ = 0;
};

// Appends items [begin, end) to `text`; called concurrently for disjoint ranges.
using FormatBlock = std::function<void(size_t begin, size_t end, TextBlock& text)>;

// Formats runs of items in windows of blocks on TBB's threads and writes their text to `out` in order, from a thread
// of its own, across calls: the last window of one run (a file's `v` lines) is written while the first of the next
// (its `vt` lines) is formatted. (A writer per run waited for its last window, about 30 MB of text, with both
// formatting threads idle, once per run: three times in an OBJ with UVs.) Anything else written to `out` goes after
// finish(); the destructor waits for the thread, dropping its error (an exception is already on its way).
class BlockWriter {
 public:
  explicit BlockWriter(OutFile& out);
  BlockWriter(const BlockWriter&) = delete;
  BlockWriter& operator=(const BlockWriter&) = delete;
  ~BlockWriter();
  // Formats items [0, n) with `format`, `block` items per call, and writes their text after what was written before.
  // (4096 items a block: two windows of a 2M-triangle OBJ's face lines hold ~13 MB of text; at 16384 they held ~55 MB,
  // the peak RSS 337 -> 326 MB, the write's time the same: 0.172 s either way, medians of 10)
  void blocks(size_t n, const FormatBlock& format, size_t block = 4096);
  // Waits until all text is written; rethrows the writing thread's error (disk full).
  void finish();

 private:
  OutFile& out_;
  bool overlap_;
  std::vector<TextBlock> text_[2];  // two windows' buffers: one formatted while the other is written
  size_t windows_ = 0;              // windows formatted so far (which buffers are free)
  std::future<void> writing_;       // (declared after the buffers: destroyed, so joined, before them)
};

// One run of items written alone: BlockWriter's blocks() and finish().
void write_blocks(OutFile& out, size_t n, const FormatBlock& format, size_t block = 4096);

}  // namespace texmap
