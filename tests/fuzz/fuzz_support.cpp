#include "fuzz_target.h"

#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <map>
#include <unistd.h>

namespace texmap::fuzz {

std::map<std::string, TargetFn>& registry() {
  static std::map<std::string, TargetFn> r;
  return r;
}

Registrar::Registrar(const char* name, TargetFn fn) { registry()[name] = fn; }

static std::string scratch_dir() {
  if (const char* t = std::getenv("TEXMAP_FUZZ_SCRATCH")) return t;
  if (access("/dev/shm", W_OK) == 0) return "/dev/shm";
  const char* t = std::getenv("TMPDIR");
  return t ? t : "/tmp";
}

std::string scratch_path(const std::string& tag, const std::string& ext) {
  return scratch_dir() + "/texmap-fuzz-" + std::to_string(getpid()) + "-" + tag + ext;
}

std::string scratch_file(const uint8_t* data, size_t size, const std::string& ext) {
  const std::string path = scratch_path("in", ext);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) finding("cannot create the scratch file " + path);
  size_t done = 0;
  while (done < size) {
    const ssize_t w = ::write(fd, data + done, size - done);
    if (w <= 0) finding("cannot write the scratch file " + path);
    done += static_cast<size_t>(w);
  }
  ::close(fd);
  return path;
}

void finding(const std::string& what) {
  std::fprintf(stderr, "texmap fuzz finding: %s\n", what.c_str());
  std::abort();
}

}  // namespace texmap::fuzz
