// Parsing of option values such as "X,Y,Z", "A:B" and "UL:UR,VL:VR" (UsageError naming the option on failure).
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <string>
#include <vector>

namespace texmap::cli {

// `count` numbers separated by `sep`, e.g. parse_list("0.5,0.25", 2, ',', "--uv", "U,V").
std::vector<double> parse_list(const std::string& text, size_t count, char sep, const std::string& option, const char* form);
Vec3d parse_vec3(const std::string& text, const std::string& option);
std::array<double, 2> parse_range(const std::string& text, const std::string& option);
std::array<double, 4> parse_bounds(const std::string& text, const std::string& option);

}  // namespace texmap::cli
