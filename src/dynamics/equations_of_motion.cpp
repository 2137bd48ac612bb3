#include "openpost/dynamics/equations_of_motion.hpp"

#include <algorithm>
#include <cmath>

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/flight_messages.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/math/angles.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/planet/geodetic.hpp"
#include "attitude.hpp"
#include "force_stage.hpp"
#include "heating_stage.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {
namespace {

using namespace variable_groups;

static_assert(kVelocityLosses.size() <= kVelocityLossCount);

// Velocity losses (Eq. VII-28) along u, the inertial or atmosphere-relative velocity's direction
// (the thrust's while that velocity is zero); the margin (Eqs. VII-29, VII-30) is an auxiliary
// output (AuxiliaryGroups::velocity_margin). By
// construction VIDEAL - TVLR - DLR - GLR - ATLR is the integral of the rate of change of |V_I|
// (inertial losses; the relative ones leave out the frame's rotation and the wind).
void velocity_losses(const FlightModel& model, const vehicle::PropulsionOutput& thrust, const Vec3& aero_force_B_N,
                     const Vec3& g_I, const Mat3& C_BI, std::span<const double> x, std::span<double> dxdt,
                     VariableValues& values) {
  const double mass_kg = x[kMassIndex];
  const bool inertial = model.velocity_loss_frame == VelocityLossFrame::inertial;
  const Vec3 velocity_I = inertial ? components(values, kVelocity) : components(values, kAirVelocity);
  const double speed = inertial ? values[kInertialSpeed] : values[kAirspeed];  // |velocity_I|, already known
  Vec3 u_I = Vec3::Zero();
  if (speed > 0.0)
    u_I = velocity_I * (1.0 / speed);
  else if (thrust.thrust_N > 0.0)
    u_I = C_BI.transpose() * thrust.force_B_N.normalized();
  const Vec3 u_B = C_BI * u_I;
  const std::size_t k = kVelocityLossIndex;
  if (mass_kg > 0.0) {
    const double per_kg = 1.0 / mass_kg;
    dxdt[k] = thrust.vacuum_thrust_N * per_kg;                              // ideal velocity
    dxdt[k + 1] = (thrust.thrust_N - thrust.force_B_N.dot(u_B)) * per_kg;   // thrust-vector loss
    dxdt[k + 2] = -aero_force_B_N.dot(u_B) * per_kg;                        // aerodynamic loss
    dxdt[k + 4] = thrust.pressure_thrust_loss_N * per_kg;                   // back-pressure loss
  }
  dxdt[k + 3] = -g_I.dot(u_I);  // gravity loss
  for (std::size_t i = 0; i < kVelocityLosses.size(); ++i) values[kVelocityLosses[i]] = x[k + i];
  values[kLossSum] = x[k] - x[k + 1] - x[k + 2] - x[k + 3] - x[k + 4];
}

}  // namespace

