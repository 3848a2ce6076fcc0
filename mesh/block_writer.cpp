#include "block_writer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace texmap {
namespace {
constexpr size_t kWindow = 32;  // blocks formatted at once: a few MB of text
}

// While TBB's threads format one window, another thread writes the one before. What that thread buys is room for
// OutFile's write-behind (when replacing on ext4, the kernel's writeback started every 8 MB runs there, beside the
// formatting, instead of serially inside the final rename: write 0.603 -> 0.524 s on a 190 MB OBJ); for a new file,
// where only the copy into the page cache is left, it measured neither gain nor loss (0.373 / 0.376 s), and one path
// for both keeps it tested. Windows are written one at a time, in order, so the file is the serial writer's, byte for
// byte. On one thread (--threads 1) no second thread is started, nor for a run of one window when nothing is being
// written.
BlockWriter::BlockWriter(OutFile& out) : out_(out), overlap_(tbb::this_task_arena::max_concurrency() > 1) {}

BlockWriter::~BlockWriter() {
  try {
    if (writing_.valid()) writing_.get();
  } catch (...) {
  }
}

void BlockWriter::blocks(size_t n, const FormatBlock& format, size_t block) {
  if (n == 0) return;
  block = std::max<size_t>(block, 1);
  const size_t blocks = (n + block - 1) / block;
  for (size_t w0 = 0; w0 < blocks; w0 += kWindow, ++windows_) {
    const size_t w1 = std::min(blocks, w0 + kWindow);
    std::vector<TextBlock>& t = text_[overlap_ ? windows_ % 2 : 0];  // (free: its last window was written before
    if (t.size() < w1 - w0) t.resize(w1 - w0);                        //  the one now being written was started)
    tbb::parallel_for(w0, w1, [&](size_t b) {
      TextBlock& tb = t[b - w0];
      tb.clear();
      format(b * block, std::min(n, (b + 1) * block), tb);
    });
    auto write_window = [this, &t, count = w1 - w0] {
      for (size_t b = 0; b < count; ++b) out_.write(t[b].data(), t[b].size());
    };
    // A run of one window with nothing being written (a small mesh's whole file): written here, no thread started.
    if (!overlap_ || (blocks <= kWindow && !writing_.valid())) {
      write_window();
      continue;
    }
    if (writing_.valid()) writing_.get();  // the previous window is written (rethrows its error)
    writing_ = std::async(std::launch::async, write_window);
  }
}

void BlockWriter::finish() {
  if (writing_.valid()) writing_.get();
}

void write_blocks(OutFile& out, size_t n, const FormatBlock& format, size_t block) {
  BlockWriter w(out);
  w.blocks(n, format, block);
  w.finish();
}

}  // namespace texmap
