#pragma once
// The attitude quaternion of manual Eqs. III-3, III-4 and V-40 to V-44.
//
// POST's quaternion e = (e0, e1, e2, e3) has its scalar part first and describes the launch-to-
// body rotation: [LB] (our C_BL) follows from it by Eq. III-4, and it composes by the Hamilton
// product, so that the DCM of a * b is C(b) * C(a) (the rotation a is applied first).

#include "openpost/core/linear_algebra.hpp"
#include "openpost/math/attitude.hpp"

namespace openpost::math {

struct Quaternion {
  double e0 = 1.0;  // scalar part
  double e1 = 0.0;
  double e2 = 0.0;
  double e3 = 0.0;
};

// Hamilton product a * b (the "*" of Eqs. V-42 and V-44).
[[nodiscard]] Quaternion operator*(const Quaternion& a, const Quaternion& b);

// The rotation by angle_rad about a coordinate axis: cos(a/2) + sin(a/2) i, j or k (the factors
// of Eq. V-43).
[[nodiscard]] Quaternion axis_quaternion(Axis axis, double angle_rad);

[[nodiscard]] double norm(const Quaternion& q);
[[nodiscard]] Quaternion normalized(const Quaternion& q);

// [LB] from the quaternion, Eq. III-4. The quaternion need not be of unit norm: it is normalized
// first, which removes the drift that integrating Eq. III-3 accumulates.
[[nodiscard]] Mat3 make_C_BL(const Quaternion& q);

// The quaternion rate of Eq. III-3 (equivalently Eqs. V-40 and V-41, e_dot = 0.5 [E] omega),
// for body angular rates omega_B = (omega_x, omega_y, omega_z) of the body relative to the
// inertial frame, in body components. Returned as the four derivatives (de0/dt, ..., de3/dt).
[[nodiscard]] Quaternion quaternion_rate(const Quaternion& q, const Vec3& omega_B_rad_s);

// Initial quaternion from the inertial Euler angles, Eqs. V-42 and V-43:
// e = e(phi_I) * e(psi_I) * e(theta_I).
[[nodiscard]] Quaternion quaternion_from_inertial_euler(const InertialEulerAngles& angles);

// The unit quaternion (with e0 >= 0) whose Eq. III-4 matrix is the given C_BL (Shepperd's
// method: well conditioned for every rotation).
[[nodiscard]] Quaternion quaternion_from_C_BL(const Mat3& C_BL);

// Initial quaternion from the aerodynamic angles, Eq. V-44. The manual chains the elementary
// quaternions of [IL]^T, [IG], [GA] and [AB]; we compose the same rotations as matrices,
// C_BL = C_BA * C_AG * C_GI * C_LI^T, and convert once, which gives the same rotation.
[[nodiscard]] Quaternion quaternion_from_aerodynamic(const AerodynamicAngles& aero,
                                                     double azimuth_A_rad,
                                                     double flight_path_angle_A_rad,
                                                     const Mat3& C_GI, const Mat3& C_LI);

}  // namespace openpost::math
