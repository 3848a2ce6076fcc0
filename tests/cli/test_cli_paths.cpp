// Every path a command writes is checked against every path it reads and every other output before any work:
// a collision is a usage error (exit 2) naming both options, and the input's bytes are unchanged. Outputs that cannot
// be written (no folder, a folder, a format that cannot hold the result) fail at once. A job killed while writing
// leaves no file at its target and no temporary file beside it.
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

struct Fixture {
  test::TempDir d;
  std::string in = d.file("IN.off"), map = d.file("M.png");
  std::string in_bytes, map_bytes;
  Fixture() {
    std::filesystem::copy_file(kData + "/torus.off", in);
    // A height map written by texmap itself (from a tiny mesh's preview: any valid PNG will do).
    EXPECT_EQ(test::run(TEXMAP_BINARY, "preview " + in + " -o " + map + " --size 32x32").exit_code, 0);
    in_bytes = test::read_text(in);
    map_bytes = test::read_text(map);
  }
  // Exit 2, both options named, nothing written, the inputs unchanged.
  void expect_collision(const std::string& args, const std::string& opt_a, const std::string& opt_b) {
    const auto r = test::run(TEXMAP_BINARY, args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(opt_a), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(opt_b), std::string::npos) << r.err;
    EXPECT_EQ(test::read_text(in), in_bytes) << "the input mesh was changed by: " << args;
    EXPECT_EQ(test::read_text(map), map_bytes) << "the map was changed by: " << args;
    EXPECT_FALSE(test::file_exists(d.file("y.obj"))) << args;
  }
};

TEST(CliPaths, OutputsNeverReplaceInputs) {
  Fixture f;
  const std::string y = f.d.file("y.obj");
  f.expect_collision("project " + f.in + " -o " + y + " --onto sphere --report " + f.in, "--report", "input");
  f.expect_collision("info " + f.in + " --json " + f.in, "--json", "mesh");
  f.expect_collision("convert " + f.in + " " + f.d.file("y.ply") + " --report " + f.in, "--report", "input");
  f.expect_collision("bump " + f.in + " -o " + y + " --onto sphere --map " + f.map + " --normal-map " + f.map + " --size 16",
                     "--normal-map", "--map");
  f.expect_collision("displace " + f.in + " -o " + y + " --onto sphere --map " + f.map + " --preview " + f.map,
                     "--preview", "--map");
  f.expect_collision("envmap " + f.in + " -o " + y + " --eye 0,0,5 --map " + f.map + " --report " + f.map, "--report", "--map");
  f.expect_collision("project " + f.in + " -o " + f.in + " --onto sphere", "-o", "--in-place");
  // The same file under another name (a symbolic link) is still the same file.
  std::filesystem::create_symlink(f.in, f.d.file("link.off"));
  f.expect_collision("project " + f.in + " -o " + y + " --onto sphere --report " + f.d.file("link.off"), "--report", "input");
  // --in-place allows the mesh output to replace the mesh input, and nothing else.
  f.expect_collision("project " + f.in + " -o " + f.in + " --in-place --onto sphere --report " + f.in, "--report", "input");
}

TEST(CliPaths, OutputsNeverOverwriteEachOther) {
  Fixture f;
  const std::string y = f.d.file("y.obj");
  f.expect_collision("project " + f.in + " -o " + y + " --onto sphere --report " + y, "--report", "-o");
  const std::string p = f.d.file("p.png");
  f.expect_collision("project " + f.in + " -o " + y + " --onto sphere --preview " + p + " --uv-layout " + p, "--uv-layout", "--preview");
  EXPECT_FALSE(test::file_exists(p));
  f.expect_collision("bump " + f.in + " -o " + y + " --onto sphere --map " + f.map + " --normal-map " + p + " --size 16 --preview " + p,
                     "--preview", "--normal-map");
  f.expect_collision("patch " + f.in + " -o " + y + " --rate 2 --preview " + p + " --uv-layout " + f.d.file("./p.png"),
                     "--uv-layout", "--preview");
}

