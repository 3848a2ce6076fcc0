// AtomicFile::commit over an existing file with FreeReplaced::Background (atomic_file.h): the target holds the new
// bytes as soon as commit returns; a large replaced file is then still there under one hidden name in its folder
// (seen while the remover, a script that waits for the test's signal, waits), and is removed by that child process,
// reaped here with status 0, after which the old inode (held open by the test) has no name left and the folder holds
// only the target; the same with the real /bin/rm. Not deferred, checked by the same oracles (no child, the old
// inode's link count at once): FreeReplaced::Now, a small file, a file with a second hard link (which keeps the old
// bytes).
#include "mesh/atomic_file.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

namespace texmap {
namespace {
namespace fs = std::filesystem;

std::string read_all(const fs::path& p) { return test::read_text(p.string()); }
void write_raw(const fs::path& p, const std::string& bytes) { test::write_text(p.string(), bytes); }

struct Scratch {
  test::TempDir temp;
  fs::path dir = temp.path();
};

struct RestoreFreeReplaced {
  ~RestoreFreeReplaced() { set_free_replaced(FreeReplaced::Now), set_remover("/bin/rm"); }
};

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
  return v;
}

// Replaces `target` (which holds `old_bytes`) with `new_bytes` through an AtomicFile, holding the old file open.
// Returns the old inode's link count right after commit and, through `child`, whether a child process was started for
// it (its pid reaped here, its exit status 0) and the link count after it ended.
struct Replaced {
  nlink_t links_at_commit = 0, links_after_child = 0;
  bool child = false;
  int child_status = -1;
  std::vector<std::string> names_at_commit;  // the folder's entries right after commit
};
// go: when not empty, a file to create once the folder is listed (what the waiting remover waits for).
Replaced replace(const fs::path& target, const std::string& new_bytes, const std::string& old_bytes, const fs::path& go = {}) {
  Replaced r;
  const int old_fd = ::open(target.c_str(), O_RDONLY);
  EXPECT_GE(old_fd, 0);
  {
    AtomicFile af(target.string());
    EXPECT_TRUE(af.replaces());
    OutFile out(af);
    out.write(new_bytes);
    out.close();
    af.commit();
    struct stat st {};
    EXPECT_EQ(::fstat(old_fd, &st), 0);
    r.links_at_commit = st.st_nlink;
    r.names_at_commit = names_in(target.parent_path());
  }
  if (!go.empty()) write_raw(go, "");
  EXPECT_TRUE(read_all(target) == new_bytes);  // in place when commit returned, whatever the child does
  int status = 0;
  const pid_t pid = ::waitpid(-1, &status, 0);  // the remover, if one was started (ECHILD: none)
  r.child = pid > 0;
  if (pid < 0) {
    EXPECT_EQ(errno, ECHILD);
  }
  r.child_status = r.child && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  struct stat st {};
  EXPECT_EQ(::fstat(old_fd, &st), 0);
  r.links_after_child = st.st_nlink;
  // The old file's bytes were never touched, only its names removed.
  std::string back(old_bytes.size(), '\0');
  EXPECT_EQ(::pread(old_fd, back.data(), back.size(), 0), static_cast<ssize_t>(back.size()));
  EXPECT_TRUE(back == old_bytes);
  ::close(old_fd);
  return r;
}

TEST(AtomicFile, ALargeReplacedFileIsRemovedByAChildProcessAfterTheNewOneIsInPlace) {
  const Scratch scratch;
  const RestoreFreeReplaced restore;
  set_free_replaced(FreeReplaced::Background);
  const fs::path work = scratch.dir / "out";
  fs::create_directories(work);
  const fs::path target = work / "big.obj";
  const std::string old_bytes(static_cast<size_t>(kFreeLaterBytes) + 4097, 'o');
  // A remover that waits (up to 20 s) for the test's go file, then does what rm does.
  const fs::path remover = scratch.dir / "waiting_rm.sh", go = scratch.dir / "waiting_rm.sh.go";
  write_raw(remover, "#!/bin/sh\nn=0\nwhile [ ! -e \"$0.go\" ] && [ $n -lt 2000 ]; do sleep 0.01; n=$((n+1)); done\nexec /bin/rm \"$@\"\n");
  fs::permissions(remover, fs::perms::owner_all);
  set_remover(remover.string());
  write_raw(target, old_bytes);
  Replaced r = replace(target, std::string(1000, 'n'), old_bytes, go);
  EXPECT_EQ(r.links_at_commit, 1u);  // not freed by commit: kept by a hidden name beside the target
  ASSERT_EQ(r.names_at_commit.size(), 2u);
  const std::string hidden = r.names_at_commit[0] == "big.obj" ? r.names_at_commit[1] : r.names_at_commit[0];
  EXPECT_EQ(hidden.rfind(".big.old-", 0), 0u) << hidden;
  EXPECT_EQ(hidden.substr(hidden.size() - 4), ".obj") << hidden;
  EXPECT_TRUE(r.child);
  EXPECT_EQ(r.child_status, 0);
  EXPECT_EQ(r.links_after_child, 0u);  // freed by the child: no name left
  EXPECT_EQ(names_in(work), std::vector<std::string>{"big.obj"});  // no hidden or temporary file left

  // The real rm, the same way (it may be done before the folder is listed).
  set_remover("/bin/rm");
  write_raw(target, old_bytes);
  r = replace(target, std::string(999, 'm'), old_bytes);
  EXPECT_TRUE(r.child);
  EXPECT_EQ(r.child_status, 0);
  EXPECT_LE(r.links_at_commit, 1u);
  EXPECT_EQ(r.links_after_child, 0u);
  EXPECT_EQ(names_in(work), std::vector<std::string>{"big.obj"});
}

TEST(AtomicFile, NowSmallFilesAndFilesWithAnotherLinkAreReplacedWithoutAChild) {
  const Scratch scratch;
  const RestoreFreeReplaced restore;
  const std::string large(static_cast<size_t>(kFreeLaterBytes), 'o'), small(static_cast<size_t>(kFreeLaterBytes) - 1, 's');
  const fs::path target = scratch.dir / "out.ply";

  set_free_replaced(FreeReplaced::Now);
  write_raw(target, large);
  Replaced r = replace(target, "new", large);
  EXPECT_FALSE(r.child);
  EXPECT_EQ(r.links_at_commit, 0u);  // freed by commit itself

  set_free_replaced(FreeReplaced::Background);
  write_raw(target, small);
  r = replace(target, "new", small);
  EXPECT_FALSE(r.child);
  EXPECT_EQ(r.links_at_commit, 0u);

  // A second name: removing this one would free nothing, so nothing is deferred; the other name keeps the old bytes.
  write_raw(target, large);
  const fs::path other = scratch.dir / "kept.ply";
  fs::create_hard_link(target, other);
  r = replace(target, "new", large);
  EXPECT_FALSE(r.child);
  EXPECT_EQ(r.links_at_commit, 1u);
  EXPECT_TRUE(read_all(other) == large);
  fs::remove(other);
  EXPECT_EQ(names_in(scratch.dir), std::vector<std::string>{"out.ply"});
}

}  // namespace
}  // namespace texmap
