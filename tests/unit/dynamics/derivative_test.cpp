// The equations of motion as a function (Eq. VI-3), on models built in C++ without a deck
// (tests/support/hand_built_model.hpp), against values computed by hand:
//   - a drag-only sphere over a round, non-rotating planet with an exponential atmosphere: the
//     acceleration is -mu r / r^3 - (rho V^2 C_D S / 2m) v / V (Eqs. IV-2, V-14 to V-17);
//   - a rocket in vacuum: thrust T_vac along the body x axis, weight flow T_vac / I_sp (Eq. V-6);
//   - J2 gravity on the polar axis: -mu / r^2 (1 - 3 J2 (R_E / r)^2) along z (Eq. IV-2 with
//     P2(1) = 1; the latitude derivative of P2 is 0 at the pole).
// Each tolerance is a few ulps of the terms summed (1e-13 relative): the hand value and the code
// evaluate the same closed form in a different order.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hand_built_model.hpp"
#include "openpost/core/constants.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/dynamics/state_layout.hpp"

namespace openpost::dynamics {
namespace {

constexpr double kMu = 3.986004418e14;
constexpr double kRadius = 6371000.0;

planet::PlanetConstants round_still_planet() {
  return planet::PlanetConstants{.equatorial_radius_m = kRadius, .polar_radius_m = kRadius,
                                 .rotation_rate_rad_s = 0.0, .mu_m3_s2 = kMu, .j2 = 0.0, .j3 = 0.0, .j4 = 0.0};
}

std::vector<double> state(const Vec3& r_I, const Vec3& v_I, double mass_kg) {
  std::vector<double> x(state_size(0), 0.0);
  set_vector(x, kPositionIndex, r_I);
  set_vector(x, kVelocityIndex, v_I);
  x[kMassIndex] = mass_kg;
  x[kQuaternionIndex] = 1.0;
  return x;
}

Vec3 acceleration(const FlightModel& model, const std::vector<double>& x, VariableValues& values) {
  std::vector<double> dxdt(x.size(), 0.0);
  evaluate_derivative(model, 0.0, x, dxdt, values);
  EXPECT_EQ(dxdt[kPositionIndex], x[kVelocityIndex]);  // r' = v
  return velocity_I(dxdt);
}

void expect_near(const Vec3& actual, const Vec3& expected, double relative) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], relative * expected.norm()) << "component " << i;
}

TEST(Derivative, ADragOnlySphereFallsByGravityAndDrag) {
  atmosphere::ExponentialSettings air;  // rho0 = 1.225 kg/m^3, H = 7200 m from h0 = 0
  air.temperature_K = 288.15;
  FlightModel model = test::coasting_model(round_still_planet(), planet::PointMassGravitySettings{}, air);
  model.aerodynamics = test::drag_only(test::constant_table("CD", "MACH", 0.47), 0.5);

  const double altitude_m = 10000.0, mass_kg = 50.0;
  const Vec3 r_I(kRadius + altitude_m, 0.0, 0.0);
  const Vec3 v_I(-30.0, 120.0, 40.0);
  VariableValues values;
  const Vec3 a = acceleration(model, state(r_I, v_I, mass_kg), values);

  const double rho = 1.225 * std::exp(-altitude_m / 7200.0);
  const double speed = v_I.norm();
  const Vec3 gravity = -kMu / std::pow(r_I.norm(), 3) * r_I;
  const Vec3 drag = -(0.5 * rho * speed * speed * 0.47 * 0.5 / mass_kg) * v_I / speed;
  expect_near(a, gravity + drag, 1e-13);
  EXPECT_NEAR(values[variable_id("DYNP")], 0.5 * rho * speed * speed, 1e-13 * rho * speed * speed);
}

