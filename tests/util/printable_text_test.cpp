#include "skinpose/util/printable_text.h"

#include <string>

#include <gtest/gtest.h>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

TEST(PrintableText, ControlBytesAndBrokenUtf8AreEscapedAndUtf8Stays) {
  EXPECT_EQ(printable_line("multi145.ply:6: unknown property type 'flc#BF'"), "multi145.ply:6: unknown property type 'flc#BF'");
  EXPECT_EQ(printable_line(std::string("a\nb\rc\td\0e\x7f", 10)), "a\\x0ab\\x0dc\\x09d\\x00e\\x7f");
  EXPECT_EQ(printable_line("turned 90° … ok"), "turned 90° … ok");
  EXPECT_EQ(printable_line("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(printable_line("\xc3"), "\\xc3");              // a truncated sequence
  EXPECT_EQ(printable_line("\xc0\xaf"), "\\xc0\\xaf");     // an overlong '/'
  EXPECT_EQ(printable_line("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(printable_line("\xc2\x85"), "\\xc2\\x85");     // NEL, a C1 control that breaks lines
  for (const char* text : {"plain", "90°", ""}) EXPECT_TRUE(is_printable_line(text)) << text;
  for (const char* text : {"a\nb", "\xff", "\x1b[2J"}) EXPECT_FALSE(is_printable_line(text));
  EXPECT_TRUE(is_printable_line(printable_line("\x1b[2J\n\xff")));
}

TEST(PrintableText, EveryErrorMessageIsOneLine) {
  const ParseError error(std::string("f.ply:6: unknown property type 'fl\x01\nc'"));
  EXPECT_STREQ(error.what(), "f.ply:6: unknown property type 'fl\\x01\\x0ac'");
}

}  // namespace
}  // namespace skinpose
