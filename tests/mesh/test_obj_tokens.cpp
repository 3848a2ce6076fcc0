// obj_line_end (the line scan of both OBJ readers) against glibc's memchr: every length of text up to five of its
// 16-byte steps, from every start offset within one, with the first '\n' at every place or none, other bytes around
// it (more newlines after it, '\r', NUL, bytes >= 0x80).
#include "mesh/obj_tokens.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

namespace texmap {
namespace {

TEST(ObjTokens, LineEndIsMemchrsFirstNewline) {
  std::mt19937 rng(7);
  const char fill[] = {'v', ' ', '1', '.', '\r', '\0', '\t', static_cast<char>(0xC3), static_cast<char>(0x0B)};
  std::string buf(128, ' ');
  size_t checked = 0;
  for (size_t start = 0; start < 16; ++start)
    for (size_t len = 0; len <= 80; ++len)
      for (long nl = -1; nl < static_cast<long>(len); ++nl) {
        for (char& c : buf) c = fill[rng() % sizeof fill];
        char* p = buf.data() + start;
        if (nl >= 0) {
          p[nl] = '\n';
          for (size_t k = static_cast<size_t>(nl) + 1; k < len; ++k)
            if (rng() % 4 == 0) p[k] = '\n';
        }
        buf[start + len] = 'x', buf[start + len + 1] = '\n';  // a newline past the end must not be found
        const void* m = std::memchr(p, '\n', len);
        const char* want = m ? static_cast<const char*>(m) : p + len;
        ASSERT_EQ(obj_line_end(p, p + len), want) << "start " << start << " length " << len << " newline at " << nl;
        ++checked;
      }
  EXPECT_GT(checked, 50000u);
}

}  // namespace
}  // namespace texmap
