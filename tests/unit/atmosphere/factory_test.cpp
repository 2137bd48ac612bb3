// Model names (DECK.md ATMOS) and settings validation (STYLE.md P2, P10).

#include "openpost/atmosphere/factory.hpp"

#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "openpost/atmosphere/messages.hpp"

namespace openpost::atmosphere {
namespace {

TEST(AtmosphereNames, AreTheDeckNamesInVariantOrderAndRoundTrip) {
  const auto names = atmosphere_names();
  ASSERT_EQ(names.size(), 6U);
  EXPECT_EQ(names[0], "NONE");
  EXPECT_EQ(names[5], "TABLE");
  for (const std::string_view name : names) {
    Diagnostics diags;
    const auto settings = atmosphere_settings_for(name, diags);
    ASSERT_TRUE(settings) << name;
    EXPECT_EQ(atmosphere_name(*settings), name);
  }
  Diagnostics diags;
  const auto lower = atmosphere_settings_for("us1976", diags);
  ASSERT_TRUE(lower);
  EXPECT_TRUE(std::holds_alternative<Us1976Settings>(*lower));
}

TEST(AtmosphereNames, UnknownNameListsTheAllowedOnesAndSuggestsTheNearest) {
  Diagnostics diags;
  EXPECT_FALSE(atmosphere_settings_for("US1967", diags));
  ASSERT_EQ(diags.items().size(), 1U);
  const Diagnostic& d = diags.items().front();
  EXPECT_EQ(d.id, messages::name_unknown.id);
  EXPECT_NE(d.expected.find("'PATRICK1963'"), std::string::npos);
  EXPECT_NE(d.suggestion.find("US1962"), std::string::npos);
}

TEST(AtmosphereFactory, BuildsEveryNamedModelWithDefaultsExceptAnEmptyTable) {
  for (const std::string_view name : atmosphere_names()) {
    Diagnostics diags;
    const auto atmosphere = make_atmosphere(*atmosphere_settings_for(name, diags), diags);
    EXPECT_EQ(atmosphere == nullptr, name == "TABLE") << name;
  }
}

TEST(AtmosphereFactory, ReportsEveryInvalidSetting) {
  ExponentialSettings settings;
  settings.scale_height_m = -1.0;
  settings.reference_density_kg_m3 = std::numeric_limits<double>::quiet_NaN();
  settings.gamma = 1.0;
  Diagnostics diags;
  EXPECT_EQ(make_atmosphere(settings, diags), nullptr);
  ASSERT_EQ(diags.error_count(), 3U);
  for (const Diagnostic& d : diags.items()) EXPECT_EQ(d.id, messages::setting_invalid.id);
  EXPECT_NE(diags.items()[1].message.find("scale_height_m"), std::string::npos);
  EXPECT_THROW((void)make_atmosphere(settings), DiagnosticError);
}

TEST(AtmosphereFactory, TableAtmosphereNeedsOneArgumentTables) {
  TableAtmosphereSettings settings;
  settings.pressure_Pa.name = "P";
  settings.pressure_Pa.breakpoints = {{0.0, 1.0}, {0.0, 1.0}};
  settings.pressure_Pa.values = {1.0, 1.0, 1.0, 1.0};
  settings.temperature_K.name = "T";
  settings.temperature_K.breakpoints = {{0.0, 1.0}};
  settings.temperature_K.values = {200.0, 200.0};
  Diagnostics diags;
  EXPECT_FALSE(validate_atmosphere(settings, diags));
  ASSERT_EQ(diags.error_count(), 1U);
  EXPECT_EQ(diags.items().front().id, "TABLE_DIMENSION_MISMATCH");
}

}  // namespace
}  // namespace openpost::atmosphere
