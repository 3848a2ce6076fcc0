#include "atomic_file.h"

#include "diagnostics.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <mutex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <unistd.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <vector>
#ifdef __linux__
#include <sys/vfs.h>
#endif

extern char** environ;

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

namespace {
std::atomic<DirectWrite> g_direct_write{DirectWrite::Auto};
}
void set_direct_write(DirectWrite mode) { g_direct_write.store(mode); }
DirectWrite direct_write() { return g_direct_write.load(); }

// ---- A replaced file freed after the job (FreeReplaced::Background) ----
namespace {
std::atomic<FreeReplaced> g_free_replaced{FreeReplaced::Now};

// The file at `target`, when it is one whose freeing is worth not waiting for, linked to `hidden`; false when it is
// not (missing, not a regular file, small, linked elsewhere too: then removing this name frees nothing) or cannot be.
bool keep_replaced(const std::string& target, const std::string& hidden) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1 || st.st_size < kFreeLaterBytes) return false;
  return ::link(target.c_str(), hidden.c_str()) == 0;
}

// The `rm` processes started and not yet reaped: each commit reaps those that have ended, so a long batch leaves no
// zombies (whatever is left at exit is the init process's).
std::mutex g_removers_mutex;
std::vector<pid_t> g_removers;
std::string g_remover = "/bin/rm";  // (under g_removers_mutex)

void reap_removers() {
  std::lock_guard<std::mutex> lock(g_removers_mutex);
  std::vector<pid_t> left;
  for (pid_t pid : g_removers)
    if (::waitpid(pid, nullptr, WNOHANG) == 0) left.push_back(pid);
  g_removers.swap(left);
}

// Starts `rm -f -- path` without waiting for it (why not a thread: it would hold the job's exit until it ends; why
// rm and not a fork of this process: a fork copies the job's page tables and marks its memory copy-on-write, and the
// job may still be working). False when it could not be started.
bool remove_in_background(const std::string& path) {
  reap_removers();
  posix_spawn_file_actions_t fa;
  posix_spawnattr_t attr;
  if (posix_spawn_file_actions_init(&fa) != 0) return false;
  if (posix_spawnattr_init(&attr) != 0) {
    posix_spawn_file_actions_destroy(&fa);
    return false;
  }
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&defaults, s);
  bool ok = posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0) == 0 &&
            posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0) == 0 &&
            posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0) == 0 &&
            posix_spawn_file_actions_addclosefrom_np(&fa, 3) == 0 &&
            posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSID | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF) == 0 &&
            posix_spawnattr_setsigmask(&attr, &none) == 0 && posix_spawnattr_setsigdefault(&attr, &defaults) == 0;
  pid_t pid = -1;
  if (ok) {
    std::string program;
    {
      std::lock_guard<std::mutex> lock(g_removers_mutex);
      program = g_remover;
    }
    std::string a0 = program, a1 = "-f", a2 = "--", a3 = path;
    char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
    ok = posix_spawn(&pid, program.c_str(), &fa, &attr, argv, environ) == 0;
  }
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (ok) {
    std::lock_guard<std::mutex> lock(g_removers_mutex);
    g_removers.push_back(pid);
  }
  return ok;
}
}  // namespace

void set_free_replaced(FreeReplaced mode) { g_free_replaced.store(mode); }
FreeReplaced free_replaced() { return g_free_replaced.load(); }
void set_remover(const std::string& program) {
  std::lock_guard<std::mutex> lock(g_removers_mutex);
  g_remover = program;
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  fs::path t(target_);
  fs::path dir = t.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw MeshError(target_, "cannot write: folder '" + dir.string() + "' does not exist");
  replaces_ = fs::exists(fs::symlink_status(t, ec));
#ifdef __linux__
  struct statfs sf {};
  const bool known = ::statfs(dir.c_str(), &sf) == 0;
  // (linux/magic.h: EXT2/3/4_SUPER_MAGIC, XFS_SUPER_MAGIC, BTRFS_SUPER_MAGIC)
  constexpr decltype(sf.f_type) kExtMagic = 0xEF53, kXfsMagic = 0x58465342, kBtrfsMagic = static_cast<decltype(sf.f_type)>(0x9123683E);
  const bool ext = known && sf.f_type == kExtMagic;
  flushed_on_commit_ = replaces_ && ext;
  const DirectWrite mode = direct_write();
  direct_ok_ = mode == DirectWrite::On || (mode == DirectWrite::Auto && (ext || (known && (sf.f_type == kXfsMagic || sf.f_type == kBtrfsMagic))));
#endif
  std::random_device rd;
  char tag[32];
  std::snprintf(tag, sizeof tag, "%d-%08x", static_cast<int>(getpid()), rd());
  tag_ = tag;
  temp_ = (dir / ("." + t.stem().string() + ".tmp-" + tag + t.extension().string())).string();
  register_temp(temp_.c_str());
}

