#include "block_writer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

namespace texmap {

void write_blocks(OutFile& out, size_t n, const FormatBlock& format, size_t block) {
  if (n == 0) return;
  block = std::max<size_t>(block, 1);
  const size_t blocks = (n + block - 1) / block;
  const size_t window = 32;  // blocks formatted at once: a few MB of text
  std::vector<TextBlock> text(std::min(window, blocks));
  for (size_t w0 = 0; w0 < blocks; w0 += window) {
    const size_t w1 = std::min(blocks, w0 + window);
    tbb::parallel_for(w0, w1, [&](size_t b) {
      TextBlock& t = text[b - w0];
      t.clear();
      format(b * block, std::min(n, (b + 1) * block), t);
    });
    for (size_t b = w0; b < w1; ++b) out.write(text[b - w0].data(), text[b - w0].size());
  }
}

}  // namespace texmap
