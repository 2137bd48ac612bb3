#include "openpost/math/angle_extraction.hpp"

#include <cmath>

#include "openpost/math/frames.hpp"

namespace openpost::math {

// Each set is C = R_c(third) R_b(middle) R_a(first). The middle angle comes from the one element
// that holds its sine (as an atan2 against the norm of its column or row, which stays accurate
// near +-90 deg) and the third from its two elements; the first angle is then read from the
// residual rotation R_a(first) = R_b^T R_c^T C. Near the singular attitude the third angle's
// elements vanish and it may take any value, but the residual still makes R_c R_b R_a equal C.

InertialEulerAngles inertial_euler_from_C_BL(const Mat3& C) {
  InertialEulerAngles a;  // Eq. VII-9: C = R_y(pitch) R_z(yaw) R_x(roll)
  a.yaw_rad = std::atan2(-C(1, 0), std::hypot(C(0, 0), C(2, 0)));
  a.pitch_rad = std::atan2(C(2, 0), C(0, 0));
  const Mat3 R_x = elementary_rotation(Axis::z, a.yaw_rad).transpose() *
                   elementary_rotation(Axis::y, a.pitch_rad).transpose() * C;
  a.roll_rad = std::atan2(R_x(1, 2), R_x(1, 1));
  return a;
}

RelativeEulerAngles relative_euler_from_C_BG(const Mat3& C) {
  RelativeEulerAngles a;  // Eq. VII-10: C = R_x(roll) R_y(pitch) R_z(yaw)
  a.pitch_rad = std::atan2(-C(0, 2), std::hypot(C(1, 2), C(2, 2)));
  a.roll_rad = std::atan2(C(1, 2), C(2, 2));
  const Mat3 R_z = elementary_rotation(Axis::y, a.pitch_rad).transpose() *
                   elementary_rotation(Axis::x, a.roll_rad).transpose() * C;
  a.yaw_rad = std::atan2(R_z(0, 1), R_z(0, 0));
  return a;
}

AerodynamicAngles aerodynamic_from_C_BA(const Mat3& C) {
  AerodynamicAngles a;  // inverse of Eq. III-9: C = R_y(alpha) R_z(-beta) R_x(bank)
  a.sideslip_rad = std::atan2(C(1, 0), std::hypot(C(0, 0), C(2, 0)));
  a.attack_rad = std::atan2(C(2, 0), C(0, 0));
  const Mat3 R_x = elementary_rotation(Axis::z, -a.sideslip_rad).transpose() *
                   elementary_rotation(Axis::y, a.attack_rad).transpose() * C;
  a.bank_rad = std::atan2(R_x(1, 2), R_x(1, 1));
  return a;
}

AerodynamicAngles aerodynamic_from_attitude(const Mat3& C_BG, double azimuth_A_rad,
                                            double flight_path_angle_A_rad) {
  // Eq. VII-8: [AB] = [GB][GA]^T, then the angles of Eq. III-9
  return aerodynamic_from_C_BA(C_BG * make_C_AG(azimuth_A_rad, flight_path_angle_A_rad).transpose());
}

AerodynamicAngles attack_and_sideslip(const Vec3& v_rel_B) {
  AerodynamicAngles a;  // Eq. VII-8, first two lines
  a.attack_rad = std::atan2(v_rel_B.z(), v_rel_B.x());
  a.sideslip_rad = std::atan2(v_rel_B.y(), std::hypot(v_rel_B.x(), v_rel_B.z()));
  return a;
}

}  // namespace openpost::math
