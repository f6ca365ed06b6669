// The UTF-8 check that runs before toml11 (config/toml_utf8.hpp): RFC 3629's well-formed
// sequences pass, everything else is refused at its line and column.
#include "io/toml_utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace twofacets {
namespace {

std::string refusal(const std::string& text) {
  try {
    checkTomlUtf8(text, "f.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TomlUtf8, AcceptsAsciiAndEveryLengthOfWellFormedSequence) {
  EXPECT_EQ(refusal("a = 'plain'\n"), "");
  EXPECT_EQ(refusal("a = 'caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80'\n"), "");  // e-acute, euro, emoji
  EXPECT_EQ(refusal("\xed\x9f\xbf \xf4\x8f\xbf\xbf"), "");  // U+D7FF, U+10FFFF: the edges
}

TEST(TomlUtf8, RefusesTruncatedOverlongSurrogateAndOutOfRangeSequences) {
  for (const std::string bad : {"\xc3", "\xc3(", "\x80", "\xc0\x80", "\xc1\xbf", "\xe0\x80\x80",
                                "\xed\xa0\x80", "\xf0\x80\x80\x80", "\xf4\x90\x80\x80", "\xf5\x80\x80\x80",
                                "\xff", "\xe2\x82"})
    EXPECT_NE(refusal("a = '" + bad + "'"), "") << "accepted bytes of length " << bad.size();
}

TEST(TomlUtf8, NamesTheLineAndTheColumnInCharacters) {
  EXPECT_EQ(refusal("x = 1\nname = 'caf\xc3'\n"), "f.toml:2:12: not UTF-8 (a TOML document must be UTF-8 text)");
  EXPECT_EQ(refusal("\xc3\xa9\xc3\xa9\xff"), "f.toml:1:3: not UTF-8 (a TOML document must be UTF-8 text)");
}

}  // namespace
}  // namespace twofacets
