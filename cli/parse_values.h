// Parsing of option values such as "X,Y,Z", "A:B" and "UL:UR,VL:VR" (UsageError naming the option on failure).
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <string>

namespace texmap::cli {

Vec3d parse_vec3(const std::string& text, const std::string& option);
std::array<double, 2> parse_range(const std::string& text, const std::string& option);
std::array<double, 4> parse_bounds(const std::string& text, const std::string& option);

}  // namespace texmap::cli
