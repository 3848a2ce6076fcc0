#include "block_writer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <future>
#include <vector>

namespace texmap {

void write_blocks(OutFile& out, size_t n, const FormatBlock& format, size_t block) {
  if (n == 0) return;
  block = std::max<size_t>(block, 1);
  const size_t blocks = (n + block - 1) / block;
  const size_t window = 32;  // blocks formatted at once: a few MB of text
  // Two windows of buffers: while TBB's threads format one window, another thread writes the one before. What that
  // thread buys is room for OutFile's write-behind (when replacing on ext4, the kernel's writeback started every
  // 8 MB runs there, beside the formatting, instead of serially inside the final rename: write 0.603 -> 0.524 s on a
  // 190 MB OBJ); for a new file, where only the copy into the page cache is left, it measured neither gain nor loss
  // (0.373 / 0.376 s), and one path for both keeps it tested. Windows are written one at a time, in order, so the
  // file is the serial writer's, byte for byte. On one thread (--threads 1) no second thread is started.
  const bool overlap = tbb::this_task_arena::max_concurrency() > 1 && blocks > window;
  std::vector<TextBlock> text[2];
  text[0].resize(std::min(window, blocks));
  if (overlap) text[1].resize(text[0].size());
  auto write_window = [&out](const std::vector<TextBlock>& t, size_t count) {
    for (size_t b = 0; b < count; ++b) out.write(t[b].data(), t[b].size());
  };
  std::future<void> writing;  // (declared after the buffers: destroyed, so joined, before them)
  size_t i = 0;
  for (size_t w0 = 0; w0 < blocks; w0 += window, ++i) {
    const size_t w1 = std::min(blocks, w0 + window);
    std::vector<TextBlock>& t = text[overlap ? i % 2 : 0];
    tbb::parallel_for(w0, w1, [&](size_t b) {
      TextBlock& tb = t[b - w0];
      tb.clear();
      format(b * block, std::min(n, (b + 1) * block), tb);
    });
    if (!overlap) {
      write_window(t, w1 - w0);
      continue;
    }
    if (writing.valid()) writing.get();  // the previous window is written (rethrows its error: disk full)
    writing = std::async(std::launch::async, write_window, std::cref(t), w1 - w0);
  }
  if (writing.valid()) writing.get();
}

}  // namespace texmap
