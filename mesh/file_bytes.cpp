#include "file_bytes.h"

#include "diagnostics.h"
#include "whole_huge_pages.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace texmap {
namespace {

constexpr size_t kReadMinBytes = size_t(16) << 20;
constexpr size_t kReadBlock = size_t(8) << 20;  // what one pread asks for

constexpr int kEndedEarly = -1;

// Reads [0, size) of fd into a fresh anonymous mapping of transparent huge pages, 8 MB blocks in parallel. Returns
// the mapping (its length in `mapped`), or nullptr with `err`: 0 when no memory could be mapped (the caller maps the
// file instead), an errno value, or kEndedEarly.
// Why not a mapping of the file: on the project's virtual machines a page of a file mapping costs about 2.4 us the
// first time it is read (the host's shadow page tables are filled one 4 KB page at a time; MAP_POPULATE does not
// help: 62 -> 56 ms to first read a 107 MB OBJ), where the kernel's copy into huge pages costs 0.1-0.2 ms a MB. The
// pages it fills are fresh, but they are freed when the reader returns and the mesh build's arrays, made next, get
// them back warm. Measured on the 2M-triangle `texmap project` job (parse / build seconds): right after a run of its
// own 0.125 / 0.091 -> 0.099 / 0.090 (single runs); right after Blender 0.194 / 0.243 -> 0.228 / 0.151 (medians of 6).
// (tests/bench/bench_first_touch.cpp --file measures the first read both ways.)
void* read_into_huge_pages(int fd, size_t size, size_t& mapped, int& err) {
  mapped = whole_huge_pages(size);
  void* m = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) {
    err = 0;
    return nullptr;
  }
  madvise(m, mapped, MADV_HUGEPAGE);
  char* const buf = static_cast<char*>(m);
  std::atomic<int> failed{0};
  tbb::parallel_for(size_t(0), (size + kReadBlock - 1) / kReadBlock, [&](size_t b) {
    size_t at = b * kReadBlock;
    const size_t stop = std::min(size, at + kReadBlock);
    while (at < stop && failed.load(std::memory_order_relaxed) == 0) {
      const ssize_t r = ::pread(fd, buf + at, stop - at, static_cast<off_t>(at));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) {
        int expected = 0;
        failed.compare_exchange_strong(expected, r < 0 ? errno : kEndedEarly);
        return;
      }
      at += static_cast<size_t>(r);
    }
  });
  err = failed.load();
  if (err == 0) return m;
  munmap(m, mapped);
  return nullptr;
}

// Up to an eighth of the machine's memory is read into memory; a larger file stays a mapping the kernel may page.
size_t read_max_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<size_t>(pages) * static_cast<size_t>(page) / 8 : 0;
}

}  // namespace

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
  if (size_ >= kReadMinBytes && size_ <= read_max_bytes()) {
    int err = 0;
    if (void* m = read_into_huge_pages(fd, size_, mapped_, err)) {
      ::close(fd);
      map_ = m;
      data_ = static_cast<const char*>(m);
      return;
    }
    mapped_ = 0;
    if (err != 0) {
      ::close(fd);
      if (err == kEndedEarly) throw MeshError(path, "cannot read: the file ended early (did it change while being read?)");
      throw MeshError(path, std::string("cannot read: ") + std::strerror(err));
    }
  }
  if (size_ > 0) {
    void* m = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      const int e = errno;
      ::close(fd);
      throw MeshError(path, std::string("cannot map the file: ") + std::strerror(e));
    }
    madvise(m, size_, MADV_SEQUENTIAL);
    map_ = m;
    mapped_ = size_;
    data_ = static_cast<const char*>(m);
  }
  ::close(fd);
}

FileBytes::~FileBytes() {
  if (map_) munmap(map_, mapped_);
}

}  // namespace texmap
