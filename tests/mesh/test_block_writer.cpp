// write_blocks and BlockWriter (block_writer.h) against a serial writer of the same text (one run, and runs one
// after another through one writer), on one thread (no writing thread) and on
// several (windows written from a thread of their own while the next is formatted); a write error raised on that
// thread reaches the caller naming the file; AtomicFile knows whether it replaces a file, and OutFile's write-behind
// over an existing file leaves exactly the bytes written; large files go past the page cache (checked with mincore)
// only where the mode and the filesystem allow it, with the same bytes.
#include "mesh/atomic_file.h"
#include "mesh/block_writer.h"
#include "mesh/diagnostics.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace texmap {
namespace {
namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Item i's text: a line whose length varies with i (blocks of different sizes).
std::string item(size_t i) { return std::to_string(i * 7919 % 1000003) + std::string(i % 13, 'x') + "\n"; }

// This process's scratch directory, removed with whatever is left in it when the test ends (ctest runs each test in
// a process of its own, so a directory left behind by one is never cleaned by another).
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("texmap_block_writer_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path operator()(const std::string& name) const { return dir / name; }
};

TEST(BlockWriter, SameBytesAsASerialWriterOnAnyThreadCount) {
  const Scratch scratch;
  const size_t n = 300001, block = 1000;  // 301 blocks: ten windows of 32, the last one short
  std::string expected;
  for (size_t i = 0; i < n; ++i) expected += item(i);
  for (int threads : {1, 2, 4}) {
    const fs::path p = scratch("blocks" + std::to_string(threads) + ".txt");
    tbb::task_arena arena(threads);
    arena.execute([&] {
      OutFile out(p.string(), p.string());
      out.write("head\n", 5);
      write_blocks(out, n, [](size_t b, size_t e, TextBlock& t) {
        for (size_t i = b; i < e; ++i) t.append(item(i));
      }, block);
      out.write("tail\n", 5);
      out.close();
    });
    EXPECT_EQ(read_all(p), "head\n" + expected + "tail\n") << threads << " threads";
    fs::remove(p);
  }
}

TEST(BlockWriter, RunsAfterOneAnotherKeepTheirOrderWhileTheWritingThreadCarriesOver) {
  const Scratch scratch;
  // Runs of 0, 1, 31, 32, 33 and 301 blocks, each run's items tagged with its run: one writer for all, so a run's
  // first window is formatted while the last window of the run before is still being written, into the other
  // window's buffers (a window reusing the buffers still being written would show as wrong or missing text).
  const size_t block = 100;
  const std::vector<size_t> runs{0, 100, 3100, 3200, 3300, 30100, 7};
  std::string expected = "head\n";
  for (size_t r = 0; r < runs.size(); ++r)
    for (size_t i = 0; i < runs[r]; ++i) expected += std::to_string(r) + ":" + item(i);
  expected += "tail\n";
  for (int threads : {1, 2, 4}) {
    const fs::path p = scratch("runs" + std::to_string(threads) + ".txt");
    tbb::task_arena arena(threads);
    arena.execute([&] {
      OutFile out(p.string(), p.string());
      out.write("head\n", 5);
      BlockWriter w(out);
      for (size_t r = 0; r < runs.size(); ++r)
        w.blocks(runs[r], [r](size_t b, size_t e, TextBlock& t) {
          for (size_t i = b; i < e; ++i) t.append(std::to_string(r) + ":" + item(i));
        }, block);
      w.finish();
      out.write("tail\n", 5);
      out.close();
    });
    EXPECT_EQ(read_all(p), expected) << threads << " threads";
    fs::remove(p);
  }
}

TEST(BlockWriter, AWriteErrorOnTheWritingThreadReachesTheCallerNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  tbb::task_arena arena(2);
  arena.execute([&] {
    OutFile out("/dev/full", "model.obj");
    try {
      // 40 MB of text: far past stdio's 1 MB buffer, so the writes fail while blocks are still being formatted.
      write_blocks(out, 4000, [](size_t b, size_t e, TextBlock& t) {
        for (size_t i = b; i < e; ++i) t.append(std::string(10000, 'v'));
      }, 10);
      FAIL() << "no error from a full device";
    } catch (const MeshError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("model.obj"), std::string::npos) << m;
      EXPECT_NE(m.find("write failed"), std::string::npos) << m;
    }
  });
}

