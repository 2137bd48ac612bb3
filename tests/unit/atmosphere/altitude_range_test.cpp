// The atmospheres' altitude range (altitude_range.hpp, issue 18): below the floor of US1976,
// US1962 (-5 km) and PATRICK1963 (sea level), ATMOUT = 'CLAMP' gives the floor's values and counts
// the evaluation, ATMOUT = 'ERROR' throws ATMOSPHERE_ALTITUDE_OUT_OF_RANGE as a table under
// OUTSIDE = 'ERROR' throws TABLE_ARGUMENT_OUT_OF_RANGE. Until issue 18 the 1976 model extrapolated
// its first layer: at -133 842 ft (-40.8 km) it gave 555 K (999 degR).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "openpost/atmosphere/factory.hpp"
#include "openpost/atmosphere/patrick1963.hpp"
#include "openpost/atmosphere/us1962.hpp"
#include "openpost/atmosphere/us1976.hpp"
#include "openpost/atmosphere/wind.hpp"
#include "openpost/core/diagnostic.hpp"

namespace openpost::atmosphere {
namespace {

void expect_same(const AtmosphereState& a, const AtmosphereState& b) {
  EXPECT_EQ(a.pressure_Pa, b.pressure_Pa);
  EXPECT_EQ(a.density_kg_m3, b.density_kg_m3);
  EXPECT_EQ(a.temperature_K, b.temperature_K);
  EXPECT_EQ(a.speed_of_sound_m_s, b.speed_of_sound_m_s);
  EXPECT_EQ(a.dynamic_viscosity_Pa_s, b.dynamic_viscosity_Pa_s);
}

// The error's id and message, or "no error".
std::string error_of(const Atmosphere& atmosphere, double altitude_m) {
  try {
    (void)atmosphere.evaluate(altitude_m);
  } catch (const DiagnosticError& e) {
    return e.diagnostic().id + ": " + e.diagnostic().message;
  }
  return "no error";
}

TEST(AltitudeRange, Us1976ClampsBelowMinus5KmToTheFloorsValuesAndCountsThem) {
  // Hand values at the floor, Z = -5 km, from the standard's defining equations (numerical_data.md
  // 3.2): H = r0 Z / (r0 + Z) = 6356766 (-5000) / 6351766 = -5003.9358 m', T = 288.15 - 0.0065 H
  // = 320.67558 K, p = 101325 (T / 288.15)^(0.034163195 / 0.0065) = 177761.5 Pa.
  const Us1976Atmosphere atmosphere;  // ATMOUT = 'CLAMP', the default
  EXPECT_EQ(atmosphere.outside(), AltitudeOutside::clamp);
  EXPECT_EQ(atmosphere.altitude_range().floor_m, -5000.0);
  const AtmosphereState floor = atmosphere.evaluate(-5000.0);
  EXPECT_NEAR(floor.temperature_K, 320.67558, 1e-5);
  EXPECT_NEAR(floor.pressure_Pa / 177761.5 - 1.0, 0.0, 1e-6);
  EXPECT_EQ(atmosphere.clamp_count(), 0u);  // the floor itself is in the range
  expect_same(atmosphere.evaluate(-5000.001), floor);
  expect_same(atmosphere.evaluate(-133842.0 * 0.3048), floor);  // not 555 K any more
  EXPECT_EQ(atmosphere.clamp_count(), 2u);
  (void)atmosphere.evaluate(0.0);
  (void)atmosphere.evaluate(2.0e6);  // above 1000 km: continued isothermally, no ceiling
  EXPECT_EQ(atmosphere.clamp_count(), 2u);
  EXPECT_TRUE(std::isnan(atmosphere.evaluate(std::numeric_limits<double>::quiet_NaN()).pressure_Pa));
  EXPECT_EQ(atmosphere.clamp_count(), 2u);
}

TEST(AltitudeRange, Us1976UnderErrorStopsBelowTheFloorWithTheAltitude) {
  const Us1976Atmosphere atmosphere(Us1976Constants::si, AltitudeOutside::error);
  EXPECT_EQ(error_of(atmosphere, -6000.0),
            "ATMOSPHERE_ALTITUDE_OUT_OF_RANGE: atmosphere 'US1976': altitude ALTITO = -6000 m is outside the "
            "model's range [-5000, inf] m (ATMOUT = 'ERROR')");
  EXPECT_EQ(error_of(atmosphere, -5000.0), "no error");
  // Inside the range ERROR and CLAMP are the same model, bit for bit.
  expect_same(atmosphere.evaluate(-4999.0), Us1976Atmosphere().evaluate(-4999.0));
  expect_same(atmosphere.evaluate(12345.0), Us1976Atmosphere().evaluate(12345.0));
  EXPECT_EQ(atmosphere.clamp_count(), 0u);
}

TEST(AltitudeRange, Us1962AndPatrick1963FollowThePolicyBelowTheirFloors) {
  Us1962Settings settings;
  const Us1962Atmosphere clamp(settings);
  EXPECT_EQ(clamp.altitude_range().floor_m, -5000.0);
  expect_same(clamp.evaluate(-7000.0), clamp.evaluate(-5000.0));
  EXPECT_EQ(clamp.clamp_count(), 1u);
  settings.outside = AltitudeOutside::error;
  EXPECT_NE(error_of(Us1962Atmosphere(settings), -7000.0)
                .find("atmosphere 'US1962': altitude ALTITO = -7000 m is outside the model's range [-5000, inf] m"),
            std::string::npos);

  // PATRICK1963's table starts at sea level (1017.0147 mb, 1.1835467 kg/m^3, its first row).
  const Patrick1963Atmosphere patrick;
  EXPECT_EQ(patrick.altitude_range().floor_m, 0.0);
  const AtmosphereState sea_level = patrick.evaluate(0.0);
  EXPECT_DOUBLE_EQ(sea_level.pressure_Pa, 101701.47);
  EXPECT_DOUBLE_EQ(sea_level.density_kg_m3, 1.1835467);
  expect_same(patrick.evaluate(-100.0), sea_level);
  EXPECT_EQ(patrick.clamp_count(), 1u);
  const Patrick1963Atmosphere strict(Patrick1963Atmosphere::tabulated_rows(), AltitudeOutside::error);
  EXPECT_NE(error_of(strict, -100.0).find("ATMOSPHERE_ALTITUDE_OUT_OF_RANGE: atmosphere 'PATRICK1963'"),
            std::string::npos);
}

TEST(AltitudeRange, TheFactoryPassesThePolicyOnAndTheOtherModelsHaveNoRange) {
  Us1976Settings us76;
  us76.outside = AltitudeOutside::error;
  EXPECT_NE(error_of(*make_atmosphere(us76), -6000.0).find("ATMOSPHERE_ALTITUDE_OUT_OF_RANGE"), std::string::npos);
  Patrick1963Settings patrick;
  patrick.outside = AltitudeOutside::error;
  EXPECT_NE(error_of(*make_atmosphere(patrick), -1.0).find("ATMOSPHERE_ALTITUDE_OUT_OF_RANGE"), std::string::npos);
  EXPECT_EQ(error_of(*make_atmosphere(Us1976Settings{}), -6000.0), "no error");
  const auto exponential = make_atmosphere(ExponentialSettings{});
  EXPECT_EQ(exponential->altitude_range().floor_m, -std::numeric_limits<double>::infinity());
  (void)exponential->evaluate(-1.0e5);
  EXPECT_EQ(exponential->clamp_count(), 0u);
}

math::TableSpec counted_altitude_table(const char* name, std::vector<double> values) {
  math::TableSpec spec;
  spec.name = name;
  spec.argument_names = {"ALTITO"};
  spec.breakpoints = {{0.0, 10000.0}};
  spec.values = std::move(values);
  spec.outside = math::OutOfRange::clamp_count;  // the deck's OUTSIDE = 'CLAMP'
  return spec;
}

TEST(AltitudeRange, ClampCountsAreCollectedUnderTheModelsAndTablesNames) {
  // The end-of-run report's entries (issue 18): the floor's count under the model's name.
  const Us1976Atmosphere us76;
  (void)us76.evaluate(-6000.0);
  (void)us76.evaluate(-7000.0);
  (void)us76.evaluate(1000.0);
  math::TableClampCounts counts;
  us76.add_clamp_counts(counts);
  ASSERT_EQ(counts.size(), 1U);
  EXPECT_EQ(counts[0].table, "US1976");
  EXPECT_EQ(counts[0].count, 2U);

  // A tabulated atmosphere: its tables' counts under their names (0 to 10 km; 12 km is above).
  TableAtmosphereSettings table;
  table.pressure_Pa = counted_altitude_table("P", {101325.0, 26500.0});
  table.temperature_K = counted_altitude_table("T", {288.15, 223.25});
  const auto tabulated = make_atmosphere(table);
  (void)tabulated->evaluate(12000.0);
  (void)tabulated->evaluate(5000.0);
  math::TableClampCounts table_counts;
  tabulated->add_clamp_counts(table_counts);
  ASSERT_EQ(table_counts.size(), 2U);
  EXPECT_EQ(table_counts[0].table, "P");
  EXPECT_EQ(table_counts[0].count, 1U);
  EXPECT_EQ(table_counts[1].table, "T");
  EXPECT_EQ(table_counts[1].count, 1U);

  // A wind table: 3 look-ups beyond 10 km.
  Diagnostics diags;
  const auto wind = make_wind(WindComponentSettings{counted_altitude_table("WN", {0.0, 10.0}), std::nullopt,
                                                    std::nullopt, 1.0},
                              diags);
  ASSERT_TRUE(wind.has_value());
  for (const double h : {11000.0, 20000.0, 5000.0, 30000.0}) (void)wind->wind_G(h);
  math::TableClampCounts wind_counts;
  wind->add_clamp_counts(wind_counts);
  ASSERT_EQ(wind_counts.size(), 1U);
  EXPECT_EQ(wind_counts[0].table, "WN");
  EXPECT_EQ(wind_counts[0].count, 3U);
}

}  // namespace
}  // namespace openpost::atmosphere
