#include <gtest/gtest.h>

#include "ptdoe/stats/text.hpp"

namespace ptdoe::stats {
namespace {

// Well-formed UTF-8 of every length, and each kind of malformed sequence (Unicode's table 3-7).
TEST(Utf8, AcceptsWellFormedTextAndLocatesTheFirstBadByte) {
  EXPECT_FALSE(first_invalid_utf8("plain ascii\nµm² é 漢字 \xF0\x9F\x98\x80").has_value());
  EXPECT_FALSE(first_invalid_utf8("").has_value());
  const auto bad = first_invalid_utf8("name: ok\nname: caf\xE9\n");  // Latin-1 é
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->line, 2);
  EXPECT_EQ(bad->column, 10);
  EXPECT_EQ(bad->offset, 18u);
  EXPECT_EQ(describe_invalid_utf8("name: ok\nname: caf\xE9\n", *bad), "byte 0xE9 is not UTF-8 text (save the file as UTF-8)");
  for (const char* malformed : {"\xC0\xAF",           // overlong '/'
                                "\xE0\x80\xAF",       // overlong, three bytes
                                "\xED\xA0\x80",       // a UTF-16 surrogate
                                "\xF4\x90\x80\x80",   // above U+10FFFF
                                "\xF5\x80\x80\x80",   // no such lead byte
                                "\x80",               // a lone continuation byte
                                "\xE6\xBC",           // cut short at the end
                                "\xE6\x41\xA2"}) {    // a continuation byte missing
    const auto where = first_invalid_utf8(std::string("ab") + malformed);
    ASSERT_TRUE(where.has_value()) << malformed;
    EXPECT_EQ(where->column, 3) << malformed;
  }
}

}  // namespace
}  // namespace ptdoe::stats
