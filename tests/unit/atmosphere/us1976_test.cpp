// The 1976 U.S. Standard Atmosphere against ../shared/reference/us1976_reference.csv (values
// computed from the defining equations to 86 km, published table values above; numerical_data.md
// 3.3) and the NESC check-case figures (../shared/refdata/nesc/README.md section 1.4).

#include "openpost/atmosphere/us1976.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "openpost/atmosphere/gas.hpp"
#include "openpost/core/units.hpp"
#include "reference_data.hpp"

namespace openpost::atmosphere {
namespace {

using test::ReferenceCsv;
using test::relative;

TEST(Us1976, MatchesTheDefiningEquationsAndPublishedValuesBelow86Km) {
  std::optional<ReferenceCsv> csv;
  test::read_reference_csv("us1976_reference.csv", csv);
  if (!csv) return;
  const Us1976Atmosphere atmosphere;
  double worst_computed = 0.0, worst_published = 0.0;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < csv->size(); ++i) {
    const double z_km = *csv->number(i, "z_geometric_km");
    if (z_km > 86.0) continue;
    ++rows;
    const AtmosphereState air = atmosphere.evaluate(z_km * 1000.0);
    // The computed columns are this model's definition printed to 6 figures (rounding <= 5e-6):
    // 1e-5 allows for the CSV's rounding and nothing else.
    const double computed[] = {relative(air.temperature_K, *csv->number(i, "T_kinetic_K")),
                               relative(air.pressure_Pa, *csv->number(i, "p_Pa")),
                               relative(air.density_kg_m3, *csv->number(i, "rho_kg_m3")),
                               relative(air.speed_of_sound_m_s, *csv->number(i, "a_m_s"))};
    for (const double e : computed) {
      EXPECT_NEAR(e, 0.0, 1e-5) << "Z = " << z_km << " km";
      worst_computed = std::max(worst_computed, std::abs(e));
    }
    // Published figures have 5 significant figures; the tolerance is 1e-4 below 86 km.
    const std::pair<double, const char*> published[] = {{air.temperature_K, "published_T_K"},
                                                        {air.pressure_Pa, "published_p_Pa"},
                                                        {air.density_kg_m3, "published_rho_kg_m3"},
                                                        {air.speed_of_sound_m_s, "published_a_m_s"}};
    for (const auto& [value, column] : published) {
      if (const auto expected = csv->number(i, column)) {
        EXPECT_NEAR(relative(value, *expected), 0.0, 1e-4) << column << " at Z = " << z_km << " km";
        worst_published = std::max(worst_published, std::abs(relative(value, *expected)));
      }
    }
  }
  EXPECT_EQ(rows, 40U);  // every row of the CSV from -5 to 86 km
  std::printf("US1976 below 86 km: max rel. error %.2e vs definition, %.2e vs published\n", worst_computed,
              worst_published);
}

TEST(Us1976, MatchesThePublishedTableFrom86To1000Km) {
  std::optional<ReferenceCsv> csv;
  test::read_reference_csv("us1976_reference.csv", csv);
  if (!csv) return;
  const Us1976Atmosphere atmosphere;
  double worst_T = 0.0, worst_p = 0.0, worst_rho = 0.0;
  for (std::size_t i = 0; i < csv->size(); ++i) {
    const double z_km = *csv->number(i, "z_geometric_km");
    if (z_km <= 86.0) continue;
    const AtmosphereState air = atmosphere.evaluate(z_km * 1000.0);
    // T: the defining equations reproduce every published T to 0.005 K (numerical_data.md 3.4).
    const double dT = air.temperature_K - *csv->number(i, "T_kinetic_K");
    EXPECT_NEAR(dT, 0.0, 0.005) << "Z = " << z_km << " km";
    // p: published to 5 figures; the 1e-3 above 86 km.
    const double dp = relative(air.pressure_Pa, *csv->number(i, "p_Pa"));
    EXPECT_NEAR(dp, 0.0, 1e-3) << "Z = " << z_km << " km";
    // rho: the published figure's rounding (4 figures: up to 5e-4), plus that of the table's M,
    // which this model's rho = p M / (R* T) inherits (0.01 kg/kmol: 1.3e-3 at 1000 km, M = 3.94).
    const double M = *csv->number(i, "M_kg_kmol");
    const double drho = relative(air.density_kg_m3, *csv->number(i, "rho_kg_m3"));
    EXPECT_NEAR(drho, 0.0, csv->rounding(i, "rho_kg_m3") + 0.005 / M) << "Z = " << z_km << " km";
    worst_T = std::max(worst_T, std::abs(dT));
    worst_p = std::max(worst_p, std::abs(dp));
    worst_rho = std::max(worst_rho, std::abs(drho));
  }
  std::printf("US1976 86-1000 km: max |dT| %.4f K, max rel. error p %.2e, rho %.2e\n", worst_T, worst_p, worst_rho);
}

TEST(Us1976Thermosphere, InterpolationBetweenTableRowsIsAccurate) {
  // Build the thermosphere from every other published row and compare at the rows left out:
  // the error measured there, at twice the table's spacing, bounds the error of the full table
  // between its rows (the cubic's error shrinks as spacing^4: 16 times smaller).
  const auto rows = Us1976Thermosphere::published_rows();
  std::vector<Us1976TableRow> kept;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i % 2 == 0 || i + 1 == rows.size()) kept.push_back(rows[i]);
  }
  const Us1976Thermosphere thinned(kept);
  const Us1976Thermosphere full;
  double worst_p = 0.0, worst_rho = 0.0;
  for (std::size_t i = 1; i + 1 < rows.size(); i += 2) {
    const AtmosphereState air = thinned.evaluate(rows[i].altitude_m);
    const AtmosphereState exact = full.evaluate(rows[i].altitude_m);
    worst_p = std::max(worst_p, std::abs(relative(air.pressure_Pa, rows[i].pressure_Pa)));
    worst_rho = std::max(worst_rho, std::abs(relative(air.density_kg_m3, exact.density_kg_m3)));
  }
  // Measured 1.5e-3 (p, at 130 km) and 1.8e-3 (rho, through M, at 925 km): 2e-3 is the bound.
  EXPECT_LT(worst_p, 2e-3);
  EXPECT_LT(worst_rho, 2e-3);
  std::printf("US1976 thermosphere at doubled spacing: max rel. error p %.2e, rho %.2e\n", worst_p, worst_rho);
}

