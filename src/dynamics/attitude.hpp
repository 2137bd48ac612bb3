#pragma once
// The "attitude" stage of the equations of motion (docs/steering.md): the body axes the phase's
// steering puts the vehicle in, and every attitude output.

#include <array>
#include <optional>
#include <span>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/math/attitude.hpp"

namespace openpost::dynamics {

// The body axes, and the angle of attack's cosine and sine the aerodynamic forces take.
struct Attitude {
  Mat3 C_BI = Mat3::Identity();  // inertial to body, [IB]
  math::CosSin attack;           // alpha (0 when the relative wind is along y_B or zero)
};

// The attitude from the phase's steering at `values` (which hold everything computed before the
// attitude: time, position, velocities, air data, mass) and, under rate steering, the quaternion
// of the state x. Writes [IB] (IB11 to IB33), the steered set's angles and the other attitude
// outputs the model's derivative reads (FlightModel::derivative_needs_aerodynamic_angles,
// derivative_needs_euler_angles); evaluate_auxiliary writes the rest. C_GI is [IG] at the
// position, v_air_G the atmosphere-relative velocity in the geographic frame. Under angular
// steering a channel whose angle `solved` holds (generalized acceleration steering) takes it
// instead of its law's.
using SolvedAngles = std::array<std::optional<double>, 3>;
[[nodiscard]] Attitude evaluate_attitude(const FlightModel& model, std::span<const double> x, const Mat3& C_GI,
                                         const Vec3& v_air_G, VariableValues& values, const SolvedAngles& solved = {});

// The angle set the phase's angular steering commands; none under rate steering.
[[nodiscard]] std::optional<guidance::AngleSet> steered_angle_set(const FlightModel& model);

// Which attitude outputs not commanded by the steering to compute.
struct AttitudeOutputs {
  bool aerodynamic = false;  // ALPHA BETA BNKANG, ALPHAI BETAI BNKANI (unless steered) and ALPTOT (Eqs. VII-8, V-20)
  bool euler = false;        // the inertial (Eq. VII-9) and relative (Eq. VII-10) Euler angles, unless steered
};

// Those outputs from the body axes C_BI, [IG] at the position (C_GI) and [GA] of the relative
// wind (C_AG).
void evaluate_unsteered_attitude(const FlightModel& model, const Mat3& C_BI, const Mat3& C_GI, const Mat3& C_AG,
                                 AttitudeOutputs outputs, VariableValues& values);

// What the body rates of rate steering options 2 to 9 read of the state and its derivative.
struct BodyRateConditions {
  Vec3 r_I;
  Vec3 v_I;
  Vec3 a_I;  // the translational acceleration the derivative integrates
  Vec3 planet_rate_I;
  Mat3 C_GI;
  Mat3 C_BI;
  Vec3 v_air_G;
};

// The body rates ROLBD PITBD YAWBD (0 under angular steering) and, under rate steering, the
// quaternion's rate into dxdt (Eqs. V-40, V-41), from the option's polynomials (Eqs. V-45 to
// V-55) and, for options 2 to 9, the rotation of the reference frame (Eqs. V-56 to V-61). Called
// after the forces: options 2 to 8 need the acceleration, which the attitude at x fixes whatever
// the rates, so the velocity frame's rotation is exact. Reads the angles evaluate_attitude wrote.
void evaluate_body_rates(const FlightModel& model, std::span<const double> x, const BodyRateConditions& conditions,
                         VariableValues& values, std::span<double> dxdt);

// [GA], Eq. III-8, from the velocity itself: x_A along v_G, y_A horizontal to its right, the
// same matrix as make_C_AG(Az, gamma) without trigonometry. A vertical velocity takes Az = 0, a
// zero velocity the local horizontal North (the conventions of the azimuth and flight-path
// outputs, auxiliary.cpp).
[[nodiscard]] Mat3 velocity_frame_C_AG(const Vec3& v_G);

}  // namespace openpost::dynamics
