#pragma once
#include <string>
#include <string_view>
namespace texmap {
// A whole file's bytes; throws MeshError naming the file when it cannot be read. The view stays valid while the
// object lives. A file of 16 MB or more (up to an eighth of the machine's memory) is read into transparent huge
// pages, in parallel; a smaller or a larger one is memory-mapped read-only (file_bytes.cpp says why).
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
  size_t mapped_ = 0;  // the mapping's length
};
}  // namespace texmap
