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
namespace {

// The n decimal digits of v at p (n = its digit count, at most 17 here). A 17-digit significand is cut once into its
// last 8 digits and the rest, formatted in 32-bit arithmetic: shorter chains of dependent divisions than one 64-bit
// loop over all of them (fmt's own detail::format_decimal is that 64-bit loop; this was 65 -> 59 ns a number).
inline void put_digits(char* p, uint64_t v, int n) {
  if (n <= 8) return put_digits32(p, static_cast<uint32_t>(v), n);
  put_digits32(p, static_cast<uint32_t>(v / 100000000), n - 8);
  put_8_digits(p + n - 8, static_cast<uint32_t>(v % 100000000));
}

}  // namespace

char* put_shortest(char* p, double x) {
  if (!std::isfinite(x) || x == 0) return std::to_chars(p, p + kShortestRoom, x).ptr;
  char* const start = p;
  if (std::signbit(x)) *p++ = '-';
  const auto d = fmt::detail::dragonbox::to_decimal(std::abs(x));  // |x| = significand * 10^exponent, shortest
  const uint64_t sig = d.significand;
  const int n = fmt::detail::count_digits(sig);
  const int e = d.exponent;
  const int sexp = e + n - 1;  // the scientific exponent
  const int aexp = sexp < 0 ? -sexp : sexp;
  const int sci_len = n + (n > 1) + 2 + (aexp >= 100 ? 3 : 2);  // d[.ddd]e+XX
  const int fix_len = e >= 0 ? n + e : n + e > 0 ? n + 1 : 2 - e;  // ddd000 | dd.dd | 0.00ddd
  if (fix_len <= sci_len) {
    // An integer written in full: std::to_chars prints its exact digits, not the shortest ones padded with zeros.
    if (e > 0) return std::to_chars(start, start + kShortestRoom, x).ptr;
    if (e == 0) {
      put_digits(p, sig, n);
      return p + n;
    }
    if (n + e > 0) {  // dd.dd: the digits, then the fraction moved up one for the point
      put_digits(p, sig, n);
      std::memmove(p + n + e + 1, p + n + e, static_cast<size_t>(-e));
      p[n + e] = '.';
      return p + n + 1;
    }
    const int zeros = -(n + e);  // 0.00ddd
    p[0] = '0', p[1] = '.';
    std::memset(p + 2, '0', static_cast<size_t>(zeros));
    put_digits(p + 2 + zeros, sig, n);
    return p + 2 + zeros + n;
  }
  put_digits(p + 1, sig, n);  // the digits one up, the first moved in front of the point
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
