// UTF-8 checks against RFC 3629's table (overlong forms, surrogates, past U+10FFFF, truncation), and Latin-1 bytes
// carried into UTF-8 by their code points.
#include "mesh/utf8.h"

#include <gtest/gtest.h>

namespace texmap {
namespace {

TEST(Utf8, WellFormedSequencesAndTheIllFormedOnes) {
  EXPECT_TRUE(is_utf8(""));
  EXPECT_TRUE(is_utf8("plain ASCII"));
  EXPECT_TRUE(is_utf8("Terraind\xC3\xA6k"));           // U+00E6
  EXPECT_TRUE(is_utf8("\xE2\x82\xAC"));                 // U+20AC
  EXPECT_TRUE(is_utf8("\xF0\x9F\x98\x80"));             // U+1F600
  EXPECT_TRUE(is_utf8("\xF4\x8F\xBF\xBF"));             // U+10FFFF, the last
  EXPECT_TRUE(is_utf8("\xED\x9F\xBF"));                 // U+D7FF, just below the surrogates
  EXPECT_FALSE(is_utf8("Terraind\xE6k"));               // Latin-1
  EXPECT_FALSE(is_utf8("\xC0\x80"));                    // overlong NUL
  EXPECT_FALSE(is_utf8("\xE0\x80\xAF"));                // overlong '/'
  EXPECT_FALSE(is_utf8("\xED\xA0\x80"));                // U+D800, a surrogate
  EXPECT_FALSE(is_utf8("\xF4\x90\x80\x80"));            // U+110000
  EXPECT_FALSE(is_utf8("\xF5\x80\x80\x80"));
  EXPECT_FALSE(is_utf8("\xE2\x82"));                    // truncated
  EXPECT_FALSE(is_utf8("\x80"));                        // a lone continuation byte
}

TEST(Utf8, Latin1BytesBecomeTheirCodePoints) {
  EXPECT_EQ(utf8_from_latin1_bytes("Terraind\xE6k"), "Terraind\xC3\xA6k");
  EXPECT_EQ(utf8_from_latin1_bytes("\xFF\xA0"), "\xC3\xBF\xC2\xA0");
  EXPECT_EQ(utf8_from_latin1_bytes("ok"), "ok");
  // Well-formed sequences are kept; only the bytes around them are read as Latin-1.
  EXPECT_EQ(utf8_from_latin1_bytes("\xC3\xA6-\xE6-\xE2\x82\xAC"), "\xC3\xA6-\xC3\xA6-\xE2\x82\xAC");
  EXPECT_EQ(utf8_from_latin1_bytes("\xE2\x82"), "\xC3\xA2\xC2\x82");  // a truncated sequence: two Latin-1 bytes
  for (int b = 0; b < 256; ++b) {
    const std::string one(1, static_cast<char>(b));
    EXPECT_TRUE(is_utf8(utf8_from_latin1_bytes(one))) << b;
  }
}

}  // namespace
}  // namespace texmap
