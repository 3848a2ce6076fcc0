#include "file_bytes.h"

#include "diagnostics.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace texmap {

FileBytes::FileBytes(const std::string& path) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer forever. Only regular files are read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw MeshError(path, std::string("cannot read: ") + std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw MeshError(path, std::string("cannot read: ") + std::strerror(e));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw MeshError(path, "cannot read: is a folder");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw MeshError(path, "cannot read: not a regular file (a FIFO, device or socket); texmap reads only files");
  }
  size_ = static_cast<size_t>(st.st_size);
  if (size_ > 0) {
    void* m = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      const int e = errno;
      ::close(fd);
      throw MeshError(path, std::string("cannot map the file: ") + std::strerror(e));
    }
    madvise(m, size_, MADV_SEQUENTIAL);
    map_ = m;
    data_ = static_cast<const char*>(m);
  }
  ::close(fd);
}

FileBytes::~FileBytes() {
  if (map_) munmap(map_, size_);
}

}  // namespace texmap
