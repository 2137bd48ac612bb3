// The 1962 U.S. Standard Atmosphere, both continuations above 90 km, against
// ../shared/reference/us1962_reference.csv (computed from the 1962 definition, with published
// check values; numerical_data.md 3.5, 3.6) and against POST's own Table IV-1.

#include "openpost/atmosphere/us1962.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

#include "openpost/core/units.hpp"
#include "reference_data.hpp"

namespace openpost::atmosphere {
namespace {

using test::ReferenceCsv;
using test::relative;

struct Worst {
  double T = 0.0, p = 0.0, rho = 0.0, a = 0.0;
};

// Compares T_M, p, rho, a with the computed columns over (z_lo, z_hi] (km) and returns the
// largest relative errors; `tolerance(z_km)` is the bound at each row.
template <typename Tolerance>
Worst compare(const ReferenceCsv& csv, const Us1962Atmosphere& atmosphere, double z_lo_km, double z_hi_km,
              Tolerance tolerance) {
  Worst worst;
  for (std::size_t i = 0; i < csv.size(); ++i) {
    const double z_km = *csv.number(i, "z_geometric_km");
    if (z_km <= z_lo_km || z_km > z_hi_km) continue;
    const AtmosphereState air = atmosphere.evaluate(z_km * 1000.0);
    const double bound = tolerance(z_km);
    const double dT = relative(air.temperature_K, *csv.number(i, "T_molecular_K"));
    const double dp = relative(air.pressure_Pa, *csv.number(i, "p_Pa"));
    const double drho = relative(air.density_kg_m3, *csv.number(i, "rho_kg_m3"));
    EXPECT_NEAR(dT, 0.0, bound) << "T_M at Z = " << z_km << " km";
    EXPECT_NEAR(dp, 0.0, bound) << "p at Z = " << z_km << " km";
    EXPECT_NEAR(drho, 0.0, bound) << "rho at Z = " << z_km << " km";
    worst.T = std::max(worst.T, std::abs(dT));
    worst.p = std::max(worst.p, std::abs(dp));
    worst.rho = std::max(worst.rho, std::abs(drho));
    if (const auto a = csv.number(i, "a_m_s")) {
      const double da = relative(air.speed_of_sound_m_s, *a);
      EXPECT_NEAR(da, 0.0, bound) << "a at Z = " << z_km << " km";
      worst.a = std::max(worst.a, std::abs(da));
    }
  }
  return worst;
}

void print(const char* label, const Worst& w) {
  std::printf("%s: max rel. error T_M %.2e, p %.2e, rho %.2e, a %.2e\n", label, w.T, w.p, w.rho, w.a);
}

TEST(Us1962, BothFormsMatchTheStandardBelow90Km) {
  // Below 90 km both forms are the standard's geopotential layers (POST's in Table IV-1's
  // English figures). The CSV prints rho to 5 figures (rounding <= 5e-5): bound 1e-4.
  std::optional<ReferenceCsv> csv;
  test::read_reference_csv("us1962_reference.csv", csv);
  if (!csv) return;
  for (const auto form : {Us1962Thermosphere::post_table_iv1, Us1962Thermosphere::standard_geometric}) {
    const Us1962Atmosphere atmosphere(Us1962Settings{form, kStandardEarthRadius_m});
    print(form == Us1962Thermosphere::post_table_iv1 ? "US1962 POST 0-90 km" : "US1962 standard 0-90 km",
          compare(*csv, atmosphere, -1.0, 90.0, [](double) { return 1e-4; }));
  }
}

TEST(Us1962, StandardGeometricFormMatchesTheDefinitionTo700Km) {
  // Above 90 km the CSV's computed columns are this form's definition (6 figures for p, 5 for
  // rho: 1e-4 covers the rounding).
  std::optional<ReferenceCsv> csv;
  test::read_reference_csv("us1962_reference.csv", csv);
  if (!csv) return;
  const Us1962Atmosphere atmosphere(Us1962Settings{Us1962Thermosphere::standard_geometric, kStandardEarthRadius_m});
  print("US1962 standard 90-700 km", compare(*csv, atmosphere, 90.0, 700.0, [](double) { return 1e-4; }));
}

TEST(Us1962, StandardGeometricFormMatchesThePublishedTables) {
  // numerical_data.md 3.6: the definition sits within 8e-5 of the published p up to 200 km and
  // drifts to -5.4e-4 at 698 km (cause unknown); published rho has 4 figures above 90 km
  // (<= 6e-4 relative). Bounds: 1e-4 to 200 km for p, 1e-3 above; rho to 90 km 1e-4 or the
  // published figure's rounding where it has only 4 figures (77 km: 3.210e-5, 1.6e-4).
  std::optional<ReferenceCsv> csv;
  test::read_reference_csv("us1962_reference.csv", csv);
  if (!csv) return;
  const Us1962Atmosphere atmosphere(Us1962Settings{Us1962Thermosphere::standard_geometric, kStandardEarthRadius_m});
  for (std::size_t i = 0; i < csv->size(); ++i) {
    const double z_km = *csv->number(i, "z_geometric_km");
    const AtmosphereState air = atmosphere.evaluate(z_km * 1000.0);
    if (const auto p = csv->number(i, "published_p_Pa")) {
      EXPECT_NEAR(relative(air.pressure_Pa, *p), 0.0, z_km <= 200.0 ? 1e-4 : 1e-3) << z_km;
    }
    if (const auto rho = csv->number(i, "published_rho_kg_m3")) {
      const double bound = z_km <= 90.0 ? std::max(1e-4, csv->rounding(i, "published_rho_kg_m3")) : 1e-3;
      EXPECT_NEAR(relative(air.density_kg_m3, *rho), 0.0, bound) << z_km;
    }
    if (const auto a = csv->number(i, "published_a_m_s")) {
      EXPECT_NEAR(relative(air.speed_of_sound_m_s, *a), 0.0, 1e-5) << z_km;
    }
  }
}

TEST(Us1962, PostFormDiffersFromTheStandardAbove90KmByItsGeopotentialInterpolation) {
  // POST joins Table IV-1's corner points linearly in geopotential altitude, the standard
  // linearly in geometric altitude: between corners POST's T_M is higher, by up to 1.1e-3 in the
  // 120-150 km layer, and its pressure, integrated over that warmer profile, ends 3.3e-3 higher at
  // 700 km. Measured: T_M 1.1e-3, p 1.5e-3 to 200 km and 3.3e-3 above (docs/atmosphere.md);
  // bounds 2e-3 to 200 km and 4e-3 above hold the form to what the manual specifies.
  std::optional<ReferenceCsv> csv;
  test::read_reference_csv("us1962_reference.csv", csv);
  if (!csv) return;
  const Us1962Atmosphere atmosphere(Us1962Settings{});
  print("US1962 POST 90-200 km", compare(*csv, atmosphere, 90.0, 200.0, [](double) { return 2e-3; }));
  print("US1962 POST 200-700 km", compare(*csv, atmosphere, 200.0, 700.0, [](double) { return 4e-3; }));
}

TEST(Us1962, PostFormReproducesTableIv1AtEveryBase) {
  // Table IV-1 in its own units: each base's P_B (lbf/ft^2) and T_MB (degR) at H_B (ft,
  // geopotential), evaluated at the geometric altitude of H_B. The table is the model's data, so
  // this checks the unit conversion and geopotential round trip: T_M to rounding (1e-8); p to
  // 5e-7, because the round trip may land a hair below H_B, in the layer beneath, whose Eq. IV-8
  // reaches the printed P_B only to the table's own consistency (up to 4e-7).
  const Us1962Atmosphere atmosphere(Us1962Settings{});
  const double r = kStandardEarthRadius_m;
  struct Row {
    double H_ft, p_psf, T_R;
  };
  for (const Row row : {Row{36089.239, 0.47268050e3, 389.97}, Row{291151.57, 0.34333824e-2, 325.17},
                        Row{480781.04, 0.10586108e-4, 1729.17}, Row{2068776.5, 0.24958752e-8, 4861.17}}) {
    const double H = row.H_ft * kFoot_m;
    const AtmosphereState air = atmosphere.evaluate(r * H / (r - H));
    EXPECT_NEAR(relative(air.pressure_Pa * kFoot_m * kFoot_m / kPoundForce_N, row.p_psf), 0.0, 5e-7) << row.H_ft;
    EXPECT_NEAR(relative(air.temperature_K / kRankine_K, row.T_R), 0.0, 1e-8) << row.H_ft;
  }
}

TEST(Us1962, PostFormIsContinuousAtEveryBaseOfTableIv1) {
  // Eq. IV-8 from each base reproduces the next base's printed P_B to 4e-7 once the four OCR
  // misreadings are corrected (us1962.cpp); an uncorrected one would jump by 1e-3 or more. T_M
  // jumps by up to 5e-8 relative (1e-4 K at 400 km): the printed H_B (to 0.01 ft, to 0.1 ft
  // above 10^6 ft) times L_MB; the bound is 1e-7.
  const Us1962Atmosphere atmosphere(Us1962Settings{});
  const double r = kStandardEarthRadius_m;
  for (const double H_ft : {36089.239, 65616.797, 104986.87, 154199.48, 170603.68, 200131.23, 259186.35, 291151.57,
                            323002.74, 354753.59, 386406.39, 480781.04, 512046.16, 543215.48, 605268.45, 728243.91,
                            939894.74, 1234645.7, 1520799.4, 1798726.4, 2068776.5}) {
    const double z = r * H_ft * kFoot_m / (r - H_ft * kFoot_m);
    const AtmosphereState below = atmosphere.evaluate(z - 1e-4);
    const AtmosphereState above = atmosphere.evaluate(z + 1e-4);
    EXPECT_NEAR(relative(above.pressure_Pa, below.pressure_Pa), 0.0, 5e-7) << H_ft;
    EXPECT_NEAR(relative(above.temperature_K, below.temperature_K), 0.0, 1e-7) << H_ft;
  }
}

TEST(Us1962, PostMeanRadiusChangesGeopotentialAltitudeAsEqIv6Says) {
  // Eq. IV-6 with R = (RE + RP)/2 of Fisher 1960 (manual p. IV-1: 2.0925741e7 and 2.0855590e7 ft):
  // at 80 km H is larger than with r0, so T_M in the isothermal 79-88.7 km' layer is the same
  // but the pressure is lower by exp(-k dH / T).
  const double mean_radius = 0.5 * (2.0925741e7 + 2.0855590e7) * kFoot_m;
  const Us1962Atmosphere post_radius(Us1962Settings{Us1962Thermosphere::post_table_iv1, mean_radius});
  const Us1962Atmosphere standard_radius(Us1962Settings{});
  const double z = 85000.0;
  const double dH = mean_radius * z / (mean_radius + z) - kStandardEarthRadius_m * z / (kStandardEarthRadius_m + z);
  const double expected = std::exp(-kHydrostaticConstant_K_m * dH / 180.65);
  EXPECT_NEAR(post_radius.evaluate(z).pressure_Pa / standard_radius.evaluate(z).pressure_Pa, expected, 1e-12);
}

}  // namespace
}  // namespace openpost::atmosphere
