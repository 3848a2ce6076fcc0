// Shortest round-trip decimal formatting and strict parsing (std::to_chars's layout, std::from_chars, locale-free).
#pragma once

#include "decimal_digits.h"
#include "shortest_double.h"

#include <charconv>
#include <cstring>
#include <cstdlib>
#include <string>
#include <string_view>

namespace texmap {

constexpr size_t kNumberRoom = kShortestRoom;  // room to leave per number (the longest shortest double is 24 characters)

// Writes the shortest decimal that reads back as exactly x at p (kNumberRoom bytes of room); returns the end.
inline char* put_number(char* p, double x) { return put_shortest(p, x); }
inline char* put_number(char* p, long long x) {
  // Indices (non-negative, below 2^32) from the pair table: the same characters as std::to_chars, 5.7 against 9.9 ns
  // a number in a loop of face-line indices (measured side by side in one run).
  if (x >= 0 && x <= 0xffffffffLL) return put_uint32(p, static_cast<uint32_t>(x));
  return std::to_chars(p, p + kNumberRoom, x).ptr;
}

// " x0 x1 ..." (n components, each after a space).
template <class V>
inline char* put_numbers(char* p, const V& v, int n) {
  for (int i = 0; i < n; ++i) *p++ = ' ', p = put_number(p, static_cast<double>(v[i]));
  return p;
}
// A whole line "TAG x0 x1 ...\n" (room: the tag's size + 1 + n * kNumberRoom).
template <class V>
inline char* put_line(char* p, std::string_view tag, const V& v, int n) {
  std::memcpy(p, tag.data(), tag.size());
  p = put_numbers(p + tag.size(), v, n);
  *p++ = '\n';
  return p;
}

// The same appended to a string.
inline void append_number(std::string& out, double x) {
  char buf[kNumberRoom];
  out.append(buf, put_number(buf, x));
}
inline void append_number(std::string& out, long long x) {
  char buf[kNumberRoom];
  out.append(buf, put_number(buf, x));
}

// Appends the components separated by single spaces.
template <class V>
inline void append_numbers(std::string& out, const V& v, int n) {
  char buf[kNumberRoom];
  for (int i = 0; i < n; ++i) {
    if (i) out += ' ';
    out.append(buf, put_number(buf, static_cast<double>(v[i])));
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
