#pragma once
// The kinematics behind rate steering options 2 to 9 (manual Eqs. V-46 to V-61). The body's
// inertial rate is the rate of a reference frame plus the rates of the angles that set the body in
// it:
//   omega_B = a + M theta_dot,
// with, for the aerodynamic angles (options 2 to 8; [BA] = R_y(alpha) R_z(-beta) R_x(bank), Eq.
// III-9) a = omega of the velocity system A, in B, and the columns of M
//   alpha_dot: (0, 1, 0),  beta_dot: (sin alpha, 0, -cos alpha),  bank_dot: d = x_A in B
//   = (cos alpha cos beta, sin beta, sin alpha cos beta)                           (Eqs. V-47, V-59)
// and, for the relative Euler angles (option 9; [GB] = R_x(roll) R_y(pitch) R_z(yaw), Eq. III-7),
// a = omega of the geographic frame G, in B, and
//   yaw_dot: (-sin pitch, sin roll cos pitch, cos roll cos pitch),
//   pitch_dot: (0, cos roll, -sin roll),  roll_dot: (1, 0, 0)                     (Eq. V-54).
// Each option gives three of the six rates (omega_x, omega_y, omega_z, theta_dot_1..3) and the
// three equations give the others: Eqs. V-48 to V-53 are these solutions written out.

#include <array>
#include <cstddef>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/math/attitude.hpp"

namespace openpost::guidance {

struct RateKinematics {
  Vec3 reference_rate_B = Vec3::Zero();  // a
  Mat3 angle_rate_axes = Mat3::Zero();   // M, one column per angle, in the set's order
};

[[nodiscard]] RateKinematics aerodynamic_rate_kinematics(const math::AerodynamicAngles& angles,
                                                         const Vec3& velocity_frame_rate_B);
[[nodiscard]] RateKinematics relative_rate_kinematics(const math::RelativeEulerAngles& angles,
                                                      const Vec3& geographic_frame_rate_B);

// Which of (omega_x, omega_y, omega_z, theta_dot_1, theta_dot_2, theta_dot_3) option 1..9 gives:
//   1 omega_x omega_y omega_z   2 alpha beta bank rates   3 bank_dot omega_y omega_z
//   4 omega_x alpha_dot omega_z   5 omega_x omega_y beta_dot   6 bank_dot alpha_dot omega_z
//   7 omega_x alpha_dot beta_dot   8 bank_dot omega_y beta_dot   9 yaw pitch roll rates.
[[nodiscard]] std::array<bool, 6> given_rates(std::size_t option);

// The body rates of `option` from the rates it gives (the others in `body_rates` and
// `angle_rates` are ignored). Throws DiagnosticError GUIDANCE_RATE_OPTION_SINGULAR when the
// option's equations have no unique solution at these angles (e.g. d_1 = 0 in Eq. V-50).
[[nodiscard]] Vec3 option_body_rates(std::size_t option, const Vec3& body_rates, const Vec3& angle_rates,
                                     const RateKinematics& kinematics);

// The rotation rate of the geographic frame G (North, East, Down at the geocentric latitude,
// Eq. III-6) at r_I moving at v_I, in G: (v_E / r, -v_N / r, -v_E tan(lat) / r), with (v_N, v_E)
// the inertial velocity in G (Eqs. V-55, V-61).
[[nodiscard]] Vec3 geographic_frame_rate_G(const Vec3& r_I, const Vec3& v_I, const Mat3& C_GI);

// The rotation rate of the velocity system A of v_G (x_A along it, y_A horizontal, Eq. III-8)
// relative to G, in A, when v_G changes at v_dot_G (its rate in G's axes):
// Az_dot (-sin gamma, 0, cos gamma) + (0, gamma_dot, 0)                   (Eqs. V-58, V-60, V-61).
[[nodiscard]] Vec3 velocity_frame_rate_A(const Vec3& v_G, const Vec3& v_dot_G);

}  // namespace openpost::guidance
