// Shortest round-trip decimal formatting and strict parsing (std::to_chars / std::from_chars, locale-free).
#pragma once

#include <charconv>
#include <cstdlib>
#include <string>

namespace texmap {

// Appends the shortest decimal that reads back as exactly `x`.
inline void append_number(std::string& out, double x) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
inline void append_number(std::string& out, long long x) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

// Appends the components separated by single spaces.
template <class V>
inline void append_numbers(std::string& out, const V& v, int n) {
  for (int i = 0; i < n; ++i) {
    if (i) out += ' ';
    append_number(out, static_cast<double>(v[i]));
  }
}

// Parses a double at p (skipping spaces and tabs first); returns false when there is no number there.
// Accepts a leading '+', which std::from_chars does not.
inline bool parse_number(const char*& p, const char* end, double& x) {
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  if (p < end && *p == '+') ++p;
  auto r = std::from_chars(p, end, x);
  if (r.ec != std::errc()) {
    if (r.ec == std::errc::result_out_of_range) {  // e.g. 1e999: report as not finite, as strtod would
      std::string token(p, r.ptr);  // overflow gives +-Inf, underflow 0 or a subnormal, as strtod does
      x = std::strtod(token.c_str(), nullptr);
      p = r.ptr;
      return true;
    }
    return false;
  }
  p = r.ptr;
  return true;
}
inline bool parse_integer(const char*& p, const char* end, long long& x) {
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  if (p < end && *p == '+') ++p;
  auto r = std::from_chars(p, end, x);
  if (r.ec != std::errc()) return false;
  p = r.ptr;
  return true;
}

}  // namespace texmap
