// --set NAME[@EVENT]=VALUE (overrides.hpp): the value takes the element's place in its group, and
// the deck is checked as if it had been written so, with errors located in the override's text.
#include "openpost/input/overrides.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "openpost/input/deck_reader.hpp"
#include "openpost/input/monte_definition.hpp"

namespace openpost::input {
namespace {

const std::string kDeck = R"($GENDAT
  GDLAT = 0.0, LONG = 0.0, ALTITO = 1000.0, VELR = 10.0, GAMMAR = 0.0, AZVELR = 90.0, WGTSG = 100.0,
  ATMOS = 'NONE', DT = 0.1, FESN = 3,
  PITPC = 1.0, 2.0, 3.0,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 5.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 10.0, PITPC(2) = 3*0.5 $END
)";

Deck read(const std::vector<std::string>& overrides, Diagnostics& out) {
  std::optional<Deck> deck = read_deck_text(kDeck, "test.deck", out, overrides);
  if (!deck) throw std::runtime_error("not read");
  return std::move(*deck);
}

double real_at(const Deck& deck, std::size_t phase, std::string_view name, std::size_t element = 1) {
  return *deck.phases[phase].inputs.real(*find_input(GroupKind::gendat, name), element);
}

TEST(Overrides, ReplaceAnElementOfItsEventsGroupAndNothingElse) {
  Diagnostics out;
  const Deck deck = read({"DT=0.5", "PITPC(2)=7.0", "VALUE@3=12.0", "PITPC(3)@3=9.0"}, out);
  EXPECT_TRUE(out.items().empty()) << format_diagnostic(out.items().front());  // no duplicate warning either
  EXPECT_EQ(real_at(deck, 0, "DT"), 0.5);
  EXPECT_DOUBLE_EQ(real_at(deck, 0, "PITPC", 1), 1.0 * 3.141592653589793 / 180.0);
  EXPECT_DOUBLE_EQ(real_at(deck, 0, "PITPC", 2), 7.0 * 3.141592653589793 / 180.0);
  EXPECT_DOUBLE_EQ(real_at(deck, 0, "PITPC", 3), 3.0 * 3.141592653589793 / 180.0);
  EXPECT_EQ(*deck.phases[2].own_inputs.real(*find_input(GroupKind::gendat, "VALUE")), 12.0);
  // Event 3's 3*0.5 from element 2, with element 3 replaced: 0.5, 9, 0.5.
  EXPECT_DOUBLE_EQ(real_at(deck, 2, "PITPC", 2), 0.5 * 3.141592653589793 / 180.0);
  EXPECT_DOUBLE_EQ(real_at(deck, 2, "PITPC", 3), 9.0 * 3.141592653589793 / 180.0);
  EXPECT_DOUBLE_EQ(real_at(deck, 2, "PITPC", 4), 0.5 * 3.141592653589793 / 180.0);
  EXPECT_EQ(deck.overrides.size(), 4u);
}

TEST(Overrides, AreCheckedAsTheDeckIsWithTheirOwnLocation) {
  const auto first_error = [](const std::string& override) {
    Diagnostics out;
    (void)read_deck_text(kDeck, "test.deck", out, std::vector<std::string>{override});
    for (const Diagnostic& d : out.items())
      if (d.severity == Severity::error) return d;
    return Diagnostic{};
  };
  const Diagnostic range = first_error("DT=-1.0");
  EXPECT_EQ(range.id, "OUT_OF_RANGE");
  EXPECT_EQ(range.loc.file, "--set 'DT=-1.0'");
  EXPECT_EQ(range.loc.column, 4u);
  const Diagnostic unknown = first_error("ALTIT=5.0");
  EXPECT_EQ(unknown.id, "OVERRIDE_INVALID");
  EXPECT_NE(unknown.expected.find("did you mean 'ALTITO'?"), std::string::npos) << unknown.expected;
  EXPECT_EQ(first_error("VALUE@7=1.0").id, "OVERRIDE_INVALID");       // no event 7
  EXPECT_EQ(first_error("NSAMP=10").id, "OVERRIDE_INVALID");          // no $MONTE
  EXPECT_EQ(first_error("DT").id, "OVERRIDE_INVALID");                // not NAME=VALUE
  EXPECT_EQ(first_error("DT=1.0.0").id, "SYNTAX_BAD_NUMBER");
  EXPECT_EQ(first_error("DT@2=0.2").id, "");  // DT may change at event 2
}

}  // namespace
}  // namespace openpost::input
