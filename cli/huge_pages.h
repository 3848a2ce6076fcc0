// Large meshes spend much of their time in first-touch page faults (measured: 30% of a 2M-triangle read, 4x the
// mapping's own time). glibc's malloc backs its arenas with transparent huge pages only when the process starts
// with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, so main() re-executes itself once with it set. Set
// TEXMAP_NO_HUGEPAGES=1 to turn this off; any failure simply continues without.
#pragma once

#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

namespace texmap {

inline void reexec_with_huge_pages(char** argv) {
  if (std::getenv("TEXMAP_NO_HUGEPAGES")) return;
  const char* cur = std::getenv("GLIBC_TUNABLES");
  if (cur && std::strstr(cur, "glibc.malloc.hugetlb")) return;  // already set (by us or the user)
  std::string value = cur && *cur ? std::string(cur) + ":glibc.malloc.hugetlb=1" : "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed: carry on in this process.
}

}  // namespace texmap
