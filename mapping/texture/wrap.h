// Wrap modes per axis: what a texel index outside [0, n) reads.
#pragma once

#include <string>

namespace texmap {

enum class Wrap { Periodic, Clamp, Mirror, Black };

struct WrapMode {
  Wrap u = Wrap::Clamp;
  Wrap v = Wrap::Clamp;
};

// The texel index that i reads in an axis of n texels, or -1 for black.
inline long wrap_index(long i, long n, Wrap m) {
  if (i >= 0 && i < n) return i;
  switch (m) {
    case Wrap::Periodic: {
      const long r = i % n;
      return r < 0 ? r + n : r;
    }
    case Wrap::Clamp: return i < 0 ? 0 : n - 1;
    case Wrap::Mirror: {
      // Period 2n: 0 1 .. n-1 n-1 .. 1 0
      long r = i % (2 * n);
      if (r < 0) r += 2 * n;
      return r < n ? r : 2 * n - 1 - r;
    }
    case Wrap::Black: return -1;
  }
  return -1;
}

// "periodic", "clamp", "mirror", "black"; throws UsageError otherwise.
Wrap wrap_from_string(const std::string& s);
const char* to_string(Wrap w);

}  // namespace texmap
