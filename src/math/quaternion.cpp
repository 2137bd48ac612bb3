#include "openpost/math/quaternion.hpp"

#include "openpost/math/frames.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace openpost::math {

Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.e0 * b.e0 - a.e1 * b.e1 - a.e2 * b.e2 - a.e3 * b.e3,
          a.e0 * b.e1 + a.e1 * b.e0 + a.e2 * b.e3 - a.e3 * b.e2,
          a.e0 * b.e2 - a.e1 * b.e3 + a.e2 * b.e0 + a.e3 * b.e1,
          a.e0 * b.e3 + a.e1 * b.e2 - a.e2 * b.e1 + a.e3 * b.e0};
}

Quaternion axis_quaternion(Axis axis, double angle_rad) {
  const double c = std::cos(0.5 * angle_rad), s = std::sin(0.5 * angle_rad);
  switch (axis) {
    case Axis::x: return {c, s, 0.0, 0.0};
    case Axis::y: return {c, 0.0, s, 0.0};
    case Axis::z: return {c, 0.0, 0.0, s};
  }
  return {};
}

double norm(const Quaternion& q) {
  return std::sqrt(q.e0 * q.e0 + q.e1 * q.e1 + q.e2 * q.e2 + q.e3 * q.e3);
}

Quaternion normalized(const Quaternion& q) {
  const double n = norm(q);
  return {q.e0 / n, q.e1 / n, q.e2 / n, q.e3 / n};
}

Mat3 make_C_BL(const Quaternion& q_in) {
  const Quaternion q = normalized(q_in);
  const double e0 = q.e0, e1 = q.e1, e2 = q.e2, e3 = q.e3;
  Mat3 C;  // Eq. III-4
  C << e0 * e0 + e1 * e1 - e2 * e2 - e3 * e3, 2.0 * (e1 * e2 + e0 * e3), 2.0 * (e1 * e3 - e0 * e2),
       2.0 * (e1 * e2 - e0 * e3), e0 * e0 - e1 * e1 + e2 * e2 - e3 * e3, 2.0 * (e2 * e3 + e0 * e1),
       2.0 * (e1 * e3 + e0 * e2), 2.0 * (e2 * e3 - e0 * e1), e0 * e0 - e1 * e1 - e2 * e2 + e3 * e3;
  return C;
}

Quaternion quaternion_rate(const Quaternion& q, const Vec3& omega_B_rad_s) {
  const double wx = omega_B_rad_s.x(), wy = omega_B_rad_s.y(), wz = omega_B_rad_s.z();
  // Eq. III-3: e_dot = 0.5 * [[0,-wx,-wy,-wz],[wx,0,wz,-wy],[wy,-wz,0,wx],[wz,wy,-wx,0]] * e
  return {0.5 * (-wx * q.e1 - wy * q.e2 - wz * q.e3),
          0.5 * (wx * q.e0 + wz * q.e2 - wy * q.e3),
          0.5 * (wy * q.e0 - wz * q.e1 + wx * q.e3),
          0.5 * (wz * q.e0 + wy * q.e1 - wx * q.e2)};
}

Quaternion quaternion_from_inertial_euler(const InertialEulerAngles& angles) {
  // Eqs. V-42 and V-43
  return axis_quaternion(Axis::x, angles.roll_rad) * axis_quaternion(Axis::z, angles.yaw_rad) *
         axis_quaternion(Axis::y, angles.pitch_rad);
}

Quaternion quaternion_from_C_BL(const Mat3& C) {
  // Shepperd (1978): take the largest of 4 e0^2, 4 e1^2, 4 e2^2, 4 e3^2 from the trace and the
  // diagonal, then the others from the off-diagonal sums and differences of Eq. III-4.
  const double trace = C.trace();
  const std::array<double, 4> four_e_sq = {1.0 + trace, 1.0 + 2.0 * C(0, 0) - trace,
                                           1.0 + 2.0 * C(1, 1) - trace, 1.0 + 2.0 * C(2, 2) - trace};
  const auto largest = static_cast<int>(std::max_element(four_e_sq.begin(), four_e_sq.end()) -
                                        four_e_sq.begin());
  const double k = 0.5 * std::sqrt(four_e_sq[static_cast<std::size_t>(largest)]);
  const double f = 0.25 / k;
  Quaternion q;
  switch (largest) {
    case 0:
      q = {k, (C(1, 2) - C(2, 1)) * f, (C(2, 0) - C(0, 2)) * f, (C(0, 1) - C(1, 0)) * f};
      break;
    case 1:
      q = {(C(1, 2) - C(2, 1)) * f, k, (C(0, 1) + C(1, 0)) * f, (C(2, 0) + C(0, 2)) * f};
      break;
    case 2:
      q = {(C(2, 0) - C(0, 2)) * f, (C(0, 1) + C(1, 0)) * f, k, (C(1, 2) + C(2, 1)) * f};
      break;
    default:
      q = {(C(0, 1) - C(1, 0)) * f, (C(2, 0) + C(0, 2)) * f, (C(1, 2) + C(2, 1)) * f, k};
      break;
  }
  if (q.e0 < 0.0) q = {-q.e0, -q.e1, -q.e2, -q.e3};
  return q;
}

Quaternion quaternion_from_aerodynamic(const AerodynamicAngles& aero, double azimuth_A_rad,
                                       double flight_path_angle_A_rad, const Mat3& C_GI,
                                       const Mat3& C_LI) {
  // Eq. V-44, composed as matrices: [LB] = [AB][GA][IG][IL]^T
  const Mat3 C_BL = make_C_BA(aero) * make_C_AG(azimuth_A_rad, flight_path_angle_A_rad) * C_GI *
                    C_LI.transpose();
  return quaternion_from_C_BL(C_BL);
}

}  // namespace openpost::math
