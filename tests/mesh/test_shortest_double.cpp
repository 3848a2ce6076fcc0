// put_shortest (Dragonbox digits, std::to_chars's layout) against std::to_chars itself, byte for byte, on every kind
// of double: random bit patterns over all exponents, coordinates, integers around 2^53 and the fixed/scientific
// switch, powers of ten, subnormals, the extremes, signed zeros and the non-finite.
#include "mesh/shortest_double.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace texmap {
namespace {

std::string ours(double x) {
  char buf[kShortestRoom];
  return std::string(buf, put_shortest(buf, x));
}
std::string theirs(double x) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

TEST(ShortestDouble, SameTextAsToChars) {
  using L = std::numeric_limits<double>;
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, 0.5, 0.1, 1e-5, 1e-4, 0.001, 123456.0, 1e15, 1e16, 1e17, 1e21, 1e22, 1e23,
                            9007199254740992.0, 9007199254740993.0, 1.2345678901234568e17, 5e-324, L::denorm_min(), L::min(),
                            L::max(), L::lowest(), L::epsilon(), L::infinity(), -L::infinity(), L::quiet_NaN()};
  for (int k = -330; k <= 310; ++k) {
    xs.push_back(std::pow(10.0, k));
    xs.push_back(-3.0 * std::pow(10.0, k));
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 300000; ++i) {
    uint64_t bits = rng();
    double any;
    std::memcpy(&any, &bits, sizeof any);
    xs.push_back(any);
    xs.push_back(unit(rng));                                                      // coordinates
    xs.push_back(std::nearbyint(unit(rng) * 1e19));                               // large integers (exact digits)
    xs.push_back(std::ldexp(unit(rng), static_cast<int>(rng() % 140) - 70));      // around the layout switch
    xs.push_back(static_cast<double>(static_cast<int64_t>(rng() % 2000001) - 1000000) / 1e6);  // 6-decimal data
  }
  for (double x : xs) ASSERT_EQ(ours(x), theirs(x)) << "bits of " << theirs(x);
}

TEST(ShortestDouble, ReadsBackExactly) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 100000; ++i) {
    uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string t = ours(x);
    double back = 0;
    std::from_chars(t.data(), t.data() + t.size(), back);
    ASSERT_EQ(std::memcmp(&back, &x, sizeof x), 0) << t;
  }
}

}  // namespace
}  // namespace texmap
