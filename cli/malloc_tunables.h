// glibc's malloc tuned for one large job, set in GLIBC_TUNABLES before the process starts (glibc reads its tunables
// only at start; where, below):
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
//
// Where it is set: the installed `texmap` is a small launcher (cli/launcher.cpp, C library only) that sets the value
// and starts the command line itself (texmap-core) in one exec. The command line restarts itself (below) only when
// started some other way, e.g. texmap-core run directly. Why the launcher: the restart loaded texmap's 14 shared
// libraries twice, and `texmap --version` took 17.5 ms against 10.0 ms without the restart (medians of 30).
#pragma once

#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace texmap {

// GLIBC_TUNABLES with texmap's settings added to `have` (the user's value, or ""), into out (cap bytes, with its NUL):
// those of its names `have` lacks, after it. False when there is nothing to add (the restarted process, which sees
// its own value, does not restart) or the value does not fit. (C strings only: the launcher links no C++ library.)
inline bool malloc_tunables_into(const char* have, char* out, size_t cap) {
  static const char* const kSettings[] = {"glibc.malloc.hugetlb=1", "glibc.malloc.mmap_threshold=33554432",
                                          "glibc.malloc.trim_threshold=268435456", "glibc.malloc.arena_max=1"};
  const size_t have_len = std::strlen(have);
  if (have_len + 1 > cap) return false;
  std::memcpy(out, have, have_len + 1);
  size_t len = have_len;
  bool added = false;
  for (const char* t : kSettings) {
    const size_t name_len = static_cast<size_t>(std::strchr(t, '=') + 1 - t);  // "glibc.malloc.NAME="
    bool set = false;
    for (const char* at = have; (at = std::strstr(at, "glibc.malloc.")) != nullptr; ++at)
      if ((at == have || at[-1] == ':') && std::strncmp(at, t, name_len) == 0) set = true;
    if (set) continue;
    const size_t t_len = std::strlen(t), sep = len > 0 ? 1 : 0;
    if (len + sep + t_len + 1 > cap) return false;
    if (sep) out[len++] = ':';
    std::memcpy(out + len, t, t_len + 1);
    len += t_len;
    added = true;
  }
  return added;
}

// The same as a string; empty when there is nothing to add.
inline std::string malloc_tunables_for(const std::string& have) {
  std::string out(have.size() + 256, '\0');
  if (!malloc_tunables_into(have.c_str(), out.data(), out.size())) return std::string();
  out.resize(std::strlen(out.c_str()));
  return out;
}

// Sets GLIBC_TUNABLES for a process about to start (the launcher) or restarting itself; false when nothing is to be set
// (turned off, all set already, or no room).
inline bool set_malloc_tunables() {
  if (std::getenv("TEXMAP_NO_MALLOC_TUNABLES") || std::getenv("TEXMAP_NO_HUGEPAGES")) return false;
  const char* cur = std::getenv("GLIBC_TUNABLES");
  char value[4096];
  if (!malloc_tunables_into(cur ? cur : "", value, sizeof value)) return false;
  return setenv("GLIBC_TUNABLES", value, 1) == 0;
}

inline void reexec_with_malloc_tunables(char** argv) {
  if (!set_malloc_tunables()) return;  // all set (by the launcher, this restart, or the user)
  execv("/proc/self/exe", argv);
  // exec failed: carry on in this process.
}

}  // namespace texmap
