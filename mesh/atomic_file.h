// Writes that never leave a half-written output: data goes to a temporary file beside the target (same folder,
// same extension, so format-by-extension writers still work) and is renamed into place only on commit().
#pragma once

#include <string>

namespace texmap {

class AtomicFile {
 public:
  explicit AtomicFile(std::string target);  // throws MeshError if the folder is not writable
  ~AtomicFile();                            // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& target() const { return target_; }
  void commit();  // rename the temporary file onto the target; throws MeshError on failure

 private:
  std::string target_, temp_;
  bool committed_ = false;
};

// Buffered binary writer on a FILE*, with errors as MeshError naming the file.
class OutFile {
 public:
  explicit OutFile(const std::string& path, const std::string& display_name);
  ~OutFile();
  void write(const void* data, size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  void close();  // flushes; throws on a write error (disk full)

 private:
  std::string name_;
  void* fp_ = nullptr;
};

}  // namespace texmap
