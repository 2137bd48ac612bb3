// The 1963 Patrick AFB atmosphere as reconstructed (docs/atmosphere.md): the tabulated levels of
// ../shared/reference/patrick_afb_1963_tabulated.csv, the interpolation between them, and the
// manual's formulation above 83 km (Eq. IV-11 to IV-15, Table IV-3).

#include "openpost/atmosphere/patrick1963.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "openpost/atmosphere/us1962.hpp"
#include "reference_data.hpp"

namespace openpost::atmosphere {
namespace {

using test::ReferenceCsv;
using test::relative;

TEST(Patrick1963, ReproducesEveryTabulatedLevel) {
  // The table is the model's data below 66 km: the CSV's p and rho come back to rounding, and
  // its derived T to the rounding of its two decimals (up to 2.5e-5 relative).
  std::optional<ReferenceCsv> csv;
  test::read_reference_csv("patrick_afb_1963_tabulated.csv", csv);
  if (!csv) return;
  const Patrick1963Atmosphere atmosphere;
  ASSERT_EQ(csv->size(), Patrick1963Atmosphere::tabulated_rows().size());
  for (std::size_t i = 0; i < csv->size(); ++i) {
    const double z = *csv->number(i, "altitude_m");
    const AtmosphereState air = atmosphere.evaluate(z);
    EXPECT_NEAR(relative(air.pressure_Pa, *csv->number(i, "p_mb") * 100.0), 0.0, 1e-12) << z;
    EXPECT_NEAR(relative(air.density_kg_m3, *csv->number(i, "rho_kg_m3")), 0.0, 1e-12) << z;
    EXPECT_NEAR(relative(air.temperature_K, *csv->number(i, "T_derived_K_p_over_rhoR")), 0.0,
                csv->rounding(i, "T_derived_K_p_over_rhoR"))
        << z;
  }
}

TEST(Patrick1963, InterpolationBetweenTabulatedLevelsIsAccurate) {
  // Thin the table to every other level and compare at the levels left out: the error at twice
  // the spacing bounds the full table's (cubic in ln p and ln rho: 16 times smaller).
  const auto rows = Patrick1963Atmosphere::tabulated_rows();
  std::vector<Patrick1963Row> kept;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i % 2 == 0 || i + 1 == rows.size()) kept.push_back(rows[i]);
  }
  const Patrick1963Atmosphere thinned(kept);
  double worst_p = 0.0, worst_rho = 0.0;
  for (std::size_t i = 1; i + 1 < rows.size(); i += 2) {
    const AtmosphereState air = thinned.evaluate(rows[i].altitude_m);
    worst_p = std::max(worst_p, std::abs(relative(air.pressure_Pa, rows[i].pressure_mb * 100.0)));
    worst_rho = std::max(worst_rho, std::abs(relative(air.density_kg_m3, rows[i].density_kg_m3)));
  }
  // Measured 7.3e-4 (p, at 28 km) and 3.3e-3 (rho, at the 18-km tropopause kink); linear
  // interpolation of the logarithms would give 3.5e-3 and 6.6e-3.
  EXPECT_LT(worst_p, 1e-3);
  EXPECT_LT(worst_rho, 4e-3);
  std::printf("PATRICK1963 at doubled spacing: max rel. error p %.2e, rho %.2e\n", worst_p, worst_rho);
}

TEST(Patrick1963, IsContinuousAtTheTableTopAndEveryUpperBase) {
  const Patrick1963Atmosphere atmosphere;
  for (const LayerBase& base : atmosphere.upper_layers()) {
    const AtmosphereState below = atmosphere.evaluate(base.altitude_m - 1e-3);
    const AtmosphereState above = atmosphere.evaluate(base.altitude_m + 1e-3);
    EXPECT_NEAR(relative(above.pressure_Pa, below.pressure_Pa), 0.0, 1e-6) << base.altitude_m;
    EXPECT_NEAR(relative(above.density_kg_m3, below.density_kg_m3), 0.0, 1e-6) << base.altitude_m;
    EXPECT_NEAR(above.temperature_K - below.temperature_K, 0.0, 1e-3) << base.altitude_m;
  }
}

TEST(Patrick1963, FollowsTheManualsFormulationAbove83Km) {
  const Patrick1963Atmosphere atmosphere;
  // Eq. IV-12 region 3: T = T_B = 180.65 K from 83 004 to 90 000 m.
  EXPECT_DOUBLE_EQ(atmosphere.evaluate(85000.0).temperature_K, 180.65);
  // Eq. IV-11 region 3 as printed: P = P_B exp(-1.373301523e12 (h - h_B) / (T_B (6344860 + h)(6344860 + h_B))).
  const double pb = atmosphere.evaluate(83004.0).pressure_Pa;
  const double h = 89000.0;
  const double expected = pb * std::exp(-1.373301523e12 * (h - 83004.0) / (180.65 * (6344860.0 + h) * (6344860.0 + 83004.0)));
  EXPECT_NEAR(relative(atmosphere.evaluate(h).pressure_Pa, expected), 0.0, 1e-12);
  // Table IV-3: T_M at its bases.
  EXPECT_NEAR(atmosphere.evaluate(150000.0).temperature_K, 960.65, 1e-9);
  EXPECT_NEAR(atmosphere.evaluate(300000.0).temperature_K, 1830.65, 1e-9);
  EXPECT_NEAR(atmosphere.evaluate(265000.0).temperature_K, 1550.65 + 4.0 * 35.0, 1e-9);  // L_m = 4.0 K/km
  EXPECT_NEAR(atmosphere.evaluate(700000.0).temperature_K, 2700.65, 1e-9);
  // Eq. IV-13: rho = 34.83676 P / T with P in N/cm^2; Eq. IV-15: V_s = 20.046707 T^(1/2).
  const AtmosphereState air = atmosphere.evaluate(120000.0);
  EXPECT_NEAR(relative(air.density_kg_m3, 34.83676 * air.pressure_Pa * 1e-4 / air.temperature_K), 0.0, 2e-7);
  EXPECT_NEAR(air.speed_of_sound_m_s, 20.046707 * std::sqrt(air.temperature_K), 1e-9);
}

TEST(Patrick1963, ReconstructedBridgeLandsNearTheStandardAt90Km) {
  // No published Patrick AFB value above 66 km is available to us. The reconstructed 90-km
  // pressure can only be judged against a neighbouring atmosphere: the 1962 standard, whose
  // thermosphere Table IV-3 copies, has 0.16437 Pa there. The subtropical Patrick profile is
  // warmer below, so somewhat more pressure is expected; the bound catches gross errors (a
  // wrong gravity constant or lapse would be off by a factor).
  const double patrick = Patrick1963Atmosphere().evaluate(90000.0).pressure_Pa;
  const double standard = Us1962Atmosphere(Us1962Settings{}).evaluate(90000.0).pressure_Pa;
  EXPECT_GT(patrick / standard, 1.0);
  EXPECT_LT(patrick / standard, 1.1);
  std::printf("PATRICK1963 p(90 km) = %.5g Pa, US1962 %.5g Pa\n", patrick, standard);
}

}  // namespace
}  // namespace openpost::atmosphere