AtomicFile::~AtomicFile() {
  unregister_temp(temp_.c_str());
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  // (FreeReplaced::Background: the file replaced keeps a hidden name until the rename is done; an interrupt in between
  // removes that name as it does the temporary file, the target still the old file.)
  std::string hidden;
  if (replaces_ && free_replaced() == FreeReplaced::Background) {
    const fs::path t(target_);
    hidden = (t.parent_path() / ("." + t.stem().string() + ".old-" + tag_ + t.extension().string())).string();
    if (keep_replaced(target_, hidden)) register_temp(hidden.c_str());
    else hidden.clear();
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int e = errno;
    if (!hidden.empty()) ::unlink(hidden.c_str()), unregister_temp(hidden.c_str());
    throw MeshError(target_, std::string("cannot move the finished file into place: ") + std::strerror(e));
  }
  committed_ = true;
  unregister_temp(temp_.c_str());
  if (!hidden.empty()) {
    unregister_temp(hidden.c_str());
    if (!remove_in_background(hidden)) ::unlink(hidden.c_str());
  }
}

namespace {
constexpr size_t kDirectAlign = 4096;  // buffer address, offsets and lengths of direct writes: any block device's
                                       // logical block (512 or 4096 bytes) divides it
// Why at most 128 KB a write through the page cache: in the whole-job bench's conditions (right after Blender freed
// 2 GB), the 190 MB OBJ's write stage took 0.207 s in glibc stdio's writes (4 KB to 176 KB) and 0.363 s in 1 MB ones
// (medians of 4; dd: 184 MB in 4 MB writes 0.17-0.31 s, in 1 MB, 256 KB or 128 KB ones 0.03 s). The likely cause:
// Linux (6.18, ext4) fills a write with page-cache folios as large as the write, and large free blocks are the memory
// the guest has handed back to its host, cold (tests/bench/bench_first_touch.cpp). 64 KB to 256 KB measured alike.
constexpr size_t kCachedWrite = size_t(128) << 10;
[[noreturn]] void write_failed(const std::string& name, int err) {
  throw MeshError(name, std::string("write failed: ") + std::strerror(err));
}
}  // namespace

OutFile::OutFile(const std::string& path, const std::string& display_name) : name_(display_name) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw MeshError(name_, std::string("cannot open for writing: ") + std::strerror(errno));
  buf_ = static_cast<char*>(std::aligned_alloc(kDirectAlign, kBufferBytes));
  if (!buf_) {
    ::close(fd_);
    throw MeshError(name_, "cannot open for writing: out of memory");
  }
}

OutFile::OutFile(const AtomicFile& af) : OutFile(af.temp_path(), af.target()) {
  write_behind_ = af.flushed_on_commit();
  may_direct_ = af.direct_ok();
}

OutFile::~OutFile() {
  if (fd_ >= 0) ::close(fd_);
  std::free(buf_);
}

void OutFile::write(const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  // (through the page cache, written every kCachedWrite bytes)
  const size_t flush_at = may_direct_ ? kBufferBytes : kCachedWrite;
  while (n) {
    const size_t k = std::min(n, flush_at - used_);
    std::memcpy(buf_ + used_, p, k);
    used_ += k, p += k, n -= k;
    if (used_ == flush_at) flush_buffer();
  }
}

void OutFile::flush_buffer() {
#ifdef __linux__
  // Direct from the first full buffer on (written_ is then a multiple of kBufferBytes: aligned); the last, partial
  // buffer goes through the page cache (its length is not aligned).
  const bool whole = used_ == kBufferBytes;
  if (may_direct_ && whole != direct_) {
    const int flags = ::fcntl(fd_, F_GETFL);
    if (flags < 0 || ::fcntl(fd_, F_SETFL, whole ? flags | O_DIRECT : flags & ~O_DIRECT) != 0) {
      if (whole) may_direct_ = false;  // refused: through the page cache from here on
      else write_failed(name_, errno);
    } else {
      direct_ = whole;
    }
  }
#endif
  size_t at = 0;
  while (at < used_) {
    // Through the page cache, at most kCachedWrite bytes a call: see there.
    const ssize_t r = ::write(fd_, buf_ + at, direct_ ? used_ - at : std::min(used_ - at, kCachedWrite));
    if (r < 0 && errno == EINTR) continue;
#ifdef __linux__
    if (r < 0 && errno == EINVAL && direct_) {  // the filesystem takes the flag but not the write: page cache
      const int flags = ::fcntl(fd_, F_GETFL);
      if (flags < 0 || ::fcntl(fd_, F_SETFL, flags & ~O_DIRECT) != 0) write_failed(name_, errno);
      direct_ = may_direct_ = false;
      continue;
    }
#endif
    if (r < 0) write_failed(name_, errno);
    if (r == 0) write_failed(name_, ENOSPC);
    wrote_direct_ |= direct_;
    at += static_cast<size_t>(r);
  }
  written_ += used_;
  used_ = 0;
#ifdef __linux__
  if (direct_) {
    started_ = written_;  // (on the disk already)
  } else if (write_behind_ && written_ - started_ >= kWriteBehind) {
    // (advisory: an error here is an I/O error the final close reports too)
    ::sync_file_range(fd_, static_cast<off64_t>(started_), static_cast<off64_t>(written_ - started_), SYNC_FILE_RANGE_WRITE);
    started_ = written_;
  }
#endif
}

void OutFile::close() {
  if (fd_ < 0) return;
  if (used_) flush_buffer();  // (throws with fd_ open: the destructor closes it)
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) write_failed(name_, errno);
}

}  // namespace texmap
