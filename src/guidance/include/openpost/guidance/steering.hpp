#pragma once
// The steering model of a phase (manual "Steering Model", Eqs. V-40 to V-65): what sets the
// vehicle's attitude.
//   Angular steering: one of three angle triplets, each angle by its own law (separate channel
//     steering; the triplets are not mixed): the aerodynamic angles (alpha, beta, bank; Eq.
//     III-9), the inertial aerodynamic angles (the same about the inertial velocity, Fig. III-8),
//     the inertial Euler angles from the launch frame L (roll, yaw, pitch; Eq. III-5) or
//     the relative Euler angles from the geographic frame G (yaw, pitch, roll; Eq. III-7).
//   Rate steering: body rates from polynomials drive the launch-to-body quaternion (Eq. V-40),
//     which the equations of motion integrate (state_layout.hpp).

#include <array>
#include <optional>
#include <variant>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/guidance/channel_law.hpp"
#include "openpost/math/attitude.hpp"

namespace openpost::guidance {

enum class AngleSet { aerodynamic, inertial_euler, relative_euler, inertial_aerodynamic };

// The channels in the order of each set's name: aerodynamic and inertial aerodynamic (alpha, beta,
// bank), inertial Euler (roll, yaw, pitch), relative Euler (yaw, pitch, roll).
// An angle with its cosine and sine.
struct KnownAngle {
  double rad = 0.0;
  math::CosSin cs;
};

struct AngularSteering {
  AngleSet set = AngleSet::aerodynamic;
  std::array<ChannelLaw, 3> channels;
  // The angle of each channel whose law is a constant, with its cosine and sine, as
  // remember_constant_angles found them: the attitude then evaluates no trigonometric function
  // for that channel (a held yaw or bank would otherwise cost a sincos at every derivative).
  std::array<std::optional<KnownAngle>, 3> constant_angles;
};

// Fills steering.constant_angles from the laws as they now are (call it once they are final, when
// the phase starts). A law changed afterwards only costs the saving: the cosine and sine are
// reused only for the very angle (bit for bit) they were computed from.
void remember_constant_angles(AngularSteering& steering);

// The output variables of a set's angles, in its order (ALPHA BETA BNKANG; ROLI YAWI PITI;
// YAWR PITR ROLR; ALPHAI BETAI BNKANI).
[[nodiscard]] std::array<VariableId, 3> angle_variables(AngleSet set);

// Rate steering: the body rates (omega_x, omega_y, omega_z) of the body relative to the inertial
// frame, in body axes, drive the quaternion. Option 1 of the manual's nine gives them as cubic
// polynomials (Eq. V-45; rad/s per unit of the argument^i); options 2 to 8 give three of the six
// rates (omega_x, omega_y, omega_z, alpha_dot, beta_dot, bank_dot) and option 9 the relative Euler
// angle rates (yaw, pitch, roll), the others following from the kinematics (Eqs. V-46 to V-61,
// rate_kinematics.hpp).
struct RateSteering {
  std::size_t option = 1;                    // 1 to 9
  std::array<PolynomialLaw, 3> body_rates;   // those the option gives
  std::array<PolynomialLaw, 3> angle_rates;  // alpha, beta, bank (2 to 8); yaw, pitch, roll (9)
};

using Steering = std::variant<AngularSteering, RateSteering>;

// The frames an attitude is measured from, at the current state.
struct ReferenceFrames {
  Mat3 C_LI;  // inertial to launch, [IL] (Eq. III-2), fixed at event 1
  Mat3 C_GI;  // inertial to geographic, [IG] (Eq. III-6)
  Mat3 C_AG;  // geographic to atmosphere-relative velocity system, [GA] (Eq. III-8)
  Mat3 C_AG_inertial = Mat3::Identity();  // [GA] of the inertial velocity (Eq. III-8 with GAMMAI, AZVELI)
};

// The three commanded angles of angular steering at `values` (rad), in channel order.
[[nodiscard]] std::array<double, 3> commanded_angles(const AngularSteering& steering, const VariableValues& values);

// The body axes those angles put relative to the inertial frame, C_BI = [IB]:
// [AB][GA][IG] (Eqs. III-9, III-8, III-6; [GA] of the inertial velocity for the inertial
// aerodynamic angles), [LB][IL] (Eqs. III-5, III-2) or [GB][IG] (Eqs. III-7,
// III-6).
[[nodiscard]] Mat3 attitude_C_BI(AngleSet set, const std::array<double, 3>& angles, const ReferenceFrames& frames);

// The same for the steering's angles in channel order, using its remembered constant angles.
[[nodiscard]] Mat3 attitude_C_BI(const AngularSteering& steering, const std::array<double, 3>& angles,
                                 const ReferenceFrames& frames);

// The body rates and the angle rates of rate steering's polynomials at `values` (rad/s, in
// their orders; those the option does not take are 0).
[[nodiscard]] Vec3 commanded_body_rates(const RateSteering& steering, const VariableValues& values);
[[nodiscard]] Vec3 commanded_angle_rates(const RateSteering& steering, const VariableValues& values);

}  // namespace openpost::guidance
