#include "openpost/dynamics/equations_of_motion.hpp"

#include <algorithm>
#include <cmath>

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/planet/geodetic.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {
namespace {

using namespace variable_groups;

// [GA], Eq. III-8, from the velocity itself: x_A along v_G, y_A horizontal to its right, the
// same matrix as make_C_AG(Az, gamma) without trigonometry. A vertical velocity takes Az = 0, a
// zero velocity the local horizontal North (the conventions of the azimuth and flight-path
// outputs, auxiliary.cpp).
Mat3 velocity_frame_C_AG(const Vec3& v_G) {
  const double horizontal = std::hypot(v_G.x(), v_G.y());
  const double speed = std::hypot(horizontal, v_G.z());
  const double cos_az = horizontal > 0.0 ? v_G.x() / horizontal : 1.0;
  const double sin_az = horizontal > 0.0 ? v_G.y() / horizontal : 0.0;
  const double cos_gamma = speed > 0.0 ? horizontal / speed : 1.0;
  const double sin_gamma = speed > 0.0 ? -v_G.z() / speed : 0.0;
  Mat3 C;
  C << cos_gamma * cos_az, cos_gamma * sin_az, -sin_gamma,
       -sin_az, cos_az, 0.0,
       sin_gamma * cos_az, sin_gamma * sin_az, cos_gamma;
  return C;
}

}  // namespace

void evaluate_derivative(const FlightModel& model, double t, std::span<const double> x, std::span<double> dxdt,
                         VariableValues& values) {
  const Vec3 r_I = position_I(x);
  const Vec3 v_I = velocity_I(x);
  const double mass_kg = x[kMassIndex];
  const Vec3 omega_I(0.0, 0.0, model.planet.rotation_rate_rad_s);
  // The vehicle-model blocks of the state stand still unless their model moves them below.
  std::fill(dxdt.begin() + kPropellantConsumedIndex, dxdt.begin() + kFirstIntegralIndex, 0.0);

  // Position over the oblate planet (Eq. IV-1): the geodetic height without its latitude.
  values[kTime] = t;
  values[kPhaseTime] = t - model.phase_start_time_s;
  set_components(values, kPosition, r_I);
  const double radius = r_I.norm();
  const planet::GeodeticNormal normal = planet::geodetic_normal(model.spheroid, std::hypot(r_I.x(), r_I.y()), r_I.z());
  values[kRadius] = radius;
  values[kSurfaceRadius] = model.spheroid.surface_radius_from_sin_lat_m(r_I.z() / radius);
  values[kAltitude] = normal.height_m;
  const Mat3 C_GI = math::make_C_GI(r_I);

  // Inertial, planet-relative and atmosphere-relative velocities (Eqs. IV-16 to IV-18, VII-7).
  set_components(values, kVelocity, v_I);
  values[kInertialSpeed] = v_I.norm();
  const Vec3 v_rel_I = v_I - omega_I.cross(r_I);
  const Vec3 v_rel_G = C_GI * v_rel_I;
  set_components(values, kRelativeVelocity, v_rel_I);
  set_components(values, kRelativeVelocityG, v_rel_G);
  values[kRelativeSpeed] = v_rel_I.norm();
  const Vec3 wind_G = model.wind.calm() ? Vec3::Zero() : model.wind.wind_G(values[model.wind_argument]);
  const Vec3 wind_I = atmosphere::wind_I(wind_G, C_GI);
  set_components(values, kWind, wind_I);
  const Vec3 v_air_I = v_rel_I - wind_I;
  const Vec3 v_air_G = v_rel_G - wind_G;
  set_components(values, kAirVelocity, v_air_I);
  const double airspeed = v_air_I.norm();
  values[kAirspeed] = airspeed;
  if (model.derivative_needs_auxiliary) evaluate_auxiliary(model, values);

  // Atmosphere at the oblate altitude and air data.
  const atmosphere::AtmosphereState air = model.atmosphere->evaluate(normal.height_m);
  values[kPressure] = air.pressure_Pa;
  values[kDensity] = air.density_kg_m3;
  values[kTemperature] = air.temperature_K;
  values[kSpeedOfSound] = air.speed_of_sound_m_s;
  const double dynamic_pressure_Pa = 0.5 * air.density_kg_m3 * airspeed * airspeed;
  values[kMach] = atmosphere::mach_number(airspeed, air.speed_of_sound_m_s);
  values[kDynamicPressure] = dynamic_pressure_Pa;
  values[kReynolds] = air.dynamic_viscosity_Pa_s > 0.0 ? air.density_kg_m3 * airspeed *
                                                             model.aerodynamics.reference_length_m /
                                                             air.dynamic_viscosity_Pa_s
                                                       : 0.0;

  // Vehicle (propulsion and staging come with the vehicle models).
  values[kMass] = mass_kg;
  values[kWeight] = mass_kg * kStandardGravity_m_s2;
  values[kPropellant] = 0.0;
  values[kWeightRate] = 0.0;

  // Attitude: constant aerodynamic angles from the atmosphere-relative velocity (Eqs. III-8, III-9).
  const AerodynamicAttitude& attitude = model.attitude;
  values[kAlpha] = attitude.alpha_rad;
  values[kBeta] = attitude.beta_rad;
  values[kBank] = attitude.bank_rad;
  values[kTotalAlpha] = attitude.total_alpha_rad;
  const Mat3 C_BI = attitude.C_BA * velocity_frame_C_AG(v_air_G) * C_GI;

  // Aerodynamic forces (Eqs. V-14 to V-21); thrust comes with the vehicle models.
  const vehicle::AeroForces aero =
      vehicle::aerodynamic_forces(model.aerodynamics, values, dynamic_pressure_Pa, attitude.alpha_rad);
  values[kCd] = aero.coefficients.cd;
  values[kCl] = aero.coefficients.cl;
  values[kCy] = aero.coefficients.cy;
  values[kCa] = aero.coefficients.ca;
  values[kCn] = aero.coefficients.cn;
  values[kDrag] = aero.drag_N;
  values[kLift] = aero.lift_N;
  values[kSide] = aero.side_N;
  set_components(values, kAeroForceB, aero.force_B_N);
  values[kThrust] = 0.0;

  // Gravity (Eqs. IV-2 to IV-4) and the sensed acceleration, Eq. V-22. A massless vehicle (no
  // WGTSG) can only coast: the flight refuses one with aerodynamics.
  const Vec3 g_I = planet::gravity_acceleration_I(model.gravity, r_I);
  set_components(values, kGravity, g_I);
  values[kGravityMagnitude] = g_I.norm();
  const Vec3 sensed_B = mass_kg > 0.0 ? Vec3(aero.force_B_N / mass_kg) : Vec3::Zero();
  const Vec3 sensed_I = C_BI.transpose() * sensed_B;  // Eq. VII-7: [IB]^-1 (A_TB + A_AB)
  set_components(values, kSensedB, sensed_B);
  set_components(values, kSensed, sensed_I);
  values[kSensedMagnitude] = sensed_I.norm();

  // Translational equations, Eq. VI-3, with the launch hold-down (Eqs. VI-36 to VI-38).
  Vec3 a_I = g_I + sensed_I;
  switch (model.hold_down) {
    case HoldDown::none:
      break;
    case HoldDown::vertical:  // Eq. VI-36: r and v turn rigidly with the planet
      a_I = omega_I.cross(v_I);
      break;
    case HoldDown::horizontal: {  // Eqs. VI-37, VI-38: the vertical component keeps the radius
      const Vec3 v_G = C_GI * v_I;
      Vec3 a_G = C_GI * a_I;
      a_G.z() = (v_G.x() * v_G.x() + v_G.y() * v_G.y()) / radius;
      a_I = C_GI.transpose() * a_G;
      break;
    }
  }
  set_vector(dxdt, kPositionIndex, v_I);
  set_vector(dxdt, kVelocityIndex, a_I);
  dxdt[kMassIndex] = 0.0;

  // User integrals (POST's additional integrals).
  const std::size_t integrals = model.integrands.size();
  for (std::size_t i = 0; i < integrals; ++i) {
    values[user_integral_variable(i)] = x[kFirstIntegralIndex + i];
    dxdt[kFirstIntegralIndex + i] = values[model.integrands[i]];
  }
}

void evaluate_all(const FlightModel& model, double t, std::span<const double> x, std::span<double> dxdt,
                  VariableValues& values) {
  evaluate_derivative(model, t, x, dxdt, values);
  evaluate_auxiliary(model, values);
}

}  // namespace openpost::dynamics