TEST(Derivative, AtmsclScalesTheDensityAndSoTheDynamicPressureAndTheDrag) {
  // ATMSCL = 2 at the same state: DENS, DYNP, REYNO, DRAG and the drag acceleration double
  // exactly (a power of two); pressure, temperature, speed of sound and Mach number stay.
  atmosphere::ExponentialSettings air;
  air.temperature_K = 288.15;
  FlightModel model = test::coasting_model(round_still_planet(), planet::PointMassGravitySettings{}, air);
  model.aerodynamics = test::drag_only(test::constant_table("CD", "MACH", 0.47), 0.5);
  model.aerodynamics.reference_length_m = 0.8;  // for REYNO
  const std::vector<double> x = state(Vec3(kRadius + 10000.0, 0.0, 0.0), Vec3(-30.0, 120.0, 40.0), 50.0);
  VariableValues nominal, scaled;
  const Vec3 a_nominal = acceleration(model, x, nominal);
  model.density_scale = 2.0;
  const Vec3 a_scaled = acceleration(model, x, scaled);
  for (const char* name : {"DENS", "DYNP", "REYNO", "DRAG"}) {
    EXPECT_GT(nominal[*find_variable(name)], 0.0) << name;
    EXPECT_EQ(scaled[*find_variable(name)], 2.0 * nominal[*find_variable(name)]) << name;
  }
  for (const char* name : {"PRES", "TEMP", "CS", "MACH"})
    EXPECT_EQ(scaled[*find_variable(name)], nominal[*find_variable(name)]) << name;
  const Vec3 gravity = -kMu / std::pow(kRadius + 10000.0, 2) * Vec3::UnitX();
  expect_near(a_scaled - gravity, 2.0 * (a_nominal - gravity), 1e-13);
}

TEST(Derivative, ARocketInVacuumThrustsAlongItsBodyAxis) {
  FlightModel model = test::coasting_model(round_still_planet(), planet::PointMassGravitySettings{},
                                           atmosphere::NoAtmosphereSettings{});
  Diagnostics problems;
  vehicle::PropulsionSettings engines;
  vehicle::EngineSettings rocket;
  rocket.vacuum_thrust_N = 2.0e5;
  rocket.vacuum_isp_s = 300.0;
  engines.engines.push_back(rocket);
  model.propulsion = test::built(vehicle::make_propulsion(engines, problems), problems);
  model.propellant_loaded_N = 1.0e5;
  // Inertial Euler angles of 0 with the launch frame on the inertial axes: the body x axis is the
  // inertial X axis (Eq. III-9).
  model.steering = guidance::AngularSteering{.set = guidance::AngleSet::inertial_euler, .channels = {}, .constant_angles = {}};

  const double mass_kg = 1.5e4;
  const Vec3 r_I(kRadius + 300e3, 0.0, 0.0);
  const std::vector<double> x = state(r_I, Vec3(0.0, 7700.0, 0.0), mass_kg);
  VariableValues values;
  std::vector<double> dxdt(x.size(), 0.0);
  evaluate_derivative(model, 0.0, x, dxdt, values);

  const Vec3 thrust_acceleration = velocity_I(dxdt) + kMu / std::pow(r_I.norm(), 3) * r_I;
  const Vec3 body_x(values[variable_id("IB11")], values[variable_id("IB12")], values[variable_id("IB13")]);
  expect_near(thrust_acceleration, 2.0e5 / mass_kg * body_x, 1e-13);
  expect_near(body_x, Vec3::UnitX(), 1e-15);
  const double weight_flow_N_s = 2.0e5 / 300.0;  // Eq. V-6: T_vac / I_sp
  EXPECT_NEAR(dxdt[kPropellantConsumedIndex], weight_flow_N_s, 1e-13 * weight_flow_N_s);
  EXPECT_NEAR(dxdt[kMassIndex], -weight_flow_N_s / kStandardGravity_m_s2, 1e-13 * weight_flow_N_s);
}

TEST(Derivative, J2GravityOnThePolarAxis) {
  planet::PlanetConstants earth = round_still_planet();
  earth.j2 = 1.08262668e-3;
  FlightModel model = test::coasting_model(earth, planet::ZonalGravitySettings{.max_degree = 2},
                                           atmosphere::NoAtmosphereSettings{});
  const double r = kRadius + 500e3;
  VariableValues values;
  const Vec3 a = acceleration(model, state(Vec3(0.0, 0.0, r), Vec3(7600.0, 0.0, 0.0), 1000.0), values);
  const double ratio = kRadius / r;
  expect_near(a, Vec3(0.0, 0.0, -kMu / (r * r) * (1.0 - 3.0 * earth.j2 * ratio * ratio)), 1e-13);
}

}  // namespace
}  // namespace openpost::dynamics
