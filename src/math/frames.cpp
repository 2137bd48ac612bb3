#include "openpost/math/frames.hpp"

#include <cmath>

namespace openpost::math {

Mat3 elementary_rotation(Axis axis, double angle_rad) { return elementary_rotation(axis, cos_sin(angle_rad)); }

Mat3 elementary_rotation(Axis axis, CosSin angle) {
  const double s = angle.sin, c = angle.cos;
  Mat3 C;
  switch (axis) {
    case Axis::x: C << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c; break;
    case Axis::y: C << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c; break;
    case Axis::z: C << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0; break;
  }
  return C;
}

Mat3 make_C_LI(double launch_lat_rad, double launch_inertial_lon_rad, double launch_azimuth_rad) {
  const double sp = std::sin(launch_lat_rad), cp = std::cos(launch_lat_rad);
  const double st = std::sin(launch_inertial_lon_rad), ct = std::cos(launch_inertial_lon_rad);
  const double sa = std::sin(launch_azimuth_rad), ca = std::cos(launch_azimuth_rad);
  Mat3 C;  // Eq. III-2
  C << cp * ct, cp * st, sp,
       sp * ct * sa - ca * st, ca * ct + sa * sp * st, -sa * cp,
       -sa * st - ca * sp * ct, sa * ct - ca * sp * st, ca * cp;
  return C;
}

Mat3 make_C_BL(const InertialEulerAngles& angles) {
  return make_C_BL(cos_sin(angles.roll_rad), cos_sin(angles.yaw_rad), cos_sin(angles.pitch_rad));
}

Mat3 make_C_BL(CosSin roll, CosSin yaw, CosSin pitch) {
  const auto [cf, sf] = roll;
  const auto [cy, sy] = yaw;
  const auto [cq, sq] = pitch;
  Mat3 C;  // Eq. III-5
  C << cq * cy, cq * sy * cf + sq * sf, cq * sy * sf - sq * cf,
       -sy, cy * cf, cy * sf,
       sq * cy, sq * sy * cf - cq * sf, sq * sy * sf + cq * cf;
  return C;
}

namespace {
Mat3 C_GI_from(double sp, double cp, double st, double ct) {
  Mat3 C;  // Eq. III-6
  C << -sp * ct, -sp * st, cp,
       -st, ct, 0.0,
       -cp * ct, -cp * st, -sp;
  return C;
}
}  // namespace

Mat3 make_C_GI(double geocentric_lat_rad, double inertial_lon_rad) {
  return C_GI_from(std::sin(geocentric_lat_rad), std::cos(geocentric_lat_rad), std::sin(inertial_lon_rad),
                   std::cos(inertial_lon_rad));
}

Mat3 make_C_GI(const Vec3& r_I) {
  // sqrt of the sum of squares, not std::hypot: no overflow is possible at planetary distances,
  // and hypot's care costs more than the rest of the matrix.
  const double rho = std::sqrt(r_I.x() * r_I.x() + r_I.y() * r_I.y());
  return make_C_GI(r_I, rho, std::sqrt(rho * rho + r_I.z() * r_I.z()));
}

Mat3 make_C_GI(const Vec3& r_I, double equatorial_distance_m, double radius_m) {
  const double rho = equatorial_distance_m;
  if (rho == 0.0) return C_GI_from(r_I.z() < 0.0 ? -1.0 : 1.0, 0.0, 0.0, 1.0);  // over a pole: longitude 0
  const double inv_r = 1.0 / radius_m, inv_rho = 1.0 / rho;
  return C_GI_from(r_I.z() * inv_r, rho * inv_r, r_I.y() * inv_rho, r_I.x() * inv_rho);
}

Mat3 make_C_BG(const RelativeEulerAngles& angles) {
  return make_C_BG(cos_sin(angles.yaw_rad), cos_sin(angles.pitch_rad), cos_sin(angles.roll_rad));
}

Mat3 make_C_BG(CosSin yaw, CosSin pitch, CosSin roll) {
  const auto [cy, sy] = yaw;
  const auto [cq, sq] = pitch;
  const auto [cf, sf] = roll;
  Mat3 C;  // Eq. III-7
  C << cq * cy, cq * sy, -sq,
       sf * sq * cy - cf * sy, sf * sq * sy + cf * cy, sf * cq,
       cf * sq * cy + sf * sy, cf * sq * sy - sf * cy, cf * cq;
  return C;
}

Mat3 make_C_AG(double azimuth_rad, double flight_path_angle_rad) {
  const double sa = std::sin(azimuth_rad), ca = std::cos(azimuth_rad);
  const double sg = std::sin(flight_path_angle_rad), cg = std::cos(flight_path_angle_rad);
  Mat3 C;  // Eq. III-8
  C << cg * ca, cg * sa, -sg,
       -sa, ca, 0.0,
       sg * ca, sg * sa, cg;
  return C;
}

Mat3 make_C_BA(const AerodynamicAngles& angles) {
  return make_C_BA(cos_sin(angles.bank_rad), cos_sin(angles.sideslip_rad), cos_sin(angles.attack_rad));
}

Mat3 make_C_BA(CosSin bank, CosSin sideslip, CosSin attack) {
  const auto [cs, ss] = bank;
  const auto [cb, sb] = sideslip;
  const auto [ca, sa] = attack;
  Mat3 C;  // Eq. III-9
  C << ca * cb, -ca * sb * cs + sa * ss, -ca * sb * ss - sa * cs,
       sb, cb * cs, cb * ss,
       sa * cb, -sa * sb * cs - ca * ss, -sa * sb * ss + ca * cs;
  return C;
}

Mat3 make_C_EI(double planet_rate_rad_s, double time_s) {
  return elementary_rotation(Axis::z, planet_rate_rad_s * time_s);  // Eq. III-10
}

Mat3 make_C_BR() {
  return Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();  // Eq. III-11
}

Mat3 make_C_MI(double theta_rad) {
  return elementary_rotation(Axis::z, theta_rad);  // Eq. III-12
}

}  // namespace openpost::math