TEST(Us1976, NescCheckCaseAirDataAt30000Ft) {
  // NESC README 1.4: at 30 000 ft geometric (H = 9130.87 m'), T = 228.79937 K,
  // rho = 8.90686e-4 slug/ft^3, p = 629.668 lbf/ft^2; each printed to the last digit shown.
  const AtmosphereState air = Us1976Atmosphere().evaluate(30000.0 * kFoot_m);
  EXPECT_NEAR(air.temperature_K, 228.79937, 1e-5);
  EXPECT_NEAR(air.density_kg_m3 * kFoot_m * kFoot_m * kFoot_m / kSlug_kg, 8.90686e-4, 0.6e-9);
  EXPECT_NEAR(air.pressure_Pa * kFoot_m * kFoot_m / kPoundForce_N, 629.668, 0.6e-3);
}

TEST(Us1976, EnglishTablesConstantsReproduceNescSim05AirData) {
  // NESC check case 9, SIM 05 (../shared/refdata/nesc/Atmos_09_EastwardCannonball/
  // Atmos_09_sim_05.csv, rows t = 0, 10, 20 s): altitudeMsl_ft, then the recorded temperature
  // (degR), pressure (lbf/ft^2), density (slug/ft^3) and speed of sound (ft/s). SIM 05 evaluates
  // the 1976 standard with the English tables' P0 = 2116.22, rho0 = 0.0023769, g0 = 32.17405
  // (README 1.4); with those constants the model gives its values to rounding (1e-13 relative:
  // the pressure's power law amplifies the constants' last bits a little).
  struct Row {
    double altitude_ft, temperature_R, pressure_psf, density_slug_ft3, speed_of_sound_ft_s;
  };
  const Row rows[] = {
      {0.0, 518.67, 2116.22, 0.002376899999999995, 1116.4492075028113},
      {7306.603367831558, 492.62260887227836, 1614.176084357124, 0.0019088763346151525, 1088.0543139409683},
      {10423.947573367506, 481.51510576665464, 1431.8395774898756, 0.0017323102363797525, 1075.7178205532255},
  };
  const Us1976Atmosphere english(Us1976Constants::english_tables);
  const Us1976Atmosphere si;
  for (const Row& row : rows) {
    const AtmosphereState air = english.evaluate(row.altitude_ft * kFoot_m);
    EXPECT_NEAR(relative(air.temperature_K / kRankine_K, row.temperature_R), 0.0, 1e-13) << row.altitude_ft;
    EXPECT_NEAR(relative(air.pressure_Pa * kFoot_m * kFoot_m / kPoundForce_N, row.pressure_psf), 0.0, 1e-13);
    EXPECT_NEAR(relative(air.density_kg_m3 * kFoot_m * kFoot_m * kFoot_m / kSlug_kg, row.density_slug_ft3), 0.0, 1e-13);
    EXPECT_NEAR(relative(air.speed_of_sound_m_s / kFoot_m, row.speed_of_sound_ft_s), 0.0, 1e-13);
    // The SI definition is 1.1 to 4.2 ppm less dense here (README 1.4).
    const double ppm = 1e6 * relative(air.density_kg_m3, si.evaluate(row.altitude_ft * kFoot_m).density_kg_m3);
    EXPECT_GT(ppm, 1.0);
    EXPECT_LT(ppm, 4.3);
  }
}

TEST(Us1976, SeaLevelViscosityIsTheStandardsMu0) {
  // 1976 standard mu0 = 1.7894e-5 kg/(m s) (numerical_data.md 3.1), 5 figures.
  EXPECT_NEAR(Us1976Atmosphere().evaluate(0.0).dynamic_viscosity_Pa_s, 1.7894e-5, 0.6e-9);
}

TEST(Us1976, IsContinuousWhereItsPiecesMeet) {
  // At 86 km (layers to thermosphere, joined through the standard's P_7 and M(86 km)), at the
  // 80-km start of the M/M0 table, and at 1000 km (table to isothermal continuation).
  const Us1976Atmosphere atmosphere;
  for (const double z : {80000.0, 86000.0, 1000000.0}) {
    const AtmosphereState below = atmosphere.evaluate(z - 1e-3);
    const AtmosphereState above = atmosphere.evaluate(z + 1e-3);
    EXPECT_NEAR(relative(above.pressure_Pa, below.pressure_Pa), 0.0, 1e-6) << z;
    EXPECT_NEAR(relative(above.density_kg_m3, below.density_kg_m3), 0.0, 1e-6) << z;
    EXPECT_NEAR(above.temperature_K - below.temperature_K, 0.0, 1e-4) << z;
  }
  EXPECT_LT(atmosphere.evaluate(1200e3).density_kg_m3, atmosphere.evaluate(1000e3).density_kg_m3);
}

}  // namespace
}  // namespace openpost::atmosphere
