// glibc's malloc tuned for one large job, set by restarting the process once with GLIBC_TUNABLES (glibc reads its
// tunables only at start):
// - glibc.malloc.hugetlb=1: arenas backed by transparent huge pages. Large meshes spend much of their time in
//   first-touch page faults (measured: 30% of a 2M-triangle read, 4x the mapping's own time).
// - glibc.malloc.mmap_max=0 and a trim threshold of 16 GiB: large blocks come from the heap, and what a stage frees
//   stays there for the next stage, instead of each large block being a fresh mapping, unmapped on free. On these
//   virtual machines a page touched for the first time costs far more than one touched again (the kernel zeroes it,
//   the host backs it), and a whole job frees and allocates its large arrays stage by stage: the read's soup and
//   connectivity arrays (160 MB on 2M triangles) are what the projection's corner UVs (96 MB) reuse. Measured on the
//   2M-triangle whole job (`perf stat -e page-faults`, 4 KB pages): 136,565 -> 91,325 pages first touched.
//   (Threads other than the main one still map blocks over 64 MB: glibc's per-thread heaps are at most that.)
// Only what the user has not set is added. TEXMAP_NO_MALLOC_TUNABLES=1 (or, as before, TEXMAP_NO_HUGEPAGES=1)
// turns this off; any failure simply continues without.
#pragma once

#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace texmap {

inline void reexec_with_malloc_tunables(char** argv) {
  if (std::getenv("TEXMAP_NO_MALLOC_TUNABLES") || std::getenv("TEXMAP_NO_HUGEPAGES")) return;
  const char* cur = std::getenv("GLIBC_TUNABLES");
  const std::string have = cur ? cur : "";
  std::string add;
  for (const char* t : {"glibc.malloc.hugetlb=1", "glibc.malloc.mmap_max=0", "glibc.malloc.trim_threshold=17179869184"}) {
    const std::string name(t, std::strchr(t, '=') + 1);  // "glibc.malloc.NAME="
    if (have.find(name) == std::string::npos) add += (have.empty() && add.empty() ? "" : ":") + std::string(t);
  }
  if (add.empty()) return;  // all set (by this restart, or by the user)
  if (setenv("GLIBC_TUNABLES", (have + add).c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: carry on in this process.
}

}  // namespace texmap
