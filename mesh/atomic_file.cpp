#include "atomic_file.h"

#include "diagnostics.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <mutex>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <unistd.h>
#ifdef __linux__
#include <fcntl.h>
#include <sys/vfs.h>
#endif

namespace texmap {
namespace fs = std::filesystem;

// ---- Temporary files removed when the process is interrupted ----
// A job killed by SIGINT, SIGTERM or SIGHUP while writing must leave no temporary file behind. Live temporary paths
// sit in a fixed table the signal handler can walk (unlink is async-signal-safe); the handler then passes the signal
// on to the handler it replaced (the image module has its own copy of this table and chains to ours), or re-raises
// it with the default action so the exit status still says which signal ended the job.
namespace {
constexpr int kSlots = 64;
std::atomic<const char*> g_temp_paths[kSlots];
struct sigaction g_previous[3];
constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGHUP};

void on_signal(int sig) {
  for (auto& slot : g_temp_paths)
    if (const char* p = slot.load()) ::unlink(p);
  for (int i = 0; i < 3; ++i) {
    if (kSignals[i] != sig) continue;
    const struct sigaction& prev = g_previous[i];
    if (!(prev.sa_flags & SA_SIGINFO) && prev.sa_handler != SIG_DFL && prev.sa_handler != SIG_IGN) {
      prev.sa_handler(sig);
      return;
    }
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int i = 0; i < 3; ++i) {
      struct sigaction sa {};
      sa.sa_handler = on_signal;
      sigemptyset(&sa.sa_mask);
      sigaction(kSignals[i], nullptr, &g_previous[i]);
      if (!(g_previous[i].sa_flags & SA_SIGINFO) && g_previous[i].sa_handler == SIG_IGN) continue;  // nohup: keep ignoring
      sigaction(kSignals[i], &sa, nullptr);
    }
  });
}

void register_temp(const char* p) {
  install_handlers_once();
  for (auto& slot : g_temp_paths) {
    const char* expected = nullptr;
    if (slot.compare_exchange_strong(expected, p)) return;
  }
}
void unregister_temp(const char* p) {
  for (auto& slot : g_temp_paths) {
    const char* expected = p;
    if (slot.compare_exchange_strong(expected, nullptr)) return;
  }
}
}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  fs::path t(target_);
  fs::path dir = t.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw MeshError(target_, "cannot write: folder '" + dir.string() + "' does not exist");
  replaces_ = fs::exists(fs::symlink_status(t, ec));
#ifdef __linux__
  struct statfs sf {};
  constexpr decltype(sf.f_type) kExtMagic = 0xEF53;  // EXT2/3/4_SUPER_MAGIC (linux/magic.h)
  flushed_on_commit_ = replaces_ && ::statfs(dir.c_str(), &sf) == 0 && sf.f_type == kExtMagic;
#endif
  std::random_device rd;
  char tag[32];
  std::snprintf(tag, sizeof tag, "%d-%08x", static_cast<int>(getpid()), rd());
  temp_ = (dir / ("." + t.stem().string() + ".tmp-" + tag + t.extension().string())).string();
  register_temp(temp_.c_str());
}

AtomicFile::~AtomicFile() {
  unregister_temp(temp_.c_str());
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw MeshError(target_, std::string("cannot move the finished file into place: ") + std::strerror(errno));
  committed_ = true;
  unregister_temp(temp_.c_str());
}

OutFile::OutFile(const std::string& path, const std::string& display_name) : name_(display_name) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw MeshError(name_, std::string("cannot open for writing: ") + std::strerror(errno));
  std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
  fp_ = f;
}

OutFile::OutFile(const AtomicFile& af) : OutFile(af.temp_path(), af.target()) { write_behind_ = af.flushed_on_commit(); }

OutFile::~OutFile() {
  if (fp_) std::fclose(static_cast<FILE*>(fp_));
}

void OutFile::write(const void* data, size_t n) {
  FILE* f = static_cast<FILE*>(fp_);
  if (n && std::fwrite(data, 1, n, f) != n) throw MeshError(name_, std::string("write failed: ") + std::strerror(errno));
  written_ += n;
#ifdef __linux__
  if (write_behind_ && written_ - started_ >= kWriteBehind) {
    if (std::fflush(f) != 0) throw MeshError(name_, std::string("write failed: ") + std::strerror(errno));
    // (advisory: an error here is an I/O error the final fflush/fclose reports too)
    ::sync_file_range(fileno(f), static_cast<off64_t>(started_), static_cast<off64_t>(written_ - started_), SYNC_FILE_RANGE_WRITE);
    started_ = written_;
  }
#endif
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
