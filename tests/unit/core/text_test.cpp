#include "openpost/core/text.hpp"

#include <gtest/gtest.h>

#include <string_view>

namespace openpost {
namespace {

using namespace std::string_view_literals;

TEST(Utf8, SequenceLengthsOfValidCharacters) {
  EXPECT_EQ(utf8_sequence_length("A"), 1u);
  EXPECT_EQ(utf8_sequence_length("\xC3\x84rger"), 2u);        // U+00C4
  EXPECT_EQ(utf8_sequence_length("\xE2\x82\xAC"), 3u);         // U+20AC, the euro sign
  EXPECT_EQ(utf8_sequence_length("\xED\x9F\xBF"), 3u);         // U+D7FF, just below the surrogates
  EXPECT_EQ(utf8_sequence_length("\xF0\x9F\x9A\x80"), 4u);     // U+1F680
  EXPECT_EQ(utf8_sequence_length("\xF4\x8F\xBF\xBF"), 4u);     // U+10FFFF, the last code point
  EXPECT_EQ(utf8_sequence_length("\0"sv), 1u);
}

// RFC 3629: a lone continuation byte, Latin-1, an overlong form, a surrogate, a code point above
// U+10FFFF, and a sequence cut short begin no character.
TEST(Utf8, SequenceLengthIsZeroWhereNoCharacterBegins) {
  EXPECT_EQ(utf8_sequence_length(""), 0u);
  EXPECT_EQ(utf8_sequence_length("\x80"), 0u);
  EXPECT_EQ(utf8_sequence_length("\xE9t\xE9"), 0u);           // "ete" in Latin-1
  EXPECT_EQ(utf8_sequence_length("\xFF"), 0u);
  EXPECT_EQ(utf8_sequence_length("\xC0\xAF"), 0u);            // '/' overlong in two bytes
  EXPECT_EQ(utf8_sequence_length("\xE0\x80\xAF"), 0u);        // and in three
  EXPECT_EQ(utf8_sequence_length("\xF0\x80\x80\xAF"), 0u);    // and in four
  EXPECT_EQ(utf8_sequence_length("\xED\xA0\x80"), 0u);        // U+D800, a surrogate
  EXPECT_EQ(utf8_sequence_length("\xF4\x90\x80\x80"), 0u);    // U+110000
  EXPECT_EQ(utf8_sequence_length("\xE2\x82"), 0u);            // cut short
  EXPECT_EQ(utf8_sequence_length("\xE2\x82Z"), 0u);
}

TEST(Utf8, FirstInvalidByteOfAText) {
  EXPECT_EQ(first_invalid_utf8(""), std::string_view::npos);
  EXPECT_EQ(first_invalid_utf8("CD_SPHERE"), std::string_view::npos);
  EXPECT_EQ(first_invalid_utf8("caf\xC3\xA9 \xE2\x82\xAC"), std::string_view::npos);
  EXPECT_EQ(first_invalid_utf8("caf\xE9"), 3u);
  EXPECT_EQ(first_invalid_utf8("\xC3\xA9\xFF"), 2u);
  EXPECT_EQ(first_invalid_utf8("ab\xC3"), 2u);
}

}  // namespace
}  // namespace openpost
