// Farm use: --threads caps every pool, and the outputs do not depend on it (byte for byte, for 1, 2 and 4 threads,
// on the commands whose work runs in parallel loops).
#include "mesh/mesh_io.h"
#include "tests/support/shapes.h"
#include "tests/support/test_util.h"

#include <gtest/gtest.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace texmap {
namespace {

const std::string kData = TEXMAP_DATA_DIR;

TEST(CliFarm, OutputsAreBitIdenticalForEveryThreadCount) {
  test::TempDir d;
  struct Job {
    std::string name, args, outputs;  // outputs: the files compared, space-separated, with %N for the thread count
  };
  const std::vector<Job> jobs = {
      {"project", "project " + kData + "/torus.off --onto sphere --max-uv-error 0.002 -o " + d.file("p%N.obj"), "p%N.obj"},
      {"displace", "displace " + kData + "/sphere.obj --onto sphere --map " + kData + "/height.png --scale 0.05 --tolerance 0.003 -o " +
                       d.file("d%N.ply"),
       "d%N.ply"},
      {"patch", "patch " + kData + "/creased_cube.obj --tolerance 0.001 -o " + d.file("s%N.obj"), "s%N.obj"},
      {"bump", "bump " + kData + "/sphere.obj --onto sphere --map " + kData + "/height.png --size 256 --normal-map " + d.file("n%N.png") +
                   " -o " + d.file("b%N.obj"),
       "n%N.png b%N.obj"}};
  auto with = [](std::string s, int n) {
    for (size_t p; (p = s.find("%N")) != std::string::npos;) s.replace(p, 2, std::to_string(n));
    return s;
  };
  for (const Job& j : jobs) {
    for (int n : {1, 2, 4}) {
      const auto r = test::run(TEXMAP_BINARY, with(j.args, n) + " --threads " + std::to_string(n));
      ASSERT_EQ(r.exit_code, 0) << j.name << " --threads " << n << ": " << r.err;
    }
    std::string files = j.outputs + " ";
    for (size_t b = 0, e; (e = files.find(' ', b)) != std::string::npos; b = e + 1) {
      const std::string f = files.substr(b, e - b);
      if (f.empty()) continue;
      const std::string one = test::read_text(d.file(with(f, 1)));
      ASSERT_FALSE(one.empty()) << f;
      for (int n : {2, 4}) EXPECT_TRUE(test::read_text(d.file(with(f, n))) == one) << j.name << ": " << with(f, n) << " differs";
    }
  }
  const auto bad = test::run(TEXMAP_BINARY, "info " + kData + "/cube.obj --threads -1");
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(CliFarm, ProgressJsonGivesEveryStageOnAnyStderr) {
  // stderr is a pipe here, not a terminal: the bar stays off, and --progress json still reports.
  test::TempDir d;
  auto r = test::run(TEXMAP_BINARY, "--progress json project " + kData + "/torus.off --onto sphere --max-uv-error 0.002 -o " +
                                        d.file("o.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, int> starts, ends;
  std::istringstream in(r.err);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '{') continue;
    const auto j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("stage") && j.contains("done") && j.contains("total") && j.contains("seconds")) << line;
    EXPECT_GE(j["seconds"].get<double>(), 0.0);
    const std::string s = j["stage"];
    if (j["done"].get<double>() == 0) ++starts[s];
    if (j["total"].is_number() && j["done"] == j["total"]) ++ends[s];
  }
  for (const char* s : {"read", "project", "write"}) {
    EXPECT_EQ(starts[s], 1) << s << "\n" << r.err;
    EXPECT_EQ(ends[s], 1) << s;
  }
  // Without it, a pipe gets no progress at all.
  r = test::run(TEXMAP_BINARY, "project " + kData + "/torus.off --onto sphere --max-uv-error 0.002 -o " + d.file("o.obj"));
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err.find("\"stage\""), std::string::npos);
  EXPECT_EQ(r.err.find("round"), std::string::npos) << r.err;
  EXPECT_EQ(test::run(TEXMAP_BINARY, "--progress yes info " + kData + "/cube.obj").exit_code, 2);
}