// The filesystem type of the mount holding `dir`, from /proc/self/mounts (the longest mount point that contains it):
// a second way to the answer AtomicFile gets from statfs.
std::string mount_type(const fs::path& dir) {
  std::ifstream in("/proc/self/mounts");
  const std::string path = fs::canonical(dir).string();
  std::string device, point, type, rest, best_type;
  size_t best = 0;
  while (in >> device >> point >> type && std::getline(in, rest)) {
    const bool inside = path == point || (path.rfind(point, 0) == 0 && (point == "/" || path[point.size()] == '/'));
    if (inside && point.size() >= best) best = point.size(), best_type = type;
  }
  return best_type;
}

TEST(BlockWriter, OnlyAReplacedFileOnExtIsFlushedOnCommit) {
  if (!fs::exists("/proc/self/mounts")) GTEST_SKIP() << "no /proc/self/mounts";
  for (const fs::path& dir : {fs::temp_directory_path(), fs::path("/dev/shm")}) {
    if (!fs::is_directory(dir)) continue;
    const fs::path p = dir / ("texmap_flush_" + std::to_string(::getpid()) + ".txt");
    fs::remove(p);
    {
      AtomicFile fresh(p.string());
      EXPECT_FALSE(fresh.flushed_on_commit()) << dir;  // a new file: never
      OutFile(fresh).close();
      fresh.commit();
    }
    const std::string type = mount_type(dir);
    AtomicFile again(p.string());
    EXPECT_EQ(again.flushed_on_commit(), type == "ext4" || type == "ext3" || type == "ext2") << dir << " is " << type;
    fs::remove(p);
  }
}

TEST(BlockWriter, WriteBehindOverAnExistingFileKeepsEveryByte) {
  const Scratch scratch;
  const fs::path p = scratch("replaced.bin");
  fs::remove(p);
  {
    AtomicFile fresh(p.string());
    EXPECT_FALSE(fresh.replaces());
    OutFile out(fresh);
    out.write("old\n", 4);
    out.close();
    fresh.commit();
  }
  AtomicFile af(p.string());
  EXPECT_TRUE(af.replaces());
  // 20 MB in pieces of uneven sizes: the writeback is started at least twice, at offsets no piece ends on.
  std::string expected;
  {
    OutFile out(af);
    for (size_t i = 0; expected.size() < (size_t(20) << 20); ++i) {
      const std::string piece = std::string(100000 + i * 37 % 5000, static_cast<char>('a' + i % 26)) + "\n";
      out.write(piece);
      expected += piece;
    }
    out.close();
  }
  EXPECT_EQ(read_all(p), "old\n");  // not replaced before commit
  af.commit();
  EXPECT_EQ(read_all(p), expected);
}


// Whether the folder's filesystem takes a direct write at all: an aligned 4 KB write through open(O_DIRECT), the
// second way to the answer OutFile finds by trying.
bool takes_direct_writes(const fs::path& dir) {
  const fs::path p = dir / ("texmap_probe_" + std::to_string(::getpid()));
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_DIRECT, 0600);
  bool ok = false;
  if (fd >= 0) {
    void* b = std::aligned_alloc(4096, 4096);
    std::memset(b, 'x', 4096);
    ok = ::write(fd, b, 4096) == 4096;
    std::free(b);
    ::close(fd);
  }
  fs::remove(p);
  return ok;
}

