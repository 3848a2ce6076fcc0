// The tokens of an OBJ line shared by the serial reader (obj_format.cpp) and the parallel one (obj_parallel_read.cpp),
// so both read every statement the same way.
#pragma once

#include "text_number.h"

#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace texmap {

// The first '\n' in [p, end), or end. Inline, 16 bytes a step: OBJ lines are short (a 2M-triangle file's are 35
// bytes on average), and a call to glibc's memchr for each of them, twice (the parallel reader's count and parse),
// was 7% of a whole `texmap project` job's CPU (perf), most of it the call's set-up for a short range.
inline const char* obj_line_end(const char* p, const char* end) {
#if defined(__SSE2__)
  const __m128i nl = _mm_set1_epi8('\n');
  for (; end - p >= 16; p += 16) {
    const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const unsigned m = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(bytes, nl)));
    if (m != 0) return p + __builtin_ctz(m);
  }
  for (; p < end; ++p)
    if (*p == '\n') return p;
  return end;
#else
  const void* nl = std::memchr(p, '\n', static_cast<size_t>(end - p));
  return nl ? static_cast<const char*>(nl) : end;
#endif
}

inline bool obj_is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Reads an OBJ index token "v", "v/vt", "v//vn" or "v/vt/vn" at p.
inline bool parse_obj_corner(const char*& p, const char* end, long long idx[3], bool has[3]) {
  has[0] = has[1] = has[2] = false;
  if (!parse_integer(p, end, idx[0])) return false;
  has[0] = true;
  if (p < end && *p == '/') {
    ++p;
    if (p < end && *p != '/') {
      if (!parse_integer(p, end, idx[1])) return false;
      has[1] = true;
    }
    if (p < end && *p == '/') {
      ++p;
      if (!parse_integer(p, end, idx[2])) return false;
      has[2] = true;
    }
  }
  return p >= end || obj_is_space(*p);
}

}  // namespace texmap
