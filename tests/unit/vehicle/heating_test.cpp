// Tests for the aeroheating correlations and model (manual Eqs. V-23 to V-39). Every expected value
// is computed here from the formula in the manual's English units (Btu, ft, ft/s) and converted
// with the exact definitions (1 ft = 0.3048 m, 1 Btu_IT = 1055.05585262 J), independently of the
// conversions inside the code, so the tolerances only cover rounding.

#include "openpost/vehicle/heating.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "openpost/vehicle/heating_correlations.hpp"
#include "openpost/vehicle/heating_messages.hpp"
#include "table_specs.hpp"

namespace openpost::vehicle {
namespace {

using test_support::constant_spec;
using test_support::spec_from;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double ft = 0.3048;                          // international foot, m (exact)
constexpr double btu_ft2_s = 1055.05585262 / (ft * ft);  // W/m^2 per Btu/ft^2/s (IT Btu, exact)
constexpr double rel = 1e-13;                          // rounding of pow and sqrt chains

constexpr VariableId kMach = variable_id("MACH");
constexpr VariableId kAltitude = variable_id("ALTITO");

const HeatingReference kRef{};  // rho_0 = 1.225 kg/m^3, V_c = 26 000 ft/s

// Chapman's equation as Detra, Kemp and Riddell (1957) give it, in Btu/ft^2/s with R_N in ft and
// rho/rho_0, V/V_c ratios: Qdot = 17600 / sqrt(R_N) (rho/rho_SL)^0.5 (V/V_c)^3.15 (also Bertin,
// Hypersonic Aerothermodynamics, Eq. 5.44b).
double chapman_by_hand_W_m2(double rho_kg_m3, double v_m_s, double rn_m) {
  const double rn_ft = rn_m / ft;
  const double v_ft_s = v_m_s / ft;
  const double q_btu = 17600.0 / std::sqrt(rn_ft) * std::sqrt(rho_kg_m3 / 1.225) * std::pow(v_ft_s / 26000.0, 3.15);
  return q_btu * btu_ft2_s;
}

TEST(Chapman, MatchesTheDetraKempRiddellFormulaInEnglishUnits) {
  const double rho = 3.0e-4, v = 7000.0, rn = 0.5;  // 50 km-ish entry at 7 km/s, 0.5 m nose
  const double expected = chapman_by_hand_W_m2(rho, v, rn);
  EXPECT_NEAR(chapman_heat_rate_W_m2(rho, v, rn, kRef), expected, rel * expected);
  // The same with pygasflow's metric constant 11034.832249233914 W m^0.5/cm^2 (heat_flux_detra),
  // which pint derived with Btu = 1055.056 J: 1.4e-7 relative from the IT Btu used here.
  const double pygasflow = 11034.832249233914e4 / std::sqrt(rn) * std::sqrt(rho / 1.225) * std::pow(v / 7924.8, 3.15);
  EXPECT_NEAR(chapman_heat_rate_W_m2(rho, v, rn, kRef), pygasflow, 2e-7 * pygasflow);
}

TEST(Chapman, ScalesAsTheFormulaSays) {
  const double q = chapman_heat_rate_W_m2(1e-4, 6000.0, 1.0, kRef);
  EXPECT_NEAR(chapman_heat_rate_W_m2(1e-4, 6000.0, 4.0, kRef), q / 2.0, rel * q);  // 1/sqrt(R_N)
  EXPECT_NEAR(chapman_heat_rate_W_m2(4e-4, 6000.0, 1.0, kRef), 2.0 * q, rel * q);  // sqrt(rho)
  // At rho = rho_0, V = V_c and R_N = 1 ft the rate is the constant itself, 17600 Btu/ft^2/s.
  EXPECT_NEAR(chapman_heat_rate_W_m2(1.225, 7924.8, ft, kRef), 17600.0 * btu_ft2_s, rel * 17600.0 * btu_ft2_s);
}

TEST(TurbulentHeatRate, MatchesEqV26Bracket) {
  const double rho = 2.0e-3, v = 3000.0;
  const double expected = 1500.0 * std::pow(rho / 1.225, 0.8) * std::pow((v / ft) / 26000.0, 3.18) * btu_ft2_s;
  EXPECT_NEAR(turbulent_heat_rate_W_m2(rho, v, kRef), expected, rel * expected);
}

TEST(AttackFactor, MatchesEqV34) {
  const double alpha = 30.0 * deg, mach = 10.0;
  const double p = 1.0 + 1.4 * mach * mach * 0.25;  // 1 + 7/5 M^2 sin^2(30 deg) = 36
  const double k = 1.0 + 5.0 / (mach * mach) * (1.0 - std::pow(p, 2.0 / 7.0));
  const double expected = std::pow(p, 5.0 / 7.0) * k;
  EXPECT_NEAR(attack_heating_factor(alpha, mach), expected, 1e-14 * expected);
  EXPECT_DOUBLE_EQ(attack_heating_factor(0.0, 25.0), 1.0);  // no correction at zero angle of attack
  // M -> 0: K -> 1 - 2 sin^2(alpha) and the first factor -> 1, so f -> cos(2 alpha).
  EXPECT_NEAR(attack_heating_factor(40.0 * deg, 0.0), std::cos(80.0 * deg), 1e-15);
  EXPECT_NEAR(attack_heating_factor(40.0 * deg, 1e-4), std::cos(80.0 * deg), 1e-8);  // O(M^2) away
}

// Eqs. V-27 to V-30 with the coefficients as docs/heating.md reads them (not confirmed: this checks
// the code against the documented reading, written out term by term).
TEST(Centerline, EvaluatesTheDocumentedPolynomials) {
  const double h = 70000.0, v = 6500.0, alpha = 40.0;  // m, m/s, deg
  const double x = v / 1e4;
  const double dh = 1e5 * (1.06112 - 6.16586 * x + 22.52598 * x * x - 35.28030 * std::pow(x, 3) +
                           13.12090 * std::pow(x, 4) - 20.58235 * std::pow(x, 5));
  EXPECT_NEAR(centerline_altitude_correction_m(v), dh, 1e-9 * std::abs(dh));
  const double y = (h + dh) / 1e5;
  const double q_ref = h + dh >= 103600.0
                           ? 1e-2 * (277.93332 + 134.55760 * y - 807.75941 * y * y + 2.90536 * std::pow(y, 3) +
                                     722.36896 * std::pow(y, 4) - 311.40176 * std::pow(y, 5))
                           : 1e-4 * (115.39692 - 34881.13588 * y + 69588.28181 * y * y - 71534.98453 * std::pow(y, 3) +
                                     37506.13054 * std::pow(y, 4) - 8048.55112 * std::pow(y, 5));
  const double a = alpha / 100.0;
  const double xa = 100.0 * (0.01136 + 0.01343 * a + 0.30535 * a * a - 1.06269 * std::pow(a, 3) +
                             1.42672 * std::pow(a, 4) - 0.75623 * std::pow(a, 5));
  const double ratio = std::log(xa) * std::log(xa);
  EXPECT_NEAR(centerline_attack_ratio(alpha * deg), ratio, 1e-12);
  EXPECT_NEAR(centerline_heat_rate_W_m2(h, v, alpha * deg), ratio * q_ref, 1e-9 * std::abs(ratio * q_ref));
}

HeatingAirData air_at(double rho, double v, double mach, double alpha_total) {
  return {.density_kg_m3 = rho,
          .airspeed_m_s = v,
          .mach = mach,
          .dynamic_pressure_Pa = 0.5 * rho * v * v,
          .total_alpha_rad = alpha_total,
          .alpha_rad = alpha_total,
          .altitude_m = 60000.0};
}

VariableValues values_at(double mach, double altitude) {
  VariableValues v;
  v[kMach] = mach;
  v[kAltitude] = altitude;
  return v;
}

HeatingModel build(const HeatingSettings& settings) {
  Diagnostics diags;
  std::optional<HeatingModel> model = make_heating(settings, diags);
  EXPECT_TRUE(model.has_value());
  EXPECT_EQ(diags.error_count(), 0u);
  return model ? *model : HeatingModel{};
}

TEST(HeatingModel, NoneGivesZeroRates) {
  const HeatingModel model = build(HeatingSettings{});
  const HeatRates r = heat_rates(model, values_at(20.0, 60000.0), air_at(3e-4, 6000.0, 20.0, 0.3));
  EXPECT_EQ(r.heat_rate_W_m2, 0.0);
  EXPECT_EQ(r.turbulent_W_m2, 0.0);
  EXPECT_EQ(r.indicator_W_m2, 0.0);
  EXPECT_EQ(r.laminar_indicator_W_m2, 0.0);
}

TEST(HeatingModel, ChapmanAndTheIndicators) {
  HeatingSettings s;
  s.option = HeatRateOption::chapman;
  s.nose_radius_m = 1.2;
  const HeatingModel model = build(s);
  const double rho = 3e-4, v = 6000.0, mach = 20.0, alpha = 35.0 * deg;
  const HeatRates r = heat_rates(model, values_at(mach, 60000.0), air_at(rho, v, mach, alpha));
  const double chapman = chapman_by_hand_W_m2(rho, v, 1.2);
  EXPECT_NEAR(r.heat_rate_W_m2, chapman, rel * chapman);
  const double qv = 0.5 * rho * v * v * v;  // Eq. V-31: q V_A
  EXPECT_NEAR(r.indicator_W_m2, qv, rel * qv);
  const double f = attack_heating_factor(alpha, mach);
  EXPECT_NEAR(r.attack_factor, f, 0.0);
  EXPECT_NEAR(r.attack_indicator_W_m2, f * qv, rel * f * qv);                         // Eq. V-33
  const double laminar = f * chapman_by_hand_W_m2(rho, v, ft);                         // Eq. V-35, R_N = 1 ft
  EXPECT_NEAR(r.laminar_indicator_W_m2, laminar, rel * laminar);
  const double turbulent = 1500.0 * std::pow(rho / 1.225, 0.8) * std::pow((v / ft) / 26000.0, 3.18) * btu_ft2_s;
  EXPECT_NEAR(r.turbulent_W_m2, turbulent, rel * turbulent);                           // HTURB, no factor
  EXPECT_NEAR(r.turbulent_indicator_W_m2, f * turbulent, rel * f * turbulent);         // Eq. V-37
}

TEST(HeatingModel, TableOptionIsTheTableValue) {
  HeatingSettings s;
  s.option = HeatRateOption::table;
  // Q_t(ALTITO, MACH) = 1e5 - 1.0 h + 2e3 M (W/m^2): bilinear, so interpolation is exact.
  s.heat_rate_tables = {spec_from<2>("QT", {"ALTITO", "MACH"}, {{0.0, 50e3, 100e3}, {0.0, 10.0, 30.0}},
                                     [](const auto& x) { return 1e5 - x[0] + 2e3 * x[1]; })};
  const HeatingModel model = build(s);
  const HeatRates r = heat_rates(model, values_at(12.0, 40e3), air_at(1e-3, 4000.0, 12.0, 0.0));
  EXPECT_NEAR(r.heat_rate_W_m2, 1e5 - 40e3 + 24e3, 1e-9);
}

TEST(HeatingModel, ModifiedChapmanAndTurbulentTakeTheFactorTable) {
  HeatingSettings s;
  s.nose_radius_m = 0.8;
  s.factor_tables = {spec_from<1>("F", {"MACH"}, {{0.0, 30.0}}, [](const auto& x) { return 1.0 + 0.05 * x[0]; })};
  const double rho = 5e-4, v = 5000.0, mach = 16.0;
  const double factor = 1.0 + 0.05 * mach;
  s.option = HeatRateOption::modified_chapman;
  const HeatRates mod = heat_rates(build(s), values_at(mach, 0.0), air_at(rho, v, mach, 0.0));
  const double chapman = chapman_by_hand_W_m2(rho, v, 0.8);
  EXPECT_NEAR(mod.heat_rate_W_m2, factor * chapman, rel * factor * chapman);  // Eq. V-25
  s.option = HeatRateOption::turbulent;
  const HeatRates turb = heat_rates(build(s), values_at(mach, 0.0), air_at(rho, v, mach, 0.0));
  const double bracket = 1500.0 * std::pow(rho / 1.225, 0.8) * std::pow((v / ft) / 26000.0, 3.18) * btu_ft2_s;
  EXPECT_NEAR(turb.heat_rate_W_m2, factor * bracket, rel * factor * bracket);  // Eq. V-26
  EXPECT_EQ(turb.turbulent_W_m2, turb.heat_rate_W_m2);
  // No factor table: the factor is 1 (modified Chapman is then Chapman's equation).
  s.option = HeatRateOption::modified_chapman;
  s.factor_tables.clear();
  const HeatRates bare = heat_rates(build(s), values_at(mach, 0.0), air_at(rho, v, mach, 0.0));
  EXPECT_NEAR(bare.heat_rate_W_m2, chapman, rel * chapman);
}

TEST(HeatingModel, PanelsAreRatiosOfTheTotalHeatAndTheirWeightSums) {
  HeatingSettings s;
  s.option = HeatRateOption::turbulent;
  s.panel_heat_ratios = {1.0, 0.5, 0.25, 0, 0, 0, 0, 0, 0, 2.0};
  s.panel_unit_weights_N_m2 = {100.0, 200.0, 0, 0, 0, 0, 0, 0, 0, 50.0};
  s.panel_areas_m2 = {2.0, 3.0, 0, 0, 0, 0, 0, 0, 0, 4.0};
  const HeatingModel model = build(s);
  EXPECT_DOUBLE_EQ(model.panel_weight_N, 100.0 * 2.0 + 200.0 * 3.0 + 50.0 * 4.0);  // Eq. V-39
  const auto loads = panel_heat_loads_J_m2(model, 8.0e6);                          // Eq. V-38
  EXPECT_DOUBLE_EQ(loads[0], 8.0e6);
  EXPECT_DOUBLE_EQ(loads[1], 4.0e6);
  EXPECT_DOUBLE_EQ(loads[2], 2.0e6);
  EXPECT_DOUBLE_EQ(loads[3], 0.0);
  EXPECT_DOUBLE_EQ(loads[9], 16.0e6);
}

TEST(HeatingModel, ReportsInvalidSettings) {
  HeatingSettings s;
  s.option = HeatRateOption::chapman;  // no RNOSE
  s.panel_areas_m2[2] = -1.0;
  Diagnostics diags;
  EXPECT_FALSE(make_heating(s, diags).has_value());
  ASSERT_EQ(diags.error_count(), 2u);
  EXPECT_EQ(diags.items()[0].id, heating_messages::setting_invalid.id);
  EXPECT_EQ(diags.items()[0].key_path, "RNOSE");
  EXPECT_EQ(diags.items()[1].key_path, "PANA(3)");

  HeatingSettings t;
  t.option = HeatRateOption::table;
  Diagnostics missing;
  EXPECT_FALSE(make_heating(t, missing).has_value());
  ASSERT_EQ(missing.error_count(), 1u);
  EXPECT_EQ(missing.items()[0].id, heating_messages::table_missing.id);

  t.heat_rate_tables = {constant_spec("QT", "HEATRT", 1.0)};  // reads what the heating computes
  Diagnostics circular;
  EXPECT_FALSE(make_heating(t, circular).has_value());
  ASSERT_EQ(circular.error_count(), 1u);
  EXPECT_EQ(circular.items()[0].id, heating_messages::table_reads_heating.id);
}

TEST(HeatingModel, CenterlineWarnsThatItsConstantsAreUnconfirmed) {
  HeatingSettings s;
  s.option = HeatRateOption::centerline;
  Diagnostics diags;
  const std::optional<HeatingModel> model = make_heating(s, diags);
  ASSERT_TRUE(model.has_value());
  EXPECT_EQ(diags.error_count(), 0u);
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].id, heating_messages::constants_unconfirmed.id);
  const HeatRates r = heat_rates(*model, values_at(20.0, 70e3), air_at(1e-4, 6500.0, 20.0, 40.0 * deg));
  EXPECT_EQ(r.heat_rate_W_m2, centerline_heat_rate_W_m2(60000.0, 6500.0, 40.0 * deg));  // air.altitude_m
}

TEST(HeatingMessages, IdentifiersAreUnique) {
  for (std::size_t i = 0; i < heating_messages::all_messages.size(); ++i)
    for (std::size_t j = i + 1; j < heating_messages::all_messages.size(); ++j)
      EXPECT_NE(heating_messages::all_messages[i].id, heating_messages::all_messages[j].id);
}

}  // namespace
}  // namespace openpost::vehicle
