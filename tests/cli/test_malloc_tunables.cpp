// malloc_tunables_for (cli/malloc_tunables.h): the GLIBC_TUNABLES value the CLI restarts itself with. Every setting
// the user has not made is added after the user's own, none the user has made is touched, and the value the restart
// produces asks for no further restart (an exec loop otherwise).
#include "cli/malloc_tunables.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

const std::string kAll =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=268435456:glibc.malloc.arena_max=1";

TEST(MallocTunables, AddsWhatIsMissingKeepsWhatIsSetAndRestartsOnce) {
  EXPECT_EQ(malloc_tunables_for(""), kAll);
  EXPECT_EQ(malloc_tunables_for(kAll), "");  // the restarted process: no second restart
  // The user's own settings stay, first and unchanged; only the missing ones follow.
  EXPECT_EQ(malloc_tunables_for("glibc.malloc.mmap_threshold=65536"),
            "glibc.malloc.mmap_threshold=65536:glibc.malloc.hugetlb=1:glibc.malloc.trim_threshold=268435456:glibc.malloc.arena_max=1");
  EXPECT_EQ(malloc_tunables_for("glibc.malloc.hugetlb=0:glibc.malloc.mmap_threshold=1:glibc.malloc.trim_threshold=2:glibc.malloc.arena_max=4"), "");
  EXPECT_EQ(malloc_tunables_for("glibc.pthread.rseq=0"), "glibc.pthread.rseq=0:" + kAll);
  // A name inside another's value (or another tunable's name ending the same way) is not the setting itself.
  EXPECT_EQ(malloc_tunables_for("x.glibc.malloc.hugetlb=0"), "x.glibc.malloc.hugetlb=0:" + kAll);
  // Whatever the start, the value after one restart asks for none.
  for (const std::string& start : {std::string(""), std::string("glibc.malloc.trim_threshold=7"), std::string("a.b=1:glibc.malloc.hugetlb=0")})
    EXPECT_EQ(malloc_tunables_for(malloc_tunables_for(start)), "") << start;
}

}  // namespace
}  // namespace texmap
