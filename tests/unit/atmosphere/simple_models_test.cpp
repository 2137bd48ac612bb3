// Vacuum, exponential and table-lookup atmospheres (Eq. IV-5). Expected values are closed forms
// of the settings, or the benchmark problems' own data (../shared/refdata/benchmarks/README.md).

#include "openpost/atmosphere/simple_models.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "openpost/atmosphere/factory.hpp"
#include "openpost/core/units.hpp"

namespace openpost::atmosphere {
namespace {

math::TableSpec altitude_table(const char* name, std::vector<double> altitudes_m, std::vector<double> values) {
  math::TableSpec spec;
  spec.name = name;
  spec.argument_names = {"ALTITO"};
  spec.breakpoints = {std::move(altitudes_m)};
  spec.values = std::move(values);
  return spec;
}

TEST(Vacuum, HasNoAirAndMachZero) {
  const auto vacuum = make_atmosphere(NoAtmosphereSettings{});
  const AtmosphereState air = vacuum->evaluate(1e4);
  EXPECT_EQ(air.pressure_Pa, 0.0);
  EXPECT_EQ(air.density_kg_m3, 0.0);
  EXPECT_EQ(air.speed_of_sound_m_s, 0.0);
  EXPECT_EQ(mach_number(7000.0, air.speed_of_sound_m_s), 0.0);
  EXPECT_DOUBLE_EQ(mach_number(680.0, 340.0), 2.0);
}

TEST(Exponential, DeltaIiiBenchmarkDensity) {
  // Benchmarks README section 1.1: rho = 1.225 exp(-h/7200) kg/m^3, h = |r| - Re.
  const auto atmosphere = make_atmosphere(ExponentialSettings{});
  for (const double h : {0.0, 7200.0, 50000.0}) {
    EXPECT_NEAR(atmosphere->evaluate(h).density_kg_m3 / (1.225 * std::exp(-h / 7200.0)), 1.0, 1e-15) << h;
  }
}

TEST(Exponential, ShuttleReentryBenchmarkDensityInEnglishUnits) {
  // Benchmarks README section 2.1: rho0 = 0.002378 slug/ft^3, hr = 23 800 ft, at the entry
  // interface h = 260 000 ft.
  ExponentialSettings settings;
  settings.reference_density_kg_m3 = 0.002378 * kSlug_kg / (kFoot_m * kFoot_m * kFoot_m);
  settings.scale_height_m = 23800.0 * kFoot_m;
  const auto atmosphere = make_atmosphere(settings);
  const double rho_slug_ft3 =
      atmosphere->evaluate(260000.0 * kFoot_m).density_kg_m3 * kFoot_m * kFoot_m * kFoot_m / kSlug_kg;
  EXPECT_NEAR(rho_slug_ft3 / (0.002378 * std::exp(-260000.0 / 23800.0)), 1.0, 1e-14);
}

TEST(Exponential, IsothermalGasLawAndGivenSpeedOfSound) {
  ExponentialSettings settings;
  settings.temperature_K = 250.0;
  const AtmosphereState air = make_atmosphere(settings)->evaluate(3000.0);
  const double R = kGasConstant_J_kmol_K / kSeaLevelMolecularWeight_kg_kmol;
  EXPECT_DOUBLE_EQ(air.temperature_K, 250.0);
  EXPECT_NEAR(air.pressure_Pa / (air.density_kg_m3 * R * 250.0), 1.0, 1e-15);
  EXPECT_NEAR(air.speed_of_sound_m_s, std::sqrt(1.4 * R * 250.0), 1e-12);
  // Unset temperature: the one that makes the profile hydrostatic, so p = rho g0 H.
  const AtmosphereState hydrostatic = make_atmosphere(ExponentialSettings{})->evaluate(3000.0);
  EXPECT_NEAR(hydrostatic.pressure_Pa / (hydrostatic.density_kg_m3 * kStandardGravity_m_s2 * 7200.0), 1.0, 1e-15);
  settings.speed_of_sound_m_s = 300.0;
  EXPECT_DOUBLE_EQ(make_atmosphere(settings)->evaluate(0.0).speed_of_sound_m_s, 300.0);
}

TEST(TableAtmosphere, GasLawFillsOmittedDensityAndSpeedOfSound) {
  // Eq. IV-5 with a Mars-like gas (gamma 1.29, M 43.34): rho = P M/(R* T), C_s = (gamma R* T/M)^(1/2).
  TableAtmosphereSettings settings;
  settings.pressure_Pa = altitude_table("P", {0.0, 10000.0}, {600.0, 300.0});
  settings.temperature_K = altitude_table("T", {0.0, 10000.0}, {210.0, 200.0});
  settings.gamma = 1.29;
  settings.molecular_weight_kg_kmol = 43.34;
  const AtmosphereState air = make_atmosphere(settings)->evaluate(5000.0);
  EXPECT_DOUBLE_EQ(air.pressure_Pa, 450.0);  // linear between the breakpoints
  EXPECT_DOUBLE_EQ(air.temperature_K, 205.0);
  EXPECT_NEAR(air.density_kg_m3, 450.0 * 43.34 / (kGasConstant_J_kmol_K * 205.0), 1e-15);
  EXPECT_NEAR(air.speed_of_sound_m_s, std::sqrt(1.29 * kGasConstant_J_kmol_K * 205.0 / 43.34), 1e-12);
}

TEST(TableAtmosphere, GivenDensityAndSpeedOfSoundTablesAreUsed) {
  TableAtmosphereSettings settings;
  settings.pressure_Pa = altitude_table("P", {0.0, 10000.0}, {101325.0, 26500.0});
  settings.temperature_K = altitude_table("T", {0.0, 10000.0}, {288.15, 223.25});
  settings.density_kg_m3 = altitude_table("RHO", {0.0, 10000.0}, {1.2, 0.4});
  settings.speed_of_sound_m_s = altitude_table("CS", {0.0, 10000.0}, {340.0, 300.0});
  const AtmosphereState air = make_atmosphere(settings)->evaluate(2500.0);
  EXPECT_DOUBLE_EQ(air.density_kg_m3, 1.0);
  EXPECT_DOUBLE_EQ(air.speed_of_sound_m_s, 330.0);
}

}  // namespace
}  // namespace openpost::atmosphere
