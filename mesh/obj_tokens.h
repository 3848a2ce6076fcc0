// The tokens of an OBJ line shared by the serial reader (obj_format.cpp) and the parallel one (obj_parallel_read.cpp),
// so both read every statement the same way.
#pragma once

#include "text_number.h"

namespace texmap {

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