TEST(CliFarm, ConfigPresetsApplyAndTheCommandLineWins) {
  test::TempDir d;
  test::write_text(d.file("studio.toml"), "threads = 2\n[project]\nonto = \"cylinder\"\nmax-uv-error = 0.01\n");
  const std::string in = kData + "/sphere.obj";
  auto kind = [](const std::string& report) { return nlohmann::json::parse(report)["projection"]["surface"]["kind"].get<std::string>(); };
  auto r = test::run(TEXMAP_BINARY, "--config " + d.file("studio.toml") + " project " + in + " -o " + d.file("a.obj") + " --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(kind(r.out), "cylinder");
  EXPECT_EQ(nlohmann::json::parse(r.out)["projection"]["refine"]["max_uv_error"].get<double>(), 0.01);
  r = test::run(TEXMAP_BINARY, "--config " + d.file("studio.toml") + " project " + in + " -o " + d.file("b.obj") + " --onto sphere --report -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(kind(r.out), "sphere");
  // --print-config writes the effective options; run from them alone, the job makes the same file.
  r = test::run(TEXMAP_BINARY, "--config " + d.file("studio.toml") + " project " + in + " -o " + d.file("c.obj") + " --print-config");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(test::file_exists(d.file("c.obj")));  // printing does no work
  EXPECT_NE(r.out.find("[project]"), std::string::npos);
  EXPECT_NE(r.out.find("threads=2"), std::string::npos) << r.out;
  test::write_text(d.file("effective.toml"), r.out);
  r = test::run(TEXMAP_BINARY, "--config " + d.file("effective.toml") + " project");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::read_text(d.file("c.obj")) == test::read_text(d.file("a.obj")));
  // From the defaults too: options left unset (--max-uv-error has no default) are left out, so the file runs as it is.
  r = test::run(TEXMAP_BINARY, "--direct-write off project " + in + " -o " + d.file("e.obj") + " --onto sphere --print-config");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("direct-write=\"off\""), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("=\"\"\n"), std::string::npos) << r.out;
  test::write_text(d.file("defaults.toml"), r.out);
  r = test::run(TEXMAP_BINARY, "--config " + d.file("defaults.toml") + " project");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(test::run(TEXMAP_BINARY, "project " + in + " -o " + d.file("f.obj") + " --onto sphere").exit_code, 0);
  EXPECT_TRUE(test::read_text(d.file("e.obj")) == test::read_text(d.file("f.obj")));
  EXPECT_EQ(test::run(TEXMAP_BINARY, "--config " + d.file("missing.toml") + " info " + in).exit_code, 2);
}

// The names created in a watched folder since the last call (inotify's queue: every event of a process that has
// ended is in it).
std::vector<std::string> created_names(int fd) {
  std::vector<std::string> names;
  alignas(inotify_event) char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
      if ((e->mask & IN_CREATE) && e->len) names.emplace_back(e->name);
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
    }
  }
  return names;
}

