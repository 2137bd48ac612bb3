// The deck corpus (issue 4): every deck of tests/decks/bad/ carries, in `! expect: ID at L:C`
// comment lines, exactly the errors the reader must report, and every deck of tests/decks/good/
// (top level) and of examples/ must validate with no error and no warning.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "openpost/input/deck_reader.hpp"

namespace openpost::input {
namespace {

namespace fs = std::filesystem;

struct Expected {
  std::string id;
  std::size_t line;
  std::size_t column;
  bool operator==(const Expected&) const = default;
};

void PrintTo(const Expected& e, std::ostream* os) { *os << e.id << " at " << e.line << ":" << e.column; }

// The `! expect: ID at LINE:COL` lines of a deck.
std::vector<Expected> expectations(const fs::path& deck) {
  std::ifstream in(deck);
  const std::string prefix = "! expect: ";
  std::vector<Expected> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream fields(line.substr(prefix.size()));
    Expected e{};
    std::string at;
    char colon = 0;
    if (fields >> e.id >> at >> e.line >> colon >> e.column && at == "at" && colon == ':') out.push_back(e);
  }
  return out;
}

std::vector<fs::path> decks_under(const fs::path& dir, bool recursive) {
  std::vector<fs::path> out;
  const auto add = [&](const fs::directory_entry& e) {
    if (e.is_regular_file() && e.path().extension() == ".deck") out.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
  else
    for (const auto& e : fs::directory_iterator(dir)) add(e);
  std::sort(out.begin(), out.end());
  return out;
}

std::string listing(const Diagnostics& d) {
  std::string out;
  for (const Diagnostic& x : d.items()) out += format_diagnostic(x) + "\n";
  return out;
}

TEST(DeckCorpus, EveryBadDeckReportsExactlyItsExpectedErrors) {
  const auto decks = decks_under(fs::path(OPENPOST_TEST_DECKS_DIR) / "bad", true);
  ASSERT_GE(decks.size(), 40u) << "issue 4 asks for a corpus of at least 40 malformed decks";
  for (const fs::path& deck : decks) {
    SCOPED_TRACE(deck.string());
    const std::vector<Expected> expected = expectations(deck);
    ASSERT_FALSE(expected.empty()) << "a bad deck must say what it expects on a '! expect:' line";
    Diagnostics diagnostics;
    EXPECT_FALSE(read_deck(deck.string(), diagnostics).has_value());
    std::vector<Expected> reported;
    for (const Diagnostic& d : diagnostics.items()) {
      if (d.severity != Severity::error) continue;
      EXPECT_EQ(d.loc.file, deck.string());
      EXPECT_FALSE(d.message.empty());
      reported.push_back({d.id, d.loc.line, d.loc.column});
    }
    EXPECT_EQ(reported, expected) << listing(diagnostics);
  }
}

TEST(DeckCorpus, EveryGoodDeckAndExampleValidatesCleanly) {
  std::vector<fs::path> decks = decks_under(fs::path(OPENPOST_TEST_DECKS_DIR) / "good", false);
  const auto examples = decks_under(fs::path(OPENPOST_EXAMPLES_DIR), false);
  decks.insert(decks.end(), examples.begin(), examples.end());
  ASSERT_GE(decks.size(), 5u);
  for (const fs::path& deck : decks) {
    SCOPED_TRACE(deck.string());
    Diagnostics diagnostics;
    EXPECT_TRUE(read_deck(deck.string(), diagnostics).has_value());
    EXPECT_TRUE(diagnostics.empty()) << listing(diagnostics);
  }
}

}  // namespace
}  // namespace openpost::input
