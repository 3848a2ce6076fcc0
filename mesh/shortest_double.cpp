#include "shortest_double.h"

#include "decimal_digits.h"

// Only Dragonbox's digit generation is taken from fmt (its header-only build, in this one file): fmt's own "{}"
// layout differs from std::to_chars's (it switches to an exponent from 1e16 on, std::to_chars when that is
// shorter), and the files texmap writes keep std::to_chars's layout. fmt 9 exports to_decimal from its detail
// namespace; tests/mesh/test_shortest_double.cpp holds the result to std::to_chars on every kind of double.
#define FMT_HEADER_ONLY
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace texmap {

char* put_shortest(char* p, double x) {
  if (!std::isfinite(x) || x == 0) return std::to_chars(p, p + kShortestRoom, x).ptr;
  char* const start = p;
  *p = '-';
  p += std::signbit(x);
  const auto d = fmt::detail::dragonbox::to_decimal(std::abs(x));  // |x| = significand * 10^exponent, shortest
  const uint64_t sig = d.significand;                              // (< 10^17)
  const int n = fmt::detail::count_digits(sig);
  const int e = d.exponent;
  // All 17 digit places of the significand, leading zeros included, in three independent pieces (no chain of
  // dependent divisions); its n digits are the last n. They are copied out 17 bytes at a time, a fixed size the
  // compiler inlines (a variable memcpy/memmove/memset was a third of this function's time): the bytes past the
  // digits land beyond the number, inside its kShortestRoom, and are overwritten by what follows or lie past the end.
  char dig[40] = {};
  dig[0] = static_cast<char>('0' + sig / 10000000000000000u);
  put_8_digits(dig + 1, static_cast<uint32_t>(sig / 100000000 % 100000000));
  put_8_digits(dig + 9, static_cast<uint32_t>(sig % 100000000));
  const char* const ds = dig + 17 - n;
  const int sexp = e + n - 1;  // the scientific exponent
  const int aexp = sexp < 0 ? -sexp : sexp;
  const int sci_len = n + (n > 1) + 2 + (aexp >= 100 ? 3 : 2);  // d[.ddd]e+XX
  const int fix_len = e >= 0 ? n + e : n + e > 0 ? n + 1 : 2 - e;  // ddd000 | dd.dd | 0.00ddd
  if (fix_len <= sci_len) {
    // An integer written in full: std::to_chars prints its exact digits, not the shortest ones padded with zeros.
    if (e > 0) return std::to_chars(start, start + kShortestRoom, x).ptr;
    if (e == 0) {
      std::memcpy(p, ds, 17);
      return p + n;
    }
    if (n + e > 0) {  // dd.dd: the digits one up, the integer part moved in front of the point
      const int m = n + e;
      std::memcpy(p + 1, ds, 17);
      for (int i = 0; i < m; ++i) p[i] = p[i + 1];
      p[m] = '.';
      return p + n + 1;
    }
    // 0.00ddd: at most 3 zeros (with more, the scientific form is shorter)
    const int zeros = -(n + e);
    std::memcpy(p, "0.000", 5);
    std::memcpy(p + 2 + zeros, ds, 17);
    return p + 2 + zeros + n;
  }
  std::memcpy(p + 1, ds, 17);  // the digits one up, the first moved in front of the point
  p[0] = p[1];
  if (n > 1) p[1] = '.', p += n + 1;
  else p += 1;
  *p++ = 'e';
  *p++ = sexp < 0 ? '-' : '+';
  if (aexp >= 100) *p++ = static_cast<char>('0' + aexp / 100);
  std::memcpy(p, kDigitPairs + 2 * (aexp % 100), 2);
  return p + 2;
}

}  // namespace texmap
