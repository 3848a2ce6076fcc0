#include "atomic_file.h"

#include "diagnostics.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <unistd.h>

namespace texmap {
namespace fs = std::filesystem;

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  fs::path t(target_);
  fs::path dir = t.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw MeshError(target_, "cannot write: folder '" + dir.string() + "' does not exist");
  std::random_device rd;
  char tag[32];
  std::snprintf(tag, sizeof tag, "%d-%08x", static_cast<int>(getpid()), rd());
  temp_ = (dir / ("." + t.stem().string() + ".tmp-" + tag + t.extension().string())).string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw MeshError(target_, std::string("cannot move the finished file into place: ") + std::strerror(errno));
  committed_ = true;
}

OutFile::OutFile(const std::string& path, const std::string& display_name) : name_(display_name) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw MeshError(name_, std::string("cannot open for writing: ") + std::strerror(errno));
  std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
  fp_ = f;
}

OutFile::~OutFile() {
  if (fp_) std::fclose(static_cast<FILE*>(fp_));
}

void OutFile::write(const void* data, size_t n) {
  if (n && std::fwrite(data, 1, n, static_cast<FILE*>(fp_)) != n)
    throw MeshError(name_, std::string("write failed: ") + std::strerror(errno));
}

void OutFile::close() {
  FILE* f = static_cast<FILE*>(fp_);
  fp_ = nullptr;
  if (std::fflush(f) != 0 || std::ferror(f)) {
    std::fclose(f);
    throw MeshError(name_, std::string("write failed: ") + std::strerror(errno));
  }
  if (std::fclose(f) != 0) throw MeshError(name_, std::string("write failed: ") + std::strerror(errno));
}

}  // namespace texmap
