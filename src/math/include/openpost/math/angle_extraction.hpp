#pragma once
// Attitude angles recovered from the direction-cosine matrices, manual Eqs. VII-8 to VII-10.
//
// Each extraction inverts the matching construction of frames.hpp for every rotation. Near the
// singular attitude of a set (middle angle at +-90 deg) the first and third angles are no longer
// separable; there the first is set to zero and the third carries the whole rotation, so that
// rebuilding the matrix from the angles still gives the matrix back.

#include "openpost/core/linear_algebra.hpp"
#include "openpost/math/attitude.hpp"

namespace openpost::math {

// Eq. VII-9: inertial Euler angles from [LB].
[[nodiscard]] InertialEulerAngles inertial_euler_from_C_BL(const Mat3& C_BL);

// Eq. VII-10: relative Euler angles from [GB].
[[nodiscard]] RelativeEulerAngles relative_euler_from_C_BG(const Mat3& C_BG);

// The aerodynamic angles from [AB] (the inverse of Eq. III-9).
[[nodiscard]] AerodynamicAngles aerodynamic_from_C_BA(const Mat3& C_BA);

// Eq. VII-8: the aerodynamic angles from the attitude [GB] and the atmosphere-relative velocity
// direction (azimuth Az_A, flight-path angle gamma_A). Angle of attack and sideslip follow from
// the body components of the relative velocity, alpha = atan(V_zB / V_xB) and
// beta = asin(V_yB / |V|); the bank angle from [AB] = [GB][GA]^T.
[[nodiscard]] AerodynamicAngles aerodynamic_from_attitude(const Mat3& C_BG, double azimuth_A_rad,
                                                          double flight_path_angle_A_rad);

// Angle of attack and sideslip from the atmosphere-relative velocity in body axes (Eq. VII-8);
// the bank angle is left at zero (it needs the attitude, see aerodynamic_from_attitude).
[[nodiscard]] AerodynamicAngles attack_and_sideslip(const Vec3& v_rel_B);

}  // namespace openpost::math
