#pragma once
#include <string>
namespace texmap {
// The whole file as bytes; throws MeshError naming the file when it cannot be read.
std::string read_file_bytes(const std::string& path);
}  // namespace texmap
