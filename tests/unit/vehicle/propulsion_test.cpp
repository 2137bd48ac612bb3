// Rocket and jet engines (manual Eqs. V-6 to V-13) against the formulas evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "openpost/core/variables.hpp"
#include "openpost/vehicle/propulsion.hpp"
#include "table_specs.hpp"

namespace openpost::vehicle {
namespace {

using test_support::constant_spec;
using test_support::spec_from;

constexpr double kDeg = std::numbers::pi / 180.0;

EngineSettings rocket(double thrust_N, double isp_s, double exit_area_m2 = 0.0) {
  EngineSettings e;
  e.vacuum_thrust_N = thrust_N;
  e.vacuum_isp_s = isp_s;
  e.exit_area_m2 = exit_area_m2;
  return e;
}

PropulsionModel build(const PropulsionSettings& settings) {
  Diagnostics d;
  std::optional<PropulsionModel> model = make_propulsion(settings, d);
  for (const Diagnostic& item : d.items()) ADD_FAILURE() << format_diagnostic(item);
  return model.value();
}

TEST(Propulsion, RocketThrustIsVacuumThrustLessExitAreaTimesPressure) {
  // Eq. V-6 at sea level (p = 101325 Pa) with eta = 0.8: T = 0.8 * 1e6 - 0.5 * 101325; the flow is
  // that of the vacuum thrust, 0.8e6 / 300 N/s (Eq. V-8), whatever the back-pressure.
  PropulsionSettings settings;
  settings.throttle = 0.8;
  settings.engines = {rocket(1.0e6, 300.0, 0.5)};
  const PropulsionOutput out = evaluate_propulsion(build(settings), VariableValues{}, 101325.0, 288.15);
  EXPECT_DOUBLE_EQ(out.thrust_N, 0.8e6 - 0.5 * 101325.0);
  EXPECT_DOUBLE_EQ(out.vacuum_thrust_N, 0.8e6);
  EXPECT_DOUBLE_EQ(out.pressure_thrust_loss_N, 0.5 * 101325.0);
  EXPECT_DOUBLE_EQ(out.weight_flow_N_s, 0.8e6 / 300.0);
  EXPECT_DOUBLE_EQ(out.force_B_N.x(), out.thrust_N);
  EXPECT_EQ(out.force_B_N.y(), 0.0);
  EXPECT_EQ(out.force_B_N.z(), 0.0);
}

TEST(Propulsion, EnginesSumAlongTheirIncidenceAngles) {
  // Eq. V-13: engine 2 at i_p = 10 deg, i_y = -5 deg adds T (cos iy cos ip, sin iy, cos iy sin ip).
  PropulsionSettings settings;
  settings.engines = {rocket(1000.0, 250.0), rocket(2000.0, 400.0)};
  settings.engines[1].incidence_pitch_rad = 10.0 * kDeg;
  settings.engines[1].incidence_yaw_rad = -5.0 * kDeg;
  const PropulsionOutput out = evaluate_propulsion(build(settings), VariableValues{}, 0.0, 0.0);
  const double cy = std::cos(-5.0 * kDeg);
  EXPECT_NEAR(out.force_B_N.x(), 1000.0 + 2000.0 * cy * std::cos(10.0 * kDeg), 1e-10);
  EXPECT_NEAR(out.force_B_N.y(), 2000.0 * std::sin(-5.0 * kDeg), 1e-10);
  EXPECT_NEAR(out.force_B_N.z(), 2000.0 * cy * std::sin(10.0 * kDeg), 1e-10);
  EXPECT_DOUBLE_EQ(out.thrust_N, 3000.0);
  EXPECT_DOUBLE_EQ(out.weight_flow_N_s, 1000.0 / 250.0 + 2000.0 / 400.0);
}

TEST(Propulsion, TablesGiveThrustFlowAndThrottle) {
  // A thrust table linear in TDURP, a flow table and a throttle table, read at TDURP = 3 s.
  PropulsionSettings settings;
  EngineSettings e;
  e.vacuum_thrust_table = spec_from<1>("TV", {"TDURP"}, {{0.0, 10.0}}, [](const auto& a) { return 1000.0 + 50.0 * a[0]; });
  e.flow_rate_table = constant_spec("WD", "TDURP", 4.0);
  settings.engines = {e};
  settings.throttle_table = spec_from<1>("ET", {"TDURP"}, {{0.0, 10.0}}, [](const auto& a) { return 1.0 - 0.05 * a[0]; });
  VariableValues values;
  values[variable_id("TDURP")] = 3.0;
  const PropulsionOutput out = evaluate_propulsion(build(settings), values, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(out.throttle, 0.85);
  EXPECT_DOUBLE_EQ(out.thrust_N, 0.85 * 1150.0);
  EXPECT_DOUBLE_EQ(out.weight_flow_N_s, 0.85 * 4.0);
}

TEST(Propulsion, JetThrustAndFlowScaleWithPressureAndTemperatureRatios) {
  // Eqs. V-10 to V-12 at 11 km in the 1976 standard (p = 22632.06 Pa, T = 216.65 K), M = 0.8:
  // T = delta (T/delta)(M), W_dot = delta sqrt(theta) (W_dot/(delta sqrt(theta)))(M).
  PropulsionSettings settings;
  EngineSettings e;
  e.kind = EngineKind::jet;
  e.corrected_thrust_table = spec_from<1>("TJ", {"MACH"}, {{0.0, 1.0}}, [](const auto& a) { return 50000.0 - 10000.0 * a[0]; });
  e.corrected_flow_table = spec_from<1>("WJ", {"MACH"}, {{0.0, 1.0}}, [](const auto& a) { return 8.0 + 2.0 * a[0]; });
  settings.engines = {e};
  VariableValues values;
  values[variable_id("MACH")] = 0.8;
  const double p = 22632.06;
  const double temperature = 216.65;
  const PropulsionOutput out = evaluate_propulsion(build(settings), values, p, temperature);
  const double delta = p / 101325.0;
  const double theta = temperature / 288.15;
  EXPECT_NEAR(out.thrust_N, delta * 42000.0, 1e-9);
  EXPECT_NEAR(out.weight_flow_N_s, delta * std::sqrt(theta) * 9.6, 1e-12);
  EXPECT_EQ(out.vacuum_thrust_N, 0.0);
}

TEST(Propulsion, ThrustScaleKeepsTheIspAndIspScaleKeepsTheThrust) {
  // THRSCL = k_T multiplies the vacuum thrust and the flow (the vacuum Isp stays), ISPSCL = k_I
  // divides the flow (the thrust stays): for a rocket with ISPV, one with tables, and a jet, at
  // the throttle 0.8, in vacuum (a rocket's T = T_vac), at 11 km (a jet's) and at sea level (the
  // back-pressure A_E p stays).
  EngineSettings with_tables;
  with_tables.vacuum_thrust_table = constant_spec("TV", "TIME", 1500.0);
  with_tables.flow_rate_table = constant_spec("WD", "TIME", 6.0);
  with_tables.exit_area_m2 = 0.01;
  EngineSettings jet;
  jet.kind = EngineKind::jet;
  jet.corrected_thrust_table = constant_spec("TJ", "TIME", 4.0e4);
  jet.corrected_flow_table = constant_spec("WJ", "TIME", 9.0);
  for (const EngineSettings& engine : {rocket(1.0e5, 320.0, 0.2), with_tables, jet}) {
    PropulsionSettings settings;
    settings.throttle = 0.8;
    settings.engines = {engine};
    for (const double p : {engine.kind == EngineKind::jet ? 22632.06 : 0.0, 101325.0}) {
      SCOPED_TRACE(testing::Message() << (engine.kind == EngineKind::jet ? "jet" : "rocket") << " at p = " << p);
      const PropulsionOutput nominal = evaluate_propulsion(build(settings), VariableValues{}, p, 288.15);
      settings.thrust_scale = 1.1;
      const PropulsionOutput thrust = evaluate_propulsion(build(settings), VariableValues{}, p, 288.15);
      settings.thrust_scale = 1.0;
      settings.isp_scale = 1.25;
      const PropulsionOutput isp = evaluate_propulsion(build(settings), VariableValues{}, p, 288.15);
      settings.isp_scale = 1.0;
      EXPECT_GT(nominal.thrust_N, 0.0);
      EXPECT_DOUBLE_EQ(thrust.vacuum_thrust_N, 1.1 * nominal.vacuum_thrust_N);
      EXPECT_DOUBLE_EQ(thrust.pressure_thrust_loss_N, nominal.pressure_thrust_loss_N);
      EXPECT_DOUBLE_EQ(thrust.thrust_N + thrust.pressure_thrust_loss_N,
                       1.1 * (nominal.thrust_N + nominal.pressure_thrust_loss_N));
      EXPECT_DOUBLE_EQ(thrust.weight_flow_N_s, 1.1 * nominal.weight_flow_N_s);
      EXPECT_DOUBLE_EQ(isp.thrust_N, nominal.thrust_N);
      EXPECT_DOUBLE_EQ(isp.vacuum_thrust_N, nominal.vacuum_thrust_N);
      EXPECT_DOUBLE_EQ(isp.weight_flow_N_s, nominal.weight_flow_N_s / 1.25);
    }
  }
}

TEST(Propulsion, ScaleFactorsMustBePositive) {
  PropulsionSettings settings;
  settings.engines = {rocket(1000.0, 250.0)};
  settings.thrust_scale = 0.0;
  settings.isp_scale = -2.0;
  Diagnostics d;
  EXPECT_FALSE(make_propulsion(settings, d).has_value());
  ASSERT_EQ(d.items().size(), 2u);
  EXPECT_EQ(d.items()[0].id, "PROPULSION_SCALE_INVALID");
  EXPECT_EQ(d.items()[0].message, "THRSCL = 0 is invalid; it must be finite and > 0");
  EXPECT_EQ(d.items()[1].message, "ISPSCL = -2 is invalid; it must be finite and > 0");
}

TEST(Propulsion, EnginesOffAreLeftOut) {
  PropulsionSettings settings;
  settings.engines = {rocket(1000.0, 250.0)};
  settings.engines[0].on = false;
  EXPECT_FALSE(build(settings).thrusting());
}

TEST(Propulsion, IncompleteOrConflictingEngineDataAreReported) {
  PropulsionSettings settings;
  EngineSettings no_isp;
  no_isp.number = 1;
  no_isp.vacuum_thrust_N = 1000.0;
  EngineSettings both = rocket(1000.0, 250.0);
  both.number = 2;
  both.vacuum_thrust_table = constant_spec("TV", "TIME", 1000.0);
  EngineSettings jet;
  jet.number = 3;
  jet.kind = EngineKind::jet;
  settings.engines = {no_isp, both, jet};
  Diagnostics d;
  EXPECT_FALSE(make_propulsion(settings, d).has_value());
  ASSERT_EQ(d.items().size(), 4u);
  EXPECT_EQ(d.items()[0].id, "PROPULSION_ENGINE_DATA_MISSING");
  EXPECT_NE(d.items()[0].message.find("engine 1"), std::string::npos);
  EXPECT_EQ(d.items()[1].id, "PROPULSION_ENGINE_DATA_CONFLICT");
  EXPECT_EQ(d.items()[2].id, "PROPULSION_ENGINE_DATA_MISSING");
  EXPECT_EQ(d.items()[3].id, "PROPULSION_ENGINE_DATA_MISSING");
}

}  // namespace
}  // namespace openpost::vehicle
