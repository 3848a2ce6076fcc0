// The `texmap` launcher (cli/launcher.cpp), copied into a folder of its own beside a stand-in texmap-core (a script
// that prints what it was given): it starts the texmap-core next to it with the arguments as given and GLIBC_TUNABLES
// the caller's with texmap's settings after it (the value written out here), or the caller's untouched with
// TEXMAP_NO_MALLOC_TUNABLES=1; with no texmap-core to start, a message naming where it looked and exit 1.
#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace texmap {
namespace {
namespace fs = std::filesystem;

TEST(Launcher, StartsTheCoreBesideItWithTheArgumentsAndTheTunables) {
  test::TempDir d;
  const fs::path bin = fs::path(d.path()) / "bin";
  fs::create_directories(bin);
  fs::copy_file(TEXMAP_BINARY, bin / "texmap");
  test::write_text((bin / "texmap-core").string(),
                   "#!/bin/sh\nprintf '%s\\n' \"tunables=$GLIBC_TUNABLES\"\nfor a in \"$@\"; do printf '[%s]\\n' \"$a\"; done\nexit 3\n");
  fs::permissions(bin / "texmap-core", fs::perms::owner_all);
  const std::string launcher = (bin / "texmap").string();
  const std::string user = "glibc.malloc.arena_max=4";
  auto r = test::run("/usr/bin/env", "GLIBC_TUNABLES=" + user + " '" + launcher + "' project 'a b.obj' -o out.obj");
  EXPECT_EQ(r.exit_code, 3) << r.err;  // the core's own exit status
  const std::string expected = user + ":glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=268435456";
  EXPECT_EQ(r.out, "tunables=" + expected + "\n[project]\n[a b.obj]\n[-o]\n[out.obj]\n");
  EXPECT_NE(expected, user);  // (something was added)
  r = test::run("/usr/bin/env", "TEXMAP_NO_MALLOC_TUNABLES=1 GLIBC_TUNABLES=" + user + " '" + launcher + "' info");
  EXPECT_EQ(r.out, "tunables=" + user + "\n[info]\n");

  fs::remove(bin / "texmap-core");
  r = test::run(launcher, "--version");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((bin / "texmap-core").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No such file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace texmap
