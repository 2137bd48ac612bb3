// Tests for the NAMELIST reader (DECK.md section 1): every syntax form, the locations it records,
// and the tests/decks corpus: each good deck reads without a diagnostic, and each bad deck gives
// exactly the diagnostics its `! expect: SYNTAX_XXX at LINE:COL` header lines list, in order.

#include "openpost/input/namelist.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "openpost/input/syntax_messages.hpp"

namespace openpost::input {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const fs::path kDecks{OPENPOST_TEST_DECKS_DIR};

struct Read {
  NamelistFile file;
  Diagnostics diagnostics;
};

Read read(std::string_view text) {
  Read r;
  r.file = parse_namelist(text, "test.deck", r.diagnostics);
  return r;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// "ID at LINE:COL" for each diagnostic, to compare against deck headers.
std::vector<std::string> summary(const Diagnostics& diagnostics) {
  std::vector<std::string> out;
  for (const auto& d : diagnostics.items()) out.push_back(fmt::format("{} at {}:{}", d.id, d.loc.line, d.loc.column));
  return out;
}

// The single assignment of a one-group, one-assignment text.
Assignment only_assignment(std::string_view text) {
  const Read r = read(text);
  EXPECT_TRUE(r.diagnostics.empty()) << fmt::format("{}", fmt::join(summary(r.diagnostics), "; "));
  if (r.file.groups.size() != 1 || r.file.groups[0].assignments.size() != 1) {
    ADD_FAILURE() << "expected one group with one assignment in: " << text;
    return {};
  }
  return r.file.groups[0].assignments[0];
}

Value only_value(std::string_view text) {
  const Assignment a = only_assignment(text);
  if (a.values.size() != 1) {
    ADD_FAILURE() << "expected one value in: " << text;
    return {};
  }
  return a.values[0];
}

TEST(Namelist, GroupStylesAndCaseInsensitiveNames) {
  const Read r = read("$gendat a=1 $end $GenDat b=2 $ &Table c=3 / &TABLE d=4 &End $X e=5 $END");
  EXPECT_TRUE(r.diagnostics.empty());
  std::vector<std::string> names;
  for (const auto& g : r.file.groups) names.push_back(g.name + ":" + g.assignments.at(0).name);
  EXPECT_THAT(names, ElementsAre("GENDAT:A", "GENDAT:B", "TABLE:C", "TABLE:D", "X:E"));
}

TEST(Namelist, IntegersAndRealsKeepTheirKind) {
  const auto number = [](std::string_view v) { return only_value(fmt::format("$G X = {} $END", v)); };
  for (const auto& [text, expected] : std::vector<std::pair<std::string, double>>{
           {"0", 0.0}, {"42", 42.0}, {"-3", -3.0}, {"+7", 7.0}, {"9007199254740992", 9007199254740992.0}}) {
    const Value v = number(text);
    EXPECT_EQ(v.kind, Value::Kind::integer) << text;
    EXPECT_EQ(v.number, expected) << text;
  }
  for (const auto& [text, expected] : std::vector<std::pair<std::string, double>>{
           {"1.5", 1.5}, {"1.5E3", 1500.0}, {"1.5D3", 1500.0}, {"1.5d-3", 0.0015}, {".5", 0.5},
           {"5.", 5.0}, {"-2.5E+2", -250.0}, {"+.25e1", 2.5}, {"3E0", 3.0}, {"5.E2", 500.0}, {"1e-310", 1e-310}}) {
    const Value v = number(text);
    EXPECT_EQ(v.kind, Value::Kind::real) << text;
    EXPECT_EQ(v.number, expected) << text;
  }
  EXPECT_FALSE(std::signbit(number("-0").number));
}

TEST(Namelist, StringsUndoDoubledQuotes) {
  const auto text = [](std::string_view v) { return only_value(fmt::format("$G X = {} $END", v)).text; };
  EXPECT_EQ(text("'ENGLISH'"), "ENGLISH");
  EXPECT_EQ(text("\"WGS84\""), "WGS84");
  EXPECT_EQ(text("'IT''S'"), "IT'S");
  EXPECT_EQ(text("\"SAY \"\"HI\"\"\""), "SAY \"HI\"");
  EXPECT_EQ(text("''"), "");
  EXPECT_EQ(text("'a \"b\" / $END ! c'"), "a \"b\" / $END ! c");
  EXPECT_EQ(text("'lower case kept'"), "lower case kept");
  EXPECT_EQ(only_value("$G X = 'Ä' $END").text, "\xC3\x84");
}

TEST(Namelist, LogicalsInEveryForm) {
  for (const std::string t : {".TRUE.", ".T.", "T", ".true.", "t", ".t."}) {
    const Value v = only_value(fmt::format("$G X = {} $END", t));
    EXPECT_EQ(v.kind, Value::Kind::logical) << t;
    EXPECT_TRUE(v.logical) << t;
  }
  for (const std::string f : {".FALSE.", ".F.", "F", ".False.", "f"}) {
    const Value v = only_value(fmt::format("$G X = {} $END", f));
    EXPECT_EQ(v.kind, Value::Kind::logical) << f;
    EXPECT_FALSE(v.logical) << f;
  }
}

TEST(Namelist, ArraysSubscriptsAndRepeatCounts) {
  const Read r = read("$G A = 1, 2 3,\n B(4) = 'X' 'Y', C(2,3) = 0.5, D = 5*0.0, 3*'A', 2*T, E(1, 7) = .F. $END");
  ASSERT_TRUE(r.diagnostics.empty());
  const auto& as = r.file.groups.at(0).assignments;
  ASSERT_EQ(as.size(), 5U);
  EXPECT_TRUE(as[0].indices.empty());
  EXPECT_EQ(as[0].values.size(), 3U);
  EXPECT_THAT(as[1].indices, ElementsAre(4U));
  EXPECT_EQ(as[1].values.at(1).text, "Y");
  EXPECT_THAT(as[2].indices, ElementsAre(2U, 3U));
  EXPECT_THAT(as[4].indices, ElementsAre(1U, 7U));
  const auto& d = as[3].values;
  ASSERT_EQ(d.size(), 3U);
  EXPECT_EQ(d[0].repeat, 5U);
  EXPECT_EQ(d[0].kind, Value::Kind::real);
  EXPECT_EQ(d[1].repeat, 3U);
  EXPECT_EQ(d[1].text, "A");
  EXPECT_EQ(d[2].repeat, 2U);
  EXPECT_TRUE(d[2].logical);
  EXPECT_EQ(as[0].values[0].repeat, 1U);
}

TEST(Namelist, BareTAndFAreLogicalsUnlessAnAssignmentFollows) {
  const Read r = read("$G A = T, B = 1, T = F F = T, C = T T(2) = 1 $END");
  EXPECT_TRUE(r.diagnostics.empty());
  std::vector<std::string> names;
  for (const auto& a : r.file.groups.at(0).assignments) names.push_back(a.name);
  EXPECT_THAT(names, ElementsAre("A", "B", "T", "F", "C", "T"));
}

TEST(Namelist, RecordsLocationsCountingTabsAsOneColumnAndCharactersNotBytes) {
  const Read r = read("! c\n  $GENDAT\n\tALTITO = 5*1.0, 'Ä', X = 2 ! c\n$END");
  ASSERT_TRUE(r.diagnostics.empty());
  const Group& g = r.file.groups.at(0);
  EXPECT_EQ(g.loc.file, "test.deck");
  EXPECT_EQ(g.loc.line, 2U);
  EXPECT_EQ(g.loc.column, 3U);
  EXPECT_EQ(g.end_loc.line, 4U);
  EXPECT_EQ(g.end_loc.column, 1U);
  const Assignment& a = g.assignments.at(0);
  EXPECT_EQ(a.loc.line, 3U);
  EXPECT_EQ(a.loc.column, 2U);
  EXPECT_EQ(a.values.at(0).loc.column, 11U);  // the repeat count
  EXPECT_EQ(a.values.at(1).loc.column, 18U);
  EXPECT_EQ(g.assignments.at(1).loc.column, 23U);  // after the two-byte Ä
  EXPECT_EQ(read("$G X = 1 !\n").file.groups.at(0).end_loc.line, 0U);
}

TEST(Namelist, CrlfLineEndsAndByteOrderMark) {
  const Read r = read("\xEF\xBB\xBF$G\r\n X = 'A',\r\n Y = 2 \r\n$END\r\n");
  EXPECT_TRUE(r.diagnostics.empty());
  ASSERT_EQ(r.file.groups.at(0).assignments.size(), 2U);
  EXPECT_EQ(r.file.groups[0].loc.column, 1U);
  EXPECT_EQ(r.file.groups[0].assignments[1].loc.line, 3U);
}

TEST(Namelist, EmptyAndCommentOnlyTextHasNoGroups) {
  for (const std::string_view text : {"", "\n\n", "! only a comment", "  \t \r\n ! x\n"}) {
    const Read r = read(text);
    EXPECT_TRUE(r.diagnostics.empty());
    EXPECT_TRUE(r.file.groups.empty());
  }
}

TEST(Namelist, DiagnosticCarriesKeyPathExpectedTextAndHint) {
  const Read r = read("$GENDAT\n  CDT = CD_SPHERE,\n$END");
  ASSERT_EQ(r.diagnostics.items().size(), 1U);
  const Diagnostic& d = r.diagnostics.items()[0];
  EXPECT_EQ(d.id, kSyntaxExpectedValue.id);
  EXPECT_EQ(d.severity, Severity::error);
  EXPECT_EQ(d.loc.file, "test.deck");
  EXPECT_EQ(d.key_path, "$GENDAT / CDT");
  EXPECT_EQ(d.message, "expected a value for CDT, found 'CD_SPHERE'");
  EXPECT_EQ(d.expected, "a value: a number, 'string', .TRUE. or .FALSE.");
  EXPECT_EQ(d.suggestion, "a string is written in quotes: 'CD_SPHERE'");
  EXPECT_THAT(format_diagnostic(d), HasSubstr("test.deck:2:9: error: $GENDAT / CDT: expected a value"));
}

TEST(Namelist, KeyPathsNameTheGroupAndTheVariableWithItsSubscripts) {
  const Read r = read("$TABLE X(3) = 1.5E, 2 $END");
  ASSERT_EQ(r.diagnostics.items().size(), 1U);
  EXPECT_EQ(r.diagnostics.items()[0].key_path, "$TABLE / X(3)");
  EXPECT_EQ(r.diagnostics.items()[0].message, "'1.5E' is not a valid number");
  EXPECT_EQ(read("$TABLE 5 = 1 $END").diagnostics.items().at(0).key_path, "$TABLE");
}

TEST(Namelist, StrayTextIsShortenedAndNonAsciiIsEscaped) {
  const Read r = read("\xC3\x84 this line is much longer than forty characters, really\n$G X = 1 $END");
  ASSERT_EQ(r.diagnostics.items().size(), 1U);
  EXPECT_EQ(r.diagnostics.items()[0].message,
            "text outside a group: '\\xC3\\x84 this line is much longer than forty c...'");
}

TEST(Namelist, BadCharactersAreNamedByTheirCodePoint) {
  const auto message = [](std::string_view c) {
    const Read r = read(fmt::format("$G X = 1{} $END", c));
    return r.diagnostics.items().size() == 1 ? r.diagnostics.items()[0].message : "not one diagnostic";
  };
  EXPECT_EQ(message("#"), "character '#' cannot appear here");
  EXPECT_EQ(message("\x07"), "character U+0007 cannot appear here");
  EXPECT_EQ(message(std::string(1, '\0')), "character U+0000 cannot appear here");
  EXPECT_EQ(message("\xC2\xA0"), "character U+00A0 cannot appear here");
  EXPECT_EQ(message("\xC3\x97"), "character '\xC3\x97' (U+00D7) cannot appear here");
  EXPECT_EQ(message("\xE2\x80\x93"), "character '\xE2\x80\x93' (U+2013) cannot appear here");
  EXPECT_EQ(message("\xF0\x9F\x9A\x80"), "character '\xF0\x9F\x9A\x80' (U+1F680) cannot appear here");
  EXPECT_EQ(message("\xFF"), "character 0xFF (a byte that is not UTF-8) cannot appear here");
  EXPECT_EQ(message("\xC3"), "character 0xC3 (a byte that is not UTF-8) cannot appear here");
  EXPECT_EQ(read("$G 'X' = 1 $END").diagnostics.items().at(0).message, "expected a variable name, found 'X'");
}

TEST(Namelist, EachMalformedValueGivesOneDiagnostic) {
  const auto ids = [](std::string_view values) {
    const Read r = read(fmt::format("$G X = {} $END", values));
    std::vector<std::string> out;
    for (const auto& d : r.diagnostics.items()) out.push_back(d.id);
    return out;
  };
  EXPECT_THAT(ids("-3*1.0"), ElementsAre("SYNTAX_BAD_REPEAT"));
  EXPECT_THAT(ids("99999999999999999999*1.0"), ElementsAre("SYNTAX_BAD_REPEAT"));
  EXPECT_THAT(ids("3*3*1.0"), ElementsAre("SYNTAX_BAD_REPEAT"));
  EXPECT_THAT(ids("3*1..2"), ElementsAre("SYNTAX_BAD_NUMBER"));
  EXPECT_THAT(ids("1, 2*"), ElementsAre("SYNTAX_BAD_REPEAT"));
  EXPECT_THAT(ids("Y = 1"), ElementsAre("SYNTAX_EXPECTED_VALUE"));
  EXPECT_THAT(ids("1 )"), ElementsAre("SYNTAX_EXPECTED_VALUE"));
  EXPECT_THAT(ids("1, ,"), ElementsAre("SYNTAX_EMPTY_VALUE"));
  EXPECT_THAT(ids("1.5.2"), ElementsAre("SYNTAX_BAD_NUMBER"));
  EXPECT_THAT(ids("1E+"), ElementsAre("SYNTAX_BAD_NUMBER"));
  EXPECT_THAT(ids("."), ElementsAre("SYNTAX_BAD_NUMBER"));
  EXPECT_THAT(ids("0x10"), ElementsAre("SYNTAX_BAD_NUMBER"));
  EXPECT_THAT(ids("-INF"), ElementsAre("SYNTAX_BAD_NUMBER"));
  EXPECT_THAT(ids(".TRUE"), ElementsAre("SYNTAX_BAD_LOGICAL"));
  EXPECT_THAT(ids("TRUE"), ElementsAre("SYNTAX_EXPECTED_VALUE"));
  EXPECT_THAT(ids("'A' 'B"), ElementsAre("SYNTAX_UNTERMINATED_STRING", "SYNTAX_UNTERMINATED_GROUP"));
}

TEST(Namelist, BadAssignmentsAreDroppedAndTheRestIsRead) {
  const Read r = read("$G A = 1, 1..2, 3, B = 4, C(0) = 5, E = 7, D 6, G = 9 $END $H F = 8 $END");
  EXPECT_THAT(summary(r.diagnostics), ElementsAre("SYNTAX_BAD_NUMBER at 1:11", "SYNTAX_BAD_SUBSCRIPT at 1:29",
                                                  "SYNTAX_EXPECTED_VALUE at 1:44"));
  EXPECT_EQ(r.diagnostics.items()[2].suggestion, "is '=' missing after D?");
  std::vector<std::string> names;
  for (const auto& g : r.file.groups) {
    for (const auto& a : g.assignments) names.push_back(a.name);
  }
  EXPECT_THAT(names, ElementsAre("B", "G", "F"));  // in `E = 7, D 6`, D reads as a bad value of E
}

// Issue 24 defect 3: a table name with the byte 0xFF lost summary.json. A string that is not
// UTF-8 is refused at its first bad byte (columns count characters: 'é' is one); a comment may
// hold any byte, and UTF-8 text reads as written.
TEST(Namelist, AStringThatIsNotUtf8IsRefusedAtItsFirstBadByte) {
  const Read latin1 = read("$G CDT = 'caf\xE9', ALTITO = 1.0 $END");
  EXPECT_THAT(summary(latin1.diagnostics), ElementsAre("SYNTAX_STRING_NOT_UTF8 at 1:14"));
  EXPECT_EQ(latin1.diagnostics.items()[0].message, "string 'caf\\xE9' is not UTF-8 text (byte 0xE9)");
  EXPECT_EQ(latin1.diagnostics.items()[0].key_path, "$G / CDT");
  EXPECT_THAT(latin1.file.groups.at(0).assignments, ::testing::SizeIs(1));  // ALTITO is read
  EXPECT_THAT(summary(read("$G X = '\xC3\xA9\xFF' $END").diagnostics), ElementsAre("SYNTAX_STRING_NOT_UTF8 at 1:10"));
  EXPECT_THAT(summary(read("$G X = 'A', '\xED\xA0\x80' $END").diagnostics),  // a surrogate
              ElementsAre("SYNTAX_STRING_NOT_UTF8 at 1:14"));
  EXPECT_THAT(summary(read("$G X = 2*'\xC0\xAF' $END").diagnostics),  // an overlong '/'
              ElementsAre("SYNTAX_STRING_NOT_UTF8 at 1:11"));
  EXPECT_TRUE(read("$G X = 'caf\xC3\xA9' ! caf\xE9 \xFF\n $END").diagnostics.empty());
}

// Issue 24 defect 5: 300 000 empty groups took 4.8 GB. A deck has at most kMaxGroups groups; the
// next one is reported where it opens, and nothing after it is read.
TEST(Namelist, ADeckHasAtMostTenThousandGroups) {
  std::string text;
  for (std::size_t k = 0; k < kMaxGroups; ++k) text += "$TABLE $END\n";
  EXPECT_TRUE(read(text).diagnostics.empty());
  text += "  &GENDAT $END\n$GENDAT X = 1..2 $END\n";
  const Read r = read(text);
  EXPECT_THAT(summary(r.diagnostics), ElementsAre(fmt::format("DECK_TOO_MANY_GROUPS at {}:3", kMaxGroups + 1)));
  EXPECT_EQ(r.diagnostics.items()[0].message,
            "the deck has more than 10000 groups: $GENDAT here and what follows are not read");
  EXPECT_EQ(r.file.groups.size(), kMaxGroups);
}

TEST(Namelist, GroupInsideGroupStartsTheNewGroup) {
  const Read r = read("$GENDAT A = 1\n$TABLE B = 2 $END");
  EXPECT_THAT(summary(r.diagnostics), ElementsAre("SYNTAX_GROUP_INSIDE_GROUP at 2:1"));
  EXPECT_EQ(r.diagnostics.items()[0].message, "group $TABLE opens before group $GENDAT (line 1) is closed");
  ASSERT_EQ(r.file.groups.size(), 2U);
  EXPECT_EQ(r.file.groups[0].assignments.size(), 1U);
  EXPECT_EQ(r.file.groups[0].end_loc.line, 0U);
  EXPECT_EQ(r.file.groups[1].name, "TABLE");
}

TEST(Namelist, CatalogIdsAreUniqueAndPrefixed) {
  std::vector<std::string_view> ids;
  for (const auto& m : kSyntaxMessages) {
    EXPECT_TRUE(m.id.starts_with("SYNTAX_")) << m.id;
    ids.push_back(m.id);
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
}

std::vector<fs::path> decks_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".deck") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every prefix of every syntax deck reads without a crash, each diagnostic complete and located.
TEST(Namelist, EveryPrefixOfTheSyntaxCorpusReadsWithLocatedDiagnostics) {
  std::vector<fs::path> decks = decks_in(kDecks / "good" / "syntax");
  const std::vector<fs::path> bad = decks_in(kDecks / "bad" / "syntax");
  decks.insert(decks.end(), bad.begin(), bad.end());
  for (const auto& deck : decks) {
    const std::string text = contents(deck);
    for (std::size_t n = 0; n <= text.size(); ++n) {
      const Read r = read(std::string_view(text).substr(0, n));
      for (const auto& d : r.diagnostics.items()) {
        ASSERT_GE(d.loc.line, 1U) << deck << " prefix " << n;
        ASSERT_GE(d.loc.column, 1U) << deck << " prefix " << n;
        ASSERT_FALSE(d.message.empty());
        ASSERT_FALSE(d.expected.empty());
      }
    }
  }
}

std::string deck_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.stem().string();
  std::replace_if(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
  return name;
}

class GoodSyntaxDeck : public ::testing::TestWithParam<fs::path> {};

TEST_P(GoodSyntaxDeck, ReadsWithoutDiagnostics) {
  const Read r = read(contents(GetParam()));
  EXPECT_THAT(summary(r.diagnostics), ElementsAre());
  EXPECT_FALSE(r.file.groups.empty());
}

INSTANTIATE_TEST_SUITE_P(Corpus, GoodSyntaxDeck, ::testing::ValuesIn(decks_in(kDecks / "good" / "syntax")), deck_name);

class BadSyntaxDeck : public ::testing::TestWithParam<fs::path> {};

// The header: one `! expect: SYNTAX_XXX at LINE:COL` line per diagnostic, from line 1 on.
TEST_P(BadSyntaxDeck, GivesExactlyTheDiagnosticsOfItsHeader) {
  const std::string text = contents(GetParam());
  std::vector<std::string> expected;
  std::istringstream lines(text);
  const std::string prefix = "! expect: SYNTAX_";
  for (std::string line; std::getline(lines, line) && line.starts_with(prefix);) {
    if (line.ends_with('\r')) line.pop_back();
    expected.push_back(line.substr(prefix.size() - 7));
    const auto at = expected.back().find(" at ");
    ASSERT_NE(at, std::string::npos) << line;
    ASSERT_EQ(expected.back().find_first_not_of("0123456789:", at + 4), std::string::npos) << line;
  }
  ASSERT_FALSE(expected.empty()) << "line 1 must be '! expect: SYNTAX_XXX at LINE:COL'";
  const Read r = read(text);
  EXPECT_EQ(summary(r.diagnostics), expected);
  for (const auto& d : r.diagnostics.items()) {
    EXPECT_EQ(d.loc.file, "test.deck");
    EXPECT_FALSE(d.expected.empty()) << d.id;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadSyntaxDeck, ::testing::ValuesIn(decks_in(kDecks / "bad" / "syntax")), deck_name);

}  // namespace
}  // namespace openpost::input
