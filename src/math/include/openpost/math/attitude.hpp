#pragma once
// The attitude angle sets of manual Section III ("Attitude Angles"), radians inside.

#include <cmath>

namespace openpost::math {

// A coordinate axis of a frame, for elementary rotations.
enum class Axis { x, y, z };

// An angle's cosine and sine, for rotations built without evaluating them again.
struct CosSin {
  double cos = 1.0;
  double sin = 0.0;
};

// The cosine and sine of an angle; exactly (1, 0) at zero without evaluating them, as the
// commonest steering angles (a roll, sideslip, bank or angle of attack held at zero) are.
[[nodiscard]] inline CosSin cos_sin(double angle_rad) {
  if (angle_rad == 0.0) return {};
  return {.cos = std::cos(angle_rad), .sin = std::sin(angle_rad)};
}

// Inertial Euler angles, measured from the launch (L) frame: roll first, yaw second, pitch third
// (fig. III-5). All zero puts the body axes on the launch axes (x_B along the launch vertical).
struct InertialEulerAngles {
  double roll_rad = 0.0;   // phi_I
  double yaw_rad = 0.0;    // psi_I
  double pitch_rad = 0.0;  // theta_I
};

// Relative Euler angles, measured from the geographic (G) frame: yaw (azimuth of x_B, clockwise
// from North) first, pitch (elevation of x_B above the local horizontal) second, roll third
// (fig. III-6).
struct RelativeEulerAngles {
  double yaw_rad = 0.0;    // psi_R
  double pitch_rad = 0.0;  // theta_R
  double roll_rad = 0.0;   // phi_R
};

// Aerodynamic angles, measured from the atmosphere-relative velocity (A) frame: bank about the
// velocity first, sideslip (positive nose-left, a negative rotation) second, angle of attack
// (positive nose-up) third (fig. III-7). The same set about the inertial velocity gives the
// inertial aerodynamic angles (fig. III-8).
struct AerodynamicAngles {
  double bank_rad = 0.0;      // sigma
  double sideslip_rad = 0.0;  // beta
  double attack_rad = 0.0;    // alpha
};

}  // namespace openpost::math
