// glibc's malloc tuned for one large job, set by restarting the process once with GLIBC_TUNABLES (glibc reads its
// tunables only at start):
// - glibc.malloc.hugetlb=1: arenas backed by transparent huge pages. Large meshes spend much of their time in
//   first-touch page faults (measured: 30% of a 2M-triangle read, 4x the mapping's own time).
// - glibc.malloc.mmap_threshold=32 MiB (the most glibc allows) and a trim threshold of 256 MiB: blocks under 32 MiB
//   come from the heap, and what a stage frees of them stays there for the next stage (up to 256 MiB free at the
//   heap's top), instead of each being a fresh mapping, unmapped on free. On these virtual machines a page touched
//   for the first time costs far more than one touched again (the kernel zeroes it, the host backs it), and a whole
//   job frees and allocates its arrays stage by stage: the read's soup and connectivity arrays are what the
//   projection's reuse. Measured on the 2M-triangle whole job (`perf stat -e page-faults`, 4 KB pages): 137,652 ->
//   97,296 pages first touched, wall 0.565 -> 0.51 s (medians of 8, alternating), peak 334 -> 346 MB. Larger blocks
//   stay mappings, returned on free: with every block in the heap (mmap_max=0) the job touched 89,001 pages (0.50 s),
//   but a 3M-face displace that grows its arrays kept the blocks it outgrew, 1.59 -> 2.04 GB at its peak; with the
//   32 MiB threshold it stays at 1.59 GB.
// - glibc.malloc.arena_max=1: every thread allocates from the main arena. glibc gives each other thread an arena of
//   its own (mapped heaps of 64 MB), and with hugetlb=1 those are not given huge pages: blocks a TBB worker or a
//   writer thread allocates were 4 KB pages, about 8.5 us a fault here against 0.1 ms for a whole 2 MB page warm
//   (tests/bench/bench_first_touch.cpp). Measured on the 2M-triangle whole job (`perf stat -e page-faults`): 2,350-
//   2,560 -> 1,270-1,720 faults (the OBJ writer's text blocks were most of the difference), wall 0.489 -> 0.471 s
//   (medians of 10, alternating, right after each other). Small blocks still come from each thread's own cache
//   (glibc's tcache) without the arena's lock; a machine with many cores on a job whose threads allocate much
//   would contend for it: GLIBC_TUNABLES=glibc.malloc.arena_max=N (the user's setting wins) undoes it.
// Only what the user has not set is added. TEXMAP_NO_MALLOC_TUNABLES=1 (or, as before, TEXMAP_NO_HUGEPAGES=1)
// turns this off; any failure simply continues without.
#pragma once

#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace texmap {

// GLIBC_TUNABLES with texmap's settings added to `have` (the user's value, or empty): those of its names `have` lacks,
// after it. Empty when there is nothing to add: the restarted process, which sees its own value, does not restart.
inline std::string malloc_tunables_for(const std::string& have) {
  std::string add;
  for (const char* t : {"glibc.malloc.hugetlb=1", "glibc.malloc.mmap_threshold=33554432", "glibc.malloc.trim_threshold=268435456",
                        "glibc.malloc.arena_max=1"}) {
    const std::string name(t, std::strchr(t, '=') + 1);  // "glibc.malloc.NAME="
    const size_t at = have.find(name);
    if (at == std::string::npos || (at > 0 && have[at - 1] != ':')) add += (have.empty() && add.empty() ? "" : ":") + std::string(t);
  }
  return add.empty() ? std::string() : have + add;
}

inline void reexec_with_malloc_tunables(char** argv) {
  if (std::getenv("TEXMAP_NO_MALLOC_TUNABLES") || std::getenv("TEXMAP_NO_HUGEPAGES")) return;
  const char* cur = std::getenv("GLIBC_TUNABLES");
  const std::string value = malloc_tunables_for(cur ? cur : "");
  if (value.empty()) return;  // all set (by this restart, or by the user)
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: carry on in this process.
}

}  // namespace texmap
