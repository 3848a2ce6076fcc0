// Text formatted in parallel and written in order. Formatting numbers (17 significant digits each) is most of
// writing a large OBJ or ASCII PLY; items are cut into blocks, a window of blocks is formatted by TBB's threads at
// once, and the window is written in order before the next: the output is byte-identical to a serial writer's and
// memory stays bounded by the window.
#pragma once

#include "atomic_file.h"

#include <cstddef>
#include <functional>
#include <string>

namespace texmap {

// Appends items [begin, end) to `text`; called concurrently for disjoint ranges.
using FormatBlock = std::function<void(size_t begin, size_t end, std::string& text)>;

// Formats items [0, n) with `format`, `block` items per call, and writes the text to `out` in item order.
void write_blocks(OutFile& out, size_t n, const FormatBlock& format, size_t block = 16384);

}  // namespace texmap
