#pragma once
#include <string>
#include <string_view>
namespace texmap {
// A whole file, memory-mapped read-only (no copy, no zero fill); throws MeshError naming the file when it cannot be
// read. The view stays valid while the object lives.
class FileBytes {
 public:
  explicit FileBytes(const std::string& path);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  std::string_view view() const { return {data_, size_}; }

 private:
  const char* data_ = "";
  size_t size_ = 0;
  void* map_ = nullptr;
};
}  // namespace texmap
