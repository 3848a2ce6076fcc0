// The integer writer (put_number(long long): the pair table below 2^32, std::to_chars beyond) held to std::to_chars
// character for character: every value below two million, both sides of every power of ten and of 2^32, random
// 32- and 64-bit values of either sign, and the extremes.
#include "mesh/text_number.h"

#include <gtest/gtest.h>

#include <charconv>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace texmap {
namespace {

std::string ours(long long x) {
  char buf[kNumberRoom];
  return std::string(buf, put_number(buf, x));
}
std::string reference(long long x) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

TEST(DecimalDigits, IntegersAsStdToChars) {
  std::vector<long long> xs;
  for (long long x = 0; x < 2000000; ++x) xs.push_back(x);
  for (long long p = 1; p <= 1000000000000000000LL; p *= 10)
    for (long long d : {-2LL, -1LL, 0LL, 1LL, 2LL}) xs.push_back(p + d), xs.push_back(-(p + d));
  for (long long d = -3; d <= 3; ++d) xs.push_back(4294967296LL + d), xs.push_back(2147483648LL + d);
  xs.push_back(std::numeric_limits<long long>::max());
  xs.push_back(std::numeric_limits<long long>::min());
  std::mt19937_64 rng(9);
  for (int i = 0; i < 1000000; ++i) {
    xs.push_back(static_cast<long long>(static_cast<uint32_t>(rng())));
    xs.push_back(static_cast<long long>(rng()));
  }
  size_t checked = 0;
  for (long long x : xs) {
    ASSERT_EQ(ours(x), reference(x)) << x;
    ++checked;
  }
  EXPECT_GT(checked, 4000000u);
}

TEST(DecimalDigits, DigitCountsAtEveryPowerOfTen) {
  EXPECT_EQ(count_digits32(0), 1);
  uint64_t p = 10;
  for (int n = 2; n <= 10; ++n, p *= 10) {
    EXPECT_EQ(count_digits32(static_cast<uint32_t>(p - 1)), n - 1) << p - 1;
    EXPECT_EQ(count_digits32(static_cast<uint32_t>(p)), n) << p;
  }
  EXPECT_EQ(count_digits32(std::numeric_limits<uint32_t>::max()), 10);
}

}  // namespace
}  // namespace texmap
