// A phase's deck inputs become the planet, gravity, atmosphere and wind models' own settings.

#include "openpost/input/environment_settings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <numbers>

#include "openpost/atmosphere/factory.hpp"
#include "openpost/atmosphere/gas.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/planet/presets.hpp"

namespace openpost::input {
namespace {

namespace fs = std::filesystem;

Deck read_good(const std::string& name) {
  Diagnostics d;
  auto deck = read_deck((fs::path(OPENPOST_TEST_DECKS_DIR) / "good" / name).string(), d);
  EXPECT_TRUE(deck.has_value());
  return deck.value_or(Deck{});
}

std::vector<std::string_view> choices_of(std::string_view input) {
  const auto& c = input_spec(*find_input(GroupKind::gendat, input)).choices;
  return {c.begin(), c.end()};
}

TEST(EnvironmentSettings, DeckChoicesAreTheModelsNames) {
  const auto planets = planet::planet_preset_names();
  const auto gravity = planet::gravity_model_names();
  const auto atmospheres = atmosphere::atmosphere_names();
  EXPECT_EQ(choices_of("PLANET"), std::vector<std::string_view>(planets.begin(), planets.end()));
  EXPECT_EQ(choices_of("GRAV"), std::vector<std::string_view>(gravity.begin(), gravity.end()));
  EXPECT_EQ(choices_of("ATMOS"), std::vector<std::string_view>(atmospheres.begin(), atmospheres.end()));
}

TEST(EnvironmentSettings, SchemaDefaultsAreTheModelsDefaults) {
  const InputSet none;
  const atmosphere::ExponentialSettings exponential;
  EXPECT_EQ(*none.real(input_id("RHO0")), exponential.reference_density_kg_m3);
  EXPECT_EQ(*none.real(input_id("HSCALE")), exponential.scale_height_m);
  EXPECT_EQ(*none.real(input_id("HREF")), exponential.reference_altitude_m);
  EXPECT_EQ(*none.real(input_id("GAMATM")), atmosphere::kAirSpecificHeatRatio);
  EXPECT_EQ(*none.real(input_id("MOLWT")), atmosphere::kSeaLevelMolecularWeight_kg_kmol);
  EXPECT_DOUBLE_EQ(*none.real(input_id("WINDAB")), atmosphere::kMeteorologicalAzimuthBias_rad);
  EXPECT_EQ(*none.text(input_id("PLANET")), planet::planet_preset_names().front());  // POST's default
}

TEST(EnvironmentSettings, NescCase6IsWgs84WithJ2AndThe1976Atmosphere) {
  const Deck deck = read_good("nesc_case6_english.deck");
  Diagnostics d;
  const auto env = environment_settings(deck, deck.phases[0], d);
  ASSERT_TRUE(env.has_value());
  EXPECT_EQ(env->planet.equatorial_radius_m, planet::kWgs84.equatorial_radius_m);
  EXPECT_EQ(env->planet.j2, planet::kWgs84.j2);
  EXPECT_EQ(std::get<planet::ZonalGravitySettings>(env->gravity).max_degree, 2);
  EXPECT_EQ(atmosphere::atmosphere_name(env->atmosphere), "US1976");
  EXPECT_TRUE(std::holds_alternative<atmosphere::CalmWindSettings>(env->wind));
}

TEST(EnvironmentSettings, OverridesReplacePresetValuesInDeckUnits) {
  const std::string text =
      "$GENDAT UNITS = 'ENGLISH', PLANET = 'SPHERE', RE = 1.1E7, RP = 1.1E7, MU = 1.5E15, OMEGA = 0.01,\n"
      "  GRAV = 'POINT', ATMOS = 'EXPONENTIAL', RHO0 = 0.0002, HSCALE = 36000.0,\n"
      "  GDLAT = 0.0, LONG = 0.0, ALTITO = 0.0, VELR = 0.0, FESN = 2 $END\n"
      "$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END\n";
  Diagnostics d;
  const auto deck = read_deck_text(text, "mars_like.deck", d);
  ASSERT_TRUE(deck.has_value()) << (d.empty() ? "" : format_diagnostic(d.items().front()));
  const auto env = environment_settings(*deck, deck->phases[0], d);
  ASSERT_TRUE(env.has_value());
  EXPECT_DOUBLE_EQ(env->planet.equatorial_radius_m, 1.1e7 * 0.3048);
  EXPECT_DOUBLE_EQ(env->planet.mu_m3_s2, 1.5e15 * 0.3048 * 0.3048 * 0.3048);
  EXPECT_DOUBLE_EQ(env->planet.rotation_rate_rad_s, 0.01 * std::numbers::pi / 180.0);  // OMEGA in deg/s
  EXPECT_EQ(env->planet.j2, 0.0);                                                      // SPHERE's
  EXPECT_TRUE(std::holds_alternative<planet::PointMassGravitySettings>(env->gravity));
  const auto& e = std::get<atmosphere::ExponentialSettings>(env->atmosphere);
  EXPECT_DOUBLE_EQ(e.reference_density_kg_m3, 0.0002 * 515.3788183931961);  // slug/ft^3
  EXPECT_DOUBLE_EQ(e.scale_height_m, 36000.0 * 0.3048);
  EXPECT_FALSE(e.temperature_K.has_value());
}

// PLANET = 'SPHERE' is round with RE = RP = 6 371 007.1809 m (docs/planet.md): RE alone makes an
// ellipsoid of flattening 1 - 6371007.1809 / 6378137 = 1.1177e-3, which the check says where RE is
// given; RE and RP both, or neither, say nothing.
TEST(EnvironmentSettings, ASphereGivenOneRadiusOnlyIsNoSphereAndSaysSo) {
  const auto warnings_of = [](const std::string& radii) {
    const std::string text = "$GENDAT PLANET = 'SPHERE', " + radii +
                             " GRAV = 'POINT', ATMOS = 'NONE',\n"
                             "  GDLAT = 0.0, LONG = 0.0, ALTITO = 0.0, VELR = 0.0, FESN = 2 $END\n"
                             "$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END\n";
    Diagnostics d;  // the reader's validation forms each phase's environment
    EXPECT_TRUE(read_deck_text(text, "sphere.deck", d).has_value());
    return d;
  };
  const Diagnostics alone = warnings_of("RE = 6378137.0,");
  ASSERT_EQ(alone.items().size(), 1u);
  const Diagnostic& w = alone.items().front();
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.id, "PLANET_SPHERE_NOT_ROUND");
  EXPECT_EQ(w.loc.line, 1u);
  EXPECT_EQ(w.loc.column, 28u);  // RE
  EXPECT_NE(w.message.find("flattening 0.00112"), std::string::npos) << w.message;
  EXPECT_TRUE(warnings_of("RE = 6378137.0, RP = 6378137.0,").empty());
  EXPECT_TRUE(warnings_of("").empty());
}

TEST(EnvironmentSettings, WindsAndTabulatedAtmospherePerPhase) {
  const Deck deck = read_good("wind_and_table_atmosphere.deck");
  Diagnostics d;
  const auto first = environment_settings(deck, deck.phases[0], d);
  ASSERT_TRUE(first.has_value());
  const auto& w = std::get<atmosphere::WindSpeedAzimuthSettings>(first->wind);
  EXPECT_DOUBLE_EQ(w.speed_m_s.values[0], 20.0 * 0.3048);
  EXPECT_DOUBLE_EQ(w.azimuth_rad.values[0], 1.5 * std::numbers::pi);  // 270 deg: from the west
  EXPECT_DOUBLE_EQ(w.azimuth_bias_rad, std::numbers::pi);              // meteorological default
  EXPECT_EQ(w.speed_m_s.argument_names, std::vector<std::string>{"ALTITO"});
  // Event 2 switches the speed/azimuth wind off ('') and gives a North component instead, and
  // flies a tabulated atmosphere.
  const auto second = environment_settings(deck, deck.phases[1], d);
  ASSERT_TRUE(second.has_value());
  const auto& c = std::get<atmosphere::WindComponentSettings>(second->wind);
  ASSERT_TRUE(c.north_m_s.has_value());
  EXPECT_FALSE(c.east_m_s.has_value());
  const auto& t = std::get<atmosphere::TableAtmosphereSettings>(second->atmosphere);
  EXPECT_DOUBLE_EQ(t.pressure_Pa.values[0], 2116.2 * 47.88025898033584);  // lbf/ft^2
  EXPECT_DOUBLE_EQ(t.temperature_K.values[0], 518.7 * 5.0 / 9.0);          // degR
  EXPECT_DOUBLE_EQ(t.pressure_Pa.breakpoints[0][1], 5.0e4 * 0.3048);
  EXPECT_TRUE(d.empty());
}

// The US1962 settings and the model built from a deck's $GENDAT.
std::pair<atmosphere::Us1962Settings, double> us1962_temperature_at_10_km(const std::string& gendat) {
  const std::string text = "$GENDAT " + gendat + " ATMOS = 'US1962', GDLAT = 0.0, LONG = 0.0, ALTITO = 0.0,\n"
                           "  VELR = 0.0, FESN = 2 $END\n"
                           "$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END\n";
  Diagnostics d;
  const auto deck = read_deck_text(text, "us1962.deck", d);
  EXPECT_TRUE(deck.has_value()) << (d.empty() ? "" : format_diagnostic(d.items().front()));
  if (!deck) return {};
  const auto env = environment_settings(*deck, deck->phases[0], d);
  EXPECT_TRUE(env.has_value());
  if (!env) return {};
  const auto model = atmosphere::make_atmosphere(env->atmosphere);
  return {std::get<atmosphere::Us1962Settings>(env->atmosphere), model->evaluate(10000.0).temperature_K};
}

TEST(EnvironmentSettings, Atm62PostTakesTheGeopotentialRadiusFromThePhasesPlanet) {
  // Eq. IV-6: H = R h / (R + h) with R = (RE + RP)/2 (manual p. IV-5/6) under ATM62 = 'POST', the
  // default. Below 11 km' T_M = 288.15 K - 0.0065 K/m' H (Table IV-1: 518.67 degR,
  // -0.35661600e-2 degR/ft). Hand values at h = 10 km:
  //   RE = 3100 km, RP = 2900 km: R = 3000 km, H = 3e6 * 1e4 / 3.01e6 = 9966.777408637874 m,
  //     T_M = 223.3659468438538 K;
  //   Fisher 1960 (2.0925741e7, 2.0855590e7 ft): R = 6367474.8444 m, H = 9984.3198127096 m,
  //     T_M = 223.25192121738758 K.
  const auto [small, small_T] = us1962_temperature_at_10_km("PLANET = 'SPHERE', RE = 3.1E6, RP = 2.9E6,");
  EXPECT_DOUBLE_EQ(small.geopotential_radius_m, 3.0e6);
  EXPECT_EQ(small.thermosphere, atmosphere::Us1962Thermosphere::post_table_iv1);
  EXPECT_NEAR(small_T, 223.3659468438538, 1e-9);
  const auto [fisher, fisher_T] = us1962_temperature_at_10_km("ATM62 = 'POST',");
  EXPECT_DOUBLE_EQ(fisher.geopotential_radius_m, 6367474.8444);
  EXPECT_NEAR(fisher_T, 223.25192121738758, 1e-9);
}

TEST(EnvironmentSettings, Atm62StandardKeepsTheStandardsRadiusWhateverThePlanet) {
  // ATM62 = 'STANDARD': r0 = 6356.766 km (numerical_data.md), also on the 3000 km planet:
  // H = 6356766 * 1e4 / 6366766 = 9984.293438772525 m, T_M = 223.25209264797857 K (hand).
  const auto [standard, standard_T] =
      us1962_temperature_at_10_km("PLANET = 'SPHERE', RE = 3.1E6, RP = 2.9E6, ATM62 = 'STANDARD',");
  EXPECT_EQ(standard.geopotential_radius_m, atmosphere::kStandardEarthRadius_m);
  EXPECT_EQ(standard.thermosphere, atmosphere::Us1962Thermosphere::standard_geometric);
  EXPECT_NEAR(standard_T, 223.25209264797857, 1e-9);
}

TEST(EnvironmentSettings, AtmoutSetsTheAltitudePolicyOfTheModelsWithAFloor) {
  // ATMOUT = 'ERROR' reaches US1976, US1962 and PATRICK1963; the default is CLAMP.
  for (const std::string model : {"US1976", "US1962", "PATRICK1963"}) {
    for (const bool error : {false, true}) {
      const std::string text = "$GENDAT ATMOS = '" + model + "'," + (error ? " ATMOUT = 'ERROR'," : "") +
                               " GDLAT = 0.0, LONG = 0.0, ALTITO = 0.0, VELR = 0.0, FESN = 2 $END\n"
                               "$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END\n";
      Diagnostics d;
      const auto deck = read_deck_text(text, "atmout.deck", d);
      ASSERT_TRUE(deck.has_value()) << (d.empty() ? "" : format_diagnostic(d.items().front()));
      const auto env = environment_settings(*deck, deck->phases[0], d);
      ASSERT_TRUE(env.has_value());
      const auto atmosphere = atmosphere::make_atmosphere(env->atmosphere);
      SCOPED_TRACE(model + (error ? " ERROR" : " CLAMP"));
      EXPECT_EQ(atmosphere->outside(), error ? atmosphere::AltitudeOutside::error : atmosphere::AltitudeOutside::clamp);
    }
  }
}

}  // namespace
}  // namespace openpost::input
