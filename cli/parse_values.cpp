#include "parse_values.h"

#include "mesh/diagnostics.h"
#include "mesh/text_number.h"

#include <cmath>
#include <vector>

namespace texmap::cli {
std::vector<double> parse_list(const std::string& text, size_t count, char sep, const std::string& option, const char* form) {
  std::vector<double> out;
  const char* p = text.data();
  const char* end = p + text.size();
  while (true) {
    double x;
    if (!parse_number(p, end, x) || !std::isfinite(x)) break;
    out.push_back(x);
    while (p < end && *p == ' ') ++p;
    if (p == end || *p != sep) break;
    ++p;
  }
  if (out.size() != count || p != end) throw UsageError(option + " expects " + form + ", got '" + text + "'");
  return out;
}

Vec3d parse_vec3(const std::string& text, const std::string& option) {
  auto v = parse_list(text, 3, ',', option, "X,Y,Z");
  return Vec3d(v[0], v[1], v[2]);
}

std::array<double, 2> parse_range(const std::string& text, const std::string& option) {
  auto v = parse_list(text, 2, ':', option, "A:B");
  return {v[0], v[1]};
}

std::array<double, 4> parse_bounds(const std::string& text, const std::string& option) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) throw UsageError(option + " expects UL:UR,VL:VR, got '" + text + "'");
  auto a = parse_range(text.substr(0, comma), option);
  auto b = parse_range(text.substr(comma + 1), option);
  return {a[0], a[1], b[0], b[1]};
}

}  // namespace texmap::cli