// Per 4 KB page of the file: whether the page cache holds it (mincore of a mapping; reads nothing).
std::vector<unsigned char> cached_pages(const fs::path& p) {
  const size_t size = fs::file_size(p);
  const int fd = ::open(p.c_str(), O_RDONLY);
  void* m = ::mmap(nullptr, size, PROT_READ, MAP_SHARED, fd, 0);
  ::close(fd);
  const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> v((size + page - 1) / page);
  if (m == MAP_FAILED || ::mincore(m, size, v.data()) != 0) v.clear();
  if (m != MAP_FAILED) ::munmap(m, size);
  for (auto& c : v) c &= 1;
  return v;
}

struct RestoreDirectWrite {
  ~RestoreDirectWrite() { set_direct_write(DirectWrite::Auto); }
};

TEST(OutFile, LargeFilesGoPastThePageCacheOnlyWhereAllowedWithTheSameBytes) {
  const Scratch scratch;
  const RestoreDirectWrite restore;
  const bool can = takes_direct_writes(scratch.dir);
  const size_t buf = OutFile::kBufferBytes;
  for (DirectWrite mode : {DirectWrite::On, DirectWrite::Off})
    for (size_t size : {buf / 4, buf, buf + 1, 3 * buf - 7}) {
      set_direct_write(mode);
      const fs::path p = scratch("big.bin");
      std::string expected;
      bool direct = false;
      {
        AtomicFile af(p.string());
        OutFile out(af);
        // pieces of uneven sizes, some longer than the buffer, none ending on its boundary
        for (size_t i = 0; expected.size() < size; ++i) {
          const size_t k = std::min(size - expected.size(), i % 3 == 2 ? buf + 12345 : 70001 + i * 37 % 5000);
          const std::string piece(k, static_cast<char>('a' + i % 26));
          out.write(piece);
          expected += piece;
        }
        out.close();
        direct = out.wrote_direct();
        af.commit();
      }
      const std::string what = std::string(mode == DirectWrite::On ? "on" : "off") + ", " + std::to_string(size) + " bytes";
      // Direct: every whole buffer (none in a file smaller than one), where the filesystem takes it.
      const size_t whole = size / buf * buf;
      EXPECT_EQ(direct, mode == DirectWrite::On && can && whole > 0) << what;
      const std::vector<unsigned char> cached = cached_pages(p);
      ASSERT_FALSE(cached.empty()) << what;
      const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
      size_t cached_in_whole = 0, cached_after = 0;
      for (size_t i = 0; i < cached.size(); ++i) (i * page < (direct ? whole : 0) ? cached_in_whole : cached_after) += cached[i];
      EXPECT_EQ(cached_in_whole, 0u) << what;  // written direct: not in the page cache
      EXPECT_EQ(cached_after, cached.size() - (direct ? whole / page : 0)) << what;  // written through it: all there
      EXPECT_TRUE(read_all(p) == expected) << what;
      fs::remove(p);
    }
}

TEST(OutFile, AutoWritesDirectOnLocalDiskFilesystemsOnly) {
  if (!fs::exists("/proc/self/mounts")) GTEST_SKIP() << "no /proc/self/mounts";
  const RestoreDirectWrite restore;
  for (const fs::path& dir : {fs::temp_directory_path(), fs::path("/dev/shm")}) {
    if (!fs::is_directory(dir)) continue;
    const std::string type = mount_type(dir);
    const fs::path p = dir / ("texmap_auto_" + std::to_string(::getpid()) + ".bin");
    for (DirectWrite mode : {DirectWrite::Auto, DirectWrite::On, DirectWrite::Off}) {
      set_direct_write(mode);
      AtomicFile af(p.string());
      const bool local_disk = type == "ext4" || type == "ext3" || type == "ext2" || type == "xfs" || type == "btrfs";
      EXPECT_EQ(af.direct_ok(), mode == DirectWrite::On || (mode == DirectWrite::Auto && local_disk)) << dir << " is " << type;
    }
  }
}

}  // namespace
}  // namespace texmap
