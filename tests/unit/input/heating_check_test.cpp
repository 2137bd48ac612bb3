// The deck reader's aeroheating check (check_heating): the problems vehicle::make_heating finds
// are deck errors (or warnings) with the place and the phase, and the settings come out in SI.

#include <gtest/gtest.h>

#include <string>

#include "openpost/input/deck_reader.hpp"
#include "openpost/input/heating_settings.hpp"
#include "openpost/vehicle/heating_messages.hpp"

namespace openpost::input {
namespace {

namespace msg = vehicle::heating_messages;

std::string deck_with(const std::string& heating, const std::string& tables = "") {
  return R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GCLAT = 0.0, LONG = 0.0,
  ALTITO = 100000.0, VELR = 7000.0, FESN = 2,
)" + heating + R"(
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END
)" + tables;
}

TEST(HeatingCheck, ChapmanWithoutNoseRadiusIsADeckError) {
  Diagnostics d;
  EXPECT_FALSE(read_deck_text(deck_with("  HEATOP = 'CHAPMAN',"), "test.deck", d).has_value());
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_EQ(d.items()[0].id, msg::setting_invalid.id);
  EXPECT_EQ(d.items()[0].key_path, "$GENDAT (event 1) / RNOSE");
  EXPECT_EQ(d.items()[0].loc.line, 4u);  // where HEATOP is set
}

TEST(HeatingCheck, TableReadingAHeatingOutputIsADeckError) {
  Diagnostics d;
  EXPECT_FALSE(read_deck_text(deck_with("  HEATOP = 'TABLE', HEATT = 'Q',",
                                        "$TABLE NAME = 'Q', ARGS = 'TLHEAT', X = 0.0, 1.0, F = 1.0, 2.0 $END\n"),
                              "test.deck", d)
                   .has_value());
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_EQ(d.items()[0].id, msg::table_reads_heating.id);
}

TEST(HeatingCheck, CenterlineReadsWithAWarning) {
  Diagnostics d;
  const std::optional<Deck> deck = read_deck_text(deck_with("  HEATOP = 'CENTERLINE',"), "test.deck", d);
  ASSERT_TRUE(deck.has_value());
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_EQ(d.items()[0].id, msg::constants_unconfirmed.id);
  EXPECT_EQ(d.items()[0].severity, Severity::warning);
}

TEST(HeatingCheck, SettingsAreInSi) {
  Diagnostics d;
  const std::string text = R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GCLAT = 0.0, LONG = 0.0,
  ALTITO = 300000.0, VELR = 20000.0,
  HEATOP = 'MODCHAPMAN', RNOSE = 2.0, VCHT = 26000.0, HFACT = 'F', HRATIO(2) = 0.5,
  PANWA(2) = 3.0, PANA(2) = 10.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END
$TABLE NAME = 'F', ARGS = 'ALPHA', X = 0.0, 40.0, F = 1.0, 1.5 $END
)";
  const std::optional<Deck> deck = read_deck_text(text, "test.deck", d);
  ASSERT_TRUE(deck.has_value());
  for (const Diagnostic& x : d.items()) ADD_FAILURE() << format_diagnostic(x);
  const vehicle::HeatingSettings s = heating_settings(*deck, deck->phases.front().inputs);
  EXPECT_EQ(s.option, vehicle::HeatRateOption::modified_chapman);
  EXPECT_DOUBLE_EQ(s.nose_radius_m, 2.0 * 0.3048);            // ft -> m
  EXPECT_DOUBLE_EQ(s.reference.speed_m_s, 26000.0 * 0.3048);  // ft/s -> m/s
  EXPECT_DOUBLE_EQ(s.reference.density_kg_m3, 1.225);         // the default, written in METRIC
  ASSERT_EQ(s.factor_tables.size(), 1u);
  EXPECT_EQ(s.factor_tables[0].name, "F");
  EXPECT_EQ(s.panel_heat_ratios[0], 0.0);
  EXPECT_EQ(s.panel_heat_ratios[1], 0.5);
  EXPECT_DOUBLE_EQ(s.panel_unit_weights_N_m2[1], 3.0 * 4.4482216152605 / (0.3048 * 0.3048));  // lbf/ft^2 -> Pa
  EXPECT_DOUBLE_EQ(s.panel_areas_m2[1], 10.0 * 0.3048 * 0.3048);                          // ft^2 -> m^2
  // The phase carried into event 2 keeps them (POST's carry-over rule).
  EXPECT_EQ(heating_settings(*deck, deck->phases.back().inputs).option, vehicle::HeatRateOption::modified_chapman);
}

}  // namespace
}  // namespace openpost::input
