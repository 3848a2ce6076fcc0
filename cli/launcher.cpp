// texmap: the command's launcher. Sets glibc's malloc tunables (malloc_tunables.h) and starts the command line itself,
// texmap-core, with the same arguments, in one exec: next to this file (the build tree), else where the install puts
// it (TEXMAP_CORE_FROM_BIN: libexec/texmap, relative to bin). C library only, so that it starts in well under a
// millisecond where texmap-core, with its 14 shared libraries, takes about 8.
#include "malloc_tunables.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

#ifndef TEXMAP_CORE_FROM_BIN
#define TEXMAP_CORE_FROM_BIN "../libexec/texmap/texmap-core"
#endif

int main(int argc, char** argv) {
  (void)argc;
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self);
  if (n <= 0 || static_cast<size_t>(n) >= sizeof self) {
    std::fprintf(stderr, "texmap: cannot find its own file (/proc/self/exe): %s\n", std::strerror(errno));
    return 1;
  }
  self[n] = '\0';
  *(std::strrchr(self, '/') + 1) = '\0';  // the folder, with its '/'
  texmap::set_malloc_tunables();
  char path[2][4200];
  std::snprintf(path[0], sizeof path[0], "%stexmap-core", self);
  std::snprintf(path[1], sizeof path[1], "%s%s", self, TEXMAP_CORE_FROM_BIN);
  int err = 0;
  for (const char* p : path) {
    execv(p, argv);
    if (errno != ENOENT || err == 0) err = errno;
  }
  std::fprintf(stderr, "texmap: cannot start the command line (%s or %s): %s\n", path[0], path[1], std::strerror(err));
  return 1;
}