TEST(CliFarm, ALargeOutputOverAnExistingFileIsWholeAtOnceAndTheOldFileFreedInTheBackground) {
  test::TempDir d;
  // About 210,000 triangles: the OBJ written with its UVs is about 20 MB, over atomic_file.h's kFreeLaterBytes.
  write_mesh(shapes::uv_sphere(460, 231, 1.0, Vec3d(0.5, -2, 3), true), d.file("in.obj"));
  const std::string job = "project " + d.file("in.obj") + " --onto sphere -o ";
  ASSERT_EQ(test::run(TEXMAP_BINARY, job + d.file("ref.obj")).exit_code, 0);
  const std::string ref = test::read_text(d.file("ref.obj"));
  ASSERT_GT(ref.size(), size_t(16) << 20);
  const std::string out_dir = d.file("out");
  std::filesystem::create_directories(out_dir);
  const std::string out = out_dir + "/o.obj";
  const int watch = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  ASSERT_GE(watch, 0);
  ASSERT_GE(::inotify_add_watch(watch, out_dir.c_str(), IN_CREATE), 0);
  for (const std::string mode : {"background", "now", ""}) {  // "": the default
    test::write_text(out, std::string((size_t(17) << 20) + 3, 'x'));  // the last run's output, say
    created_names(watch);
    const auto r = test::run(TEXMAP_BINARY, (mode.empty() ? "" : "--free-replaced " + mode + " ") + job + out);
    ASSERT_EQ(r.exit_code, 0) << mode << ": " << r.err;
    EXPECT_TRUE(test::read_text(out) == ref) << mode;  // whole when texmap returned
    // Background: the old file was given a hidden name beside the output (removed by rm after the new file was in
    // place); now: only the temporary file was made.
    bool hidden = false;
    for (const std::string& n : created_names(watch)) hidden |= n.rfind(".o.old-", 0) == 0;
    EXPECT_EQ(hidden, mode != "now") << mode;
    // Either way nothing but the output is left once rm is done (a few seconds at most).
    std::vector<std::string> names;
    for (int i = 0; i < 500; ++i) {
      names.clear();
      for (const auto& e : std::filesystem::directory_iterator(out_dir)) names.push_back(e.path().filename().string());
      if (names.size() == 1) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(names, std::vector<std::string>{"o.obj"}) << mode;
  }
  ::close(watch);
  const auto r = test::run(TEXMAP_BINARY, "--free-replaced now " + job + out + " --print-config");
  EXPECT_NE(r.out.find("free-replaced=\"now\""), std::string::npos) << r.out;
  EXPECT_EQ(test::run(TEXMAP_BINARY, "--free-replaced later " + job + out).exit_code, 2);
}

TEST(CliFarm, ReportsCarrySchemaExitCodeAndWarningsAlsoOnFailure) {
  test::TempDir d;
  // A quad with a repeated corner: read with a warning.
  test::write_text(d.file("q.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 2 3 4\n");
  auto r = test::run(TEXMAP_BINARY, "project " + d.file("q.obj") + " --onto plane -o " + d.file("o.obj") + " --report " + d.file("r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(test::read_text(d.file("r.json")));
  EXPECT_EQ(j["schema"], 1);
  EXPECT_EQ(j["command"], "project");
  EXPECT_EQ(j["exit_code"], 0);
  ASSERT_EQ(j["warnings"].size(), 1u) << j.dump();
  EXPECT_NE(j["warnings"][0].get<std::string>().find("repeated consecutive corner"), std::string::npos);
  // A failure after the paths were checked: the report says so, with the message.
  r = test::run(TEXMAP_BINARY, "displace " + kData + "/sphere.obj --onto sphere --map " + kData + "/height.png --channel 3 -o " +
                                   d.file("x.obj") + " --report " + d.file("f.json"));
  EXPECT_EQ(r.exit_code, 2);
  j = nlohmann::json::parse(test::read_text(d.file("f.json")));
  EXPECT_EQ(j["exit_code"], 2);
  EXPECT_EQ(j["command"], "displace");
  EXPECT_NE(j["error"].get<std::string>().find("--channel 3"), std::string::npos);
  EXPECT_FALSE(test::file_exists(d.file("x.obj")));
  // A bad input file: exit 1, reported.
  test::write_text(d.file("bad.obj"), "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  r = test::run(TEXMAP_BINARY, "project " + d.file("bad.obj") + " --onto plane -o " + d.file("y.obj") + " --report " + d.file("b.json"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(test::read_text(d.file("b.json")))["exit_code"], 1);
  // A report path that is an input is refused before anything is written: the input stays as it was.
  const std::string before = test::read_text(d.file("q.obj"));
  r = test::run(TEXMAP_BINARY, "project " + d.file("q.obj") + " --onto plane -o " + d.file("z.obj") + " --report " + d.file("q.obj"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(test::read_text(d.file("q.obj")) == before);
}

}  // namespace
}  // namespace texmap
