// What touching memory costs on this machine: MB of fresh anonymous memory mapped and written one byte a page,
// ROUNDS times in one process (each round unmaps its block, so the next gets pages the guest kernel just freed),
// with 4 KB pages and with transparent huge pages (madvise, as texmap's malloc gets them: cli/malloc_tunables.h).
// On the project's virtual machines the first round after the machine sat idle pays for pages the guest handed back
// to its host (the balloon's free page reporting): run it after `sleep 3` to see that, right after another one to
// see the warm case. The README's whole-job section quotes it.
// --threads N: the block touched by N threads at once, a slice each (does first touch scale with cores here?).
// --file PATH: instead, what first reading a file costs (mesh/file_bytes.cpp's choice): a read-only mapping of it
// scanned for a NUL byte (each 4 KB page's first read), then FileBytes (16 MB or more: parallel preads into huge
// pages), each scanned twice; the file's pages are in the page cache for both (read once before).
//   texmap_bench_first_touch [--mb 400] [--rounds 4] [--threads 1] [--file PATH]
#include "mesh/file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int first_read(const char* path) {
  const int fd = open(path, O_RDONLY);
  struct stat st {};
  if (fd < 0 || fstat(fd, &st) != 0 || st.st_size == 0) {
    std::perror(path);
    return 1;
  }
  const size_t n = static_cast<size_t>(st.st_size);
  {
    std::vector<char> warm(1 << 20);  // the file into the page cache
    while (read(fd, warm.data(), warm.size()) > 0) {
    }
  }
  std::printf("| %s, %.1f MB | open / read s | first scan s | second scan s |\n|---|---|---|---|\n", path, n / 1048576.0);
  auto t0 = std::chrono::steady_clock::now();
  void* m = mmap(nullptr, n, PROT_READ, MAP_PRIVATE, fd, 0);
  close(fd);
  if (m == MAP_FAILED) {
    std::perror("mmap");
    return 1;
  }
  madvise(m, n, MADV_SEQUENTIAL);
  const double map_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const bool nul1 = std::memchr(m, 0, n) != nullptr;
  const double scan1 = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const bool nul2 = std::memchr(m, 0, n) != nullptr;
  std::printf("| read-only mapping | %.3f | %.3f | %.3f |\n", map_s, scan1, seconds_since(t0));
  munmap(m, n);
  t0 = std::chrono::steady_clock::now();
  const texmap::FileBytes f(path);
  const double read_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const bool nul3 = std::memchr(f.view().data(), 0, f.view().size()) != nullptr;
  const double scan3 = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const bool nul4 = std::memchr(f.view().data(), 0, f.view().size()) != nullptr;
  std::printf("| FileBytes | %.3f | %.3f | %.3f |\n", read_s, scan3, seconds_since(t0));
  return nul1 + nul2 + nul3 + nul4 == 4 || nul1 + nul2 + nul3 + nul4 == 0 ? 0 : 1;  // (the scans agree)
}

}  // namespace

int main(int argc, char** argv) {
  size_t mb = 400;
  int rounds = 4, threads = 1;
  const char* file = nullptr;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--mb")) mb = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--rounds")) rounds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--file")) file = argv[i + 1];
  }
  if (file) return first_read(file);
  const size_t n = mb << 20;
  std::printf("%d thread(s)\n| pages | round | first touch s | MB/s | a page's fault us | rewrite s |\n|---|---|---|---|---|---|\n", threads);
  for (bool huge : {true, false}) {
    for (int r = 0; r < rounds; ++r) {
      void* m = mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (m == MAP_FAILED) {
        std::perror("mmap");
        return 1;
      }
      char* p = static_cast<char*>(m);
      if (huge) madvise(p, n, MADV_HUGEPAGE);
      const auto t0 = std::chrono::steady_clock::now();
      {
        std::vector<std::thread> pool;
        const size_t pages = n / 4096;
        for (int t = 0; t < threads; ++t)
          pool.emplace_back([=] {
            for (size_t i = pages * t / threads; i < pages * (t + 1) / threads; ++i) p[i * 4096] = 1;
          });
        for (auto& th : pool) th.join();
      }
      const auto t1 = std::chrono::steady_clock::now();
      std::memset(p, 2, n);  // the same pages again: the cost of the memory itself, no faults
      const auto t2 = std::chrono::steady_clock::now();
      const double touch = std::chrono::duration<double>(t1 - t0).count(), again = std::chrono::duration<double>(t2 - t1).count();
      const double pages = static_cast<double>(n) / (huge ? 2 << 20 : 4096);
      std::printf("| %s | %d | %.3f | %.0f | %.2f | %.3f |\n", huge ? "2 MB (THP)" : "4 KB", r, touch, mb / touch, 1e6 * touch / pages, again);
      munmap(p, n);
    }
  }
  return 0;
}
