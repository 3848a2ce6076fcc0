#include "file_bytes.h"

#include "diagnostics.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>

namespace texmap {

std::string read_file_bytes(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw MeshError(path, std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw MeshError(path, "cannot read: is a folder");
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw MeshError(path, std::string("cannot read: ") + std::strerror(errno));
  std::string data;
  data.resize(static_cast<size_t>(st.st_size));
  size_t got = data.empty() ? 0 : std::fread(&data[0], 1, data.size(), f);
  const bool err = std::ferror(f);
  std::fclose(f);
  if (err || got != data.size()) throw MeshError(path, "read failed");
  return data;
}

}  // namespace texmap
