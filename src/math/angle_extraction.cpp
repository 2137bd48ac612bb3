#include "openpost/math/angle_extraction.hpp"

#include <cmath>

#include "openpost/math/frames.hpp"

namespace openpost::math {

// Each set is C = R_c(third) R_b(middle) R_a(first). The middle angle comes from the one element
// that holds its sine (as an atan2 against the norm of its column or row, which stays accurate
// near +-90 deg) and the third from its two elements; the first angle is then read from the
// residual rotation R_a(first) = R_b^T R_c^T C. Near the singular attitude the third angle's
// elements vanish and it may take any value, but the residual still makes R_c R_b R_a equal C.
// The residual's rotations are built from the cosines and sines of the two angles found, which
// are ratios of the same elements: no trigonometric function is evaluated for them.

namespace {

// The angle atan2(y, x) with its cosine and sine.
struct Angle {
  double rad;
  CosSin cs;
};

// sqrt of the sum of squares, not std::hypot, which costs as much as the atan2: no overflow is
// possible for direction cosines or flight velocities.
double norm_of(double a, double b) { return std::sqrt(a * a + b * b); }

Angle angle_of(double x, double y) {
  const double n = norm_of(x, y);
  const double rad = std::atan2(y, x);
  if (n > 0.0) return {rad, {.cos = x / n, .sin = y / n}};
  return {rad, {.cos = std::cos(rad), .sin = std::sin(rad)}};  // atan2 of signed zeros: 0 or pi
}

}  // namespace

InertialEulerAngles inertial_euler_from_C_BL(const Mat3& C) {
  InertialEulerAngles a;  // Eq. VII-9: C = R_y(pitch) R_z(yaw) R_x(roll)
  const Angle yaw = angle_of(norm_of(C(0, 0), C(2, 0)), -C(1, 0));
  const Angle pitch = angle_of(C(0, 0), C(2, 0));
  const Mat3 R_x = elementary_rotation(Axis::z, yaw.cs).transpose() *
                   elementary_rotation(Axis::y, pitch.cs).transpose() * C;
  a.yaw_rad = yaw.rad;
  a.pitch_rad = pitch.rad;
  a.roll_rad = std::atan2(R_x(1, 2), R_x(1, 1));
  return a;
}

RelativeEulerAngles relative_euler_from_C_BG(const Mat3& C) {
  RelativeEulerAngles a;  // Eq. VII-10: C = R_x(roll) R_y(pitch) R_z(yaw)
  const Angle pitch = angle_of(norm_of(C(1, 2), C(2, 2)), -C(0, 2));
  const Angle roll = angle_of(C(2, 2), C(1, 2));
  const Mat3 R_z = elementary_rotation(Axis::y, pitch.cs).transpose() *
                   elementary_rotation(Axis::x, roll.cs).transpose() * C;
  a.pitch_rad = pitch.rad;
  a.roll_rad = roll.rad;
  a.yaw_rad = std::atan2(R_z(0, 1), R_z(0, 0));
  return a;
}

AerodynamicAngles aerodynamic_from_C_BA(const Mat3& C) {
  // The inverse of Eq. III-9, C = R_y(alpha) R_z(-beta) R_x(bank): the inertial Euler sequence of
  // Eq. VII-9 with the middle angle negated (atan2 is odd, so the same angles to the bit).
  const InertialEulerAngles e = inertial_euler_from_C_BL(C);
  return {.bank_rad = e.roll_rad, .sideslip_rad = -e.yaw_rad, .attack_rad = e.pitch_rad};
}

AerodynamicAngles aerodynamic_from_attitude(const Mat3& C_BG, double azimuth_A_rad,
                                            double flight_path_angle_A_rad) {
  // Eq. VII-8: [AB] = [GB][GA]^T, then the angles of Eq. III-9
  return aerodynamic_from_C_BA(C_BG * make_C_AG(azimuth_A_rad, flight_path_angle_A_rad).transpose());
}

AerodynamicAngles attack_and_sideslip(const Vec3& v_rel_B) {
  AerodynamicAngles a;  // Eq. VII-8, first two lines
  a.attack_rad = std::atan2(v_rel_B.z(), v_rel_B.x());
  a.sideslip_rad = std::atan2(v_rel_B.y(), norm_of(v_rel_B.x(), v_rel_B.z()));
  return a;
}

}  // namespace openpost::math