// An output path that is a symbolic link (to a file that is no input) is replaced by the new file: the link's old
// file keeps its bytes, and nothing temporary is left in either folder.
TEST(CliPaths, AnOutputThatIsALinkIsReplacedAndItsFileKept) {
  Fixture f;
  const std::string other = f.d.file("sub/kept.obj"), link = f.d.file("y.obj");
  std::filesystem::create_directories(f.d.file("sub"));
  { std::ofstream(other) << "# someone else's file\n"; }
  std::filesystem::create_symlink("sub/kept.obj", link);  // (relative, as links usually are)
  const auto r = test::run(TEXMAP_BINARY, "project " + f.in + " -o " + link + " --onto sphere");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::is_symlink(link));
  EXPECT_EQ(test::read_text(other), "# someone else's file\n");
  EXPECT_NE(test::read_text(link).find("\nvt "), std::string::npos);  // the projected mesh, with its UVs
  for (const std::string& dir : {f.d.file(""), f.d.file("sub")})
    for (const auto& e : std::filesystem::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(CliPaths, UnwritableOutputsFailBeforeTheWork) {
  Fixture f;
  const auto t0 = std::chrono::steady_clock::now();
  auto r = test::run(TEXMAP_BINARY, "project " + f.in + " -o " + f.d.file("no/such/y.obj") + " --onto sphere");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  r = test::run(TEXMAP_BINARY, "project " + f.in + " -o " + f.d.file("y.obj") + " --onto sphere --report " + f.d.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("folder"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(f.d.file("y.obj")));  // refused before the mesh was written
  // envmap --bake color -o y.off: OFF holds no colours; refused before the mesh is read.
  r = test::run(TEXMAP_BINARY, "envmap " + f.in + " -o " + f.d.file("y.off") + " --eye 0,0,5 --map " + f.map + " --bake color");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("vertex colours"), std::string::npos) << r.err;
  r = test::run(TEXMAP_BINARY, "project " + f.in + " -o " + f.d.file("y.obj") + " --onto sphere --preview " + f.d.file("p.xyz"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not an image format"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(f.d.file("y.obj")));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 2.0);
}

// SIGTERM while a large file is being written: no file at the target, no temporary file in its folder.
void expect_clean_kill(int sig) {
  test::TempDir d;
  {
    std::ofstream f(d.file("big.obj"));
    const int n = 700;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) f << "v " << i << ' ' << j << ' ' << ((i * j) % 7) * 0.1 << "\n";
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int a = i * (n + 1) + j + 1;
        f << "f " << a << ' ' << a + 1 << ' ' << a + n + 2 << ' ' << a + n + 1 << "\n";
      }
  }
  const std::string out = d.file("out.ply");
  const pid_t pid = fork();
  if (pid == 0) {
    const int nul = ::open("/dev/null", O_WRONLY);
    dup2(nul, 1), dup2(nul, 2);
    execl(TEXMAP_BINARY, TEXMAP_BINARY, "convert", d.file("big.obj").c_str(), out.c_str(), "--ply-ascii", nullptr);
    _exit(127);
  }
  // Wait until the temporary file exists and is growing, then send the signal.
  bool seen = false;
  for (int k = 0; k < 20000 && !seen; ++k) {
    for (const auto& e : std::filesystem::directory_iterator(d.path()))
      if (e.path().filename().string().find(".tmp-") != std::string::npos && e.file_size() > 0) seen = true;
    if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  kill(pid, sig);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(seen) << "the write finished before the temporary file was seen";
  EXPECT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == sig) << "texmap should end by the signal it was sent";
  EXPECT_FALSE(test::file_exists(out));
  for (const auto& e : std::filesystem::directory_iterator(d.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();
}

TEST(CliPaths, SigtermDuringAWriteLeavesNothing) { expect_clean_kill(SIGTERM); }
TEST(CliPaths, SigintDuringAWriteLeavesNothing) { expect_clean_kill(SIGINT); }

}  // namespace
}  // namespace texmap
