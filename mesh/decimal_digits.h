// Decimal digits two at a time from a pair table: the one digit writer behind the numbers texmap writes (the
// doubles' significands in shortest_double.cpp, the integers of face lines in text_number.h). fmt has the same table
// (detail::digits2) but only in its detail namespace and header-only build, which stays in shortest_double.cpp's one
// file; the writers' hot loops need these inline.
#pragma once

#include <cstdint>
#include <cstring>

namespace texmap {

inline constexpr char kDigitPairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The n decimal digits of v at p (n = its digit count; v < 2^32).
inline void put_digits32(char* p, uint32_t v, int n) {
  char* q = p + n;
  while (v >= 100) {
    q -= 2;
    std::memcpy(q, kDigitPairs + 2 * (v % 100), 2);
    v /= 100;
  }
  if (v >= 10) {
    q -= 2;
    std::memcpy(q, kDigitPairs + 2 * v, 2);
  } else {
    *--q = static_cast<char>('0' + v);
  }
}

// Exactly 8 digits of v < 10^8 (leading zeros kept), as two independent 4-digit halves.
inline void put_8_digits(char* p, uint32_t v) {
  const uint32_t hi = v / 10000, lo = v % 10000;
  std::memcpy(p, kDigitPairs + 2 * (hi / 100), 2);
  std::memcpy(p + 2, kDigitPairs + 2 * (hi % 100), 2);
  std::memcpy(p + 4, kDigitPairs + 2 * (lo / 100), 2);
  std::memcpy(p + 6, kDigitPairs + 2 * (lo % 100), 2);
}

// How many decimal digits v has (1 for 0).
inline int count_digits32(uint32_t v) {
  int n = 1;
  for (;;) {
    if (v < 10) return n;
    if (v < 100) return n + 1;
    if (v < 1000) return n + 2;
    if (v < 10000) return n + 3;
    v /= 10000;
    n += 4;
  }
}

// v's digits at p; returns the end. (The integers of a face line: std::to_chars's output, from the pair table.)
inline char* put_uint32(char* p, uint32_t v) {
  const int n = count_digits32(v);
  put_digits32(p, v, n);
  return p + n;
}

}  // namespace texmap