void evaluate_derivative(const FlightModel& model, double t, std::span<const double> x, std::span<double> dxdt,
                         VariableValues& values) {
  const Vec3 r_I = position_I(x);
  const Vec3 v_I = velocity_I(x);
  const double mass_kg = x[kMassIndex];
  const Vec3 omega_I(0.0, 0.0, model.planet.rotation_rate_rad_s);
  // The vehicle-model blocks of the state stand still unless their model moves them below. Zeroed
  // by Eigen's vector stores: std::fill compiles to `rep stos`, whose start-up costs more here.
  constexpr int kVehicleBlocks = static_cast<int>(kFirstIntegralIndex - kPropellantConsumedIndex);
  Eigen::Map<Eigen::Matrix<double, kVehicleBlocks, 1>>(dxdt.data() + kPropellantConsumedIndex).setZero();

  // Position over the oblate planet (Eq. IV-1): the geodetic height without its latitude.
  values[kTime] = t;
  values[kPhaseTime] = t - model.phase_start_time_s;
  set_components(values, kPosition, r_I);
  const double radius = r_I.norm();
  const double equatorial_distance = std::sqrt(r_I.x() * r_I.x() + r_I.y() * r_I.y());  // not std::hypot: slower
  const double altitude_m = planet::geodetic_height_m(model.spheroid, equatorial_distance, r_I.z());
  values[kRadius] = radius;
  values[kSurfaceRadius] = model.spheroid.surface_radius_from_sin_lat_m(r_I.z() / radius);
  values[kAltitude] = altitude_m;
  // Geopotential altitude, Eq. IV-6: H = R_A h / (R_A + h), R_A the mean of RE and RP.
  const double mean_radius_m = 0.5 * (model.spheroid.equatorial_radius_m() + model.spheroid.polar_radius_m());
  values[kGeopotentialAltitude] = mean_radius_m * altitude_m / (mean_radius_m + altitude_m);
  const Mat3 C_GI = math::make_C_GI(r_I, equatorial_distance, radius);

  // Inertial, planet-relative and atmosphere-relative velocities (Eqs. IV-16 to IV-18, VII-7).
  set_components(values, kVelocity, v_I);
  set_components(values, kInertialVelocityG, C_GI * v_I);
  values[kInertialSpeed] = v_I.norm();
  const Vec3 v_rel_I = v_I - omega_I.cross(r_I);
  const Vec3 v_rel_G = C_GI * v_rel_I;
  set_components(values, kRelativeVelocity, v_rel_I);
  set_components(values, kRelativeVelocityG, v_rel_G);
  values[kRelativeSpeed] = v_rel_I.norm();
  const Vec3 wind_G = model.wind.calm() ? Vec3::Zero() : model.wind.wind_G(values[model.wind_argument]);
  const Vec3 wind_I = atmosphere::wind_I(wind_G, C_GI);
  set_components(values, kWind, wind_I);
  // The wind's azimuth, where it blows to (AZW + AZWB of Eq. IV-16); 0 with no horizontal wind.
  values[kWindAzimuth] = wind_G.x() != 0.0 || wind_G.y() != 0.0 ? math::wrap_two_pi(std::atan2(wind_G.y(), wind_G.x())) : 0.0;
  const Vec3 v_air_I = v_rel_I - wind_I;
  const Vec3 v_air_G = v_rel_G - wind_G;
  set_components(values, kAirVelocity, v_air_I);
  set_components(values, kAirVelocityG, v_air_G);
  const double airspeed = v_air_I.norm();
  values[kAirspeed] = airspeed;
  if (model.derivative_auxiliary.any()) evaluate_auxiliary(model, x, values, model.derivative_auxiliary);

  // Atmosphere at the oblate altitude, its density scaled by ATMSCL, and air data (Eq. V-17).
  atmosphere::AtmosphereState air = model.atmosphere->evaluate(altitude_m);
  air.density_kg_m3 *= model.density_scale;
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

  // Mass properties (Eqs. V-3, V-4): the propellant consumed since it was loaded is integrated.
  const double weight_N = mass_kg * kStandardGravity_m_s2;
  values[kMass] = mass_kg;
  values[kWeight] = weight_N;
  values[kPropellantConsumed] = x[kPropellantConsumedIndex];
  values[kPropellant] = model.propellant_loaded_N - x[kPropellantConsumedIndex];
  values[kJettisoned] = model.jettisoned_at_event_N;
  values[kImpulse] = model.impulse_at_event_m_s;
  values[kImpulsePropellant] = model.impulse_propellant_at_event_N;

  // Gravity (Eqs. IV-2 to IV-4).
  const Vec3 g_I = planet::gravity_acceleration_I(model.gravity, r_I);
  set_components(values, kGravity, g_I);
  values[kGravityMagnitude] = g_I.norm();

  // The user integrals' values, known from the state.
  for (std::size_t i = 0; i < model.integrands.size(); ++i) values[user_integral_variable(i)] = x[kFirstIntegralIndex + i];

  // The user variables known from the state (tables and steering laws may read them).
  if (model.user_variables) evaluate_user_variables(*model.user_variables, ComputedAt::state, values);

  // The force part (force_stage.hpp): attitude -> static trim -> aerodynamic forces ->
  // propulsion -> sensed acceleration (Eq. V-22), solved for the controls of generalized
  // acceleration steering (Eqs. V-66 to V-68).
  const Forces forces = evaluate_forces(model, x,
                                        ForceConditions{.C_GI = C_GI, .v_air_G = v_air_G, .air = air,
                                                        .dynamic_pressure_Pa = dynamic_pressure_Pa,
                                                        .mass_kg = mass_kg},
                                        values);
  const Mat3& C_BI = forces.C_BI;
  const vehicle::PropulsionOutput& thrust = forces.thrust;
  const Vec3& sensed_I = forces.sensed_I;
  set_components(values, kAirVelocityB, C_BI * v_air_I);
  // The sensed acceleration's vertical component (along the geocentric radius, up) and the
  // magnitude of its horizontal part.
  const Vec3 up_I = r_I / radius;
  const double vertical = sensed_I.dot(up_I);
  values[kVerticalAcceleration] = vertical;
  values[kHorizontalAcceleration] = (sensed_I - vertical * up_I).norm();

  // The weight flow, dW/dt = -W_dot (Eq. V-4).
  if (thrust.weight_flow_N_s > 0.0 && !(mass_kg > 0.0))
    throw DiagnosticError(make_diagnostic(messages::mass_exhausted, mass_kg, thrust.thrust_N));
  dxdt[kMassIndex] = -thrust.weight_flow_N_s / kStandardGravity_m_s2;
  dxdt[kPropellantConsumedIndex] = thrust.weight_flow_N_s;

  // Aeroheating (Eqs. V-23 to V-39): the rates from the air data and attitude above, the heat
  // loads from the state.
  evaluate_heating(model.heating, x, dxdt, values);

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

  // The body rates and, under rate steering, the quaternion's rate (Eqs. V-40 to V-61): after the
  // acceleration, which options 2 to 8 read.
  evaluate_body_rates(model, x,
                      BodyRateConditions{.r_I = r_I, .v_I = v_I, .a_I = a_I, .planet_rate_I = omega_I, .C_GI = C_GI,
                                         .C_BI = C_BI, .v_air_G = v_air_G},
                      values, dxdt);

  velocity_losses(model, thrust, forces.aero.force_B_N, g_I, C_BI, x, dxdt, values);

  // The target vehicle (Eq. VII-37): passive, out of the atmosphere and unpowered, so only the
  // phase's gravity field moves it; the relative state is the active vehicle's minus the target's.
  if (model.auxiliary.target_vehicle) {
    const std::size_t k = target_index(model.integrands.size());
    const Vec3 r_IT(x[k], x[k + 1], x[k + 2]);
    const Vec3 v_IT(x[k + 3], x[k + 4], x[k + 5]);
    const Vec3 a_IT = planet::gravity_acceleration_I(model.gravity, r_IT);
    set_vector(dxdt, k, v_IT);
    set_vector(dxdt, k + 3, a_IT);
    set_components(values, kTargetPosition, r_IT);
    set_components(values, kTargetVelocity, v_IT);
    set_components(values, kTargetAcceleration, a_IT);
    set_components(values, kRelativePosition, r_I - r_IT);
    set_components(values, kRelativeVelocityToTarget, v_I - v_IT);
    set_components(values, kRelativeAcceleration, a_I - a_IT);
  }
  if (model.derivative_late_auxiliary.any()) evaluate_auxiliary(model, x, values, model.derivative_late_auxiliary);
  if (model.user_variables) evaluate_user_variables(*model.user_variables, ComputedAt::late, values);

  // User integrals (POST's additional integrals): their rates, the integrands' values.
  const std::size_t integrals = model.integrands.size();
  for (std::size_t i = 0; i < integrals; ++i) dxdt[kFirstIntegralIndex + i] = values[model.integrands[i]];
}

void evaluate_all(const FlightModel& model, double t, std::span<const double> x, std::span<double> dxdt,
                  VariableValues& values) {
  evaluate_derivative(model, t, x, dxdt, values);
  evaluate_auxiliary(model, x, values, model.row_auxiliary);
}

}  // namespace openpost::dynamics
