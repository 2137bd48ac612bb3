#include "openpost/auxiliary/sun.hpp"

#include <cmath>

#include "openpost/math/frames.hpp"

namespace openpost::auxiliary {

SunGeometry make_sun_geometry(const SunSettings& settings) {
  // x_I is Greenwich at t = 0, whose right ascension in M is GHA: C_MI x_I = (cos GHA, sin GHA, 0),
  // the passive rotation by -GHA about z ([IV], Eq. III-12, with theta = -GHA; constant, since the
  // inputs hold at t = 0 and the inertial frame does not turn).
  const Mat3 C_MI = math::make_C_MI(-settings.greenwich_hour_angle_rad);
  // Eq. VII-33 with the almanac's westward hour angles: alpha = GHA - GHAS.
  const double alpha = settings.greenwich_hour_angle_rad - settings.sun_greenwich_hour_angle_rad;
  const double delta = settings.sun_declination_rad;
  const Vec3 u_sun_M(std::cos(delta) * std::cos(alpha), std::cos(delta) * std::sin(alpha),
                     std::sin(delta));
  return SunGeometry{.C_MI = C_MI, .u_sun_M = u_sun_M, .u_sun_I = C_MI.transpose() * u_sun_M,
                     .greenwich_ra_rad = settings.greenwich_hour_angle_rad};
}

SunAngles sun_angles(const SunGeometry& sun, const Mat3& C_BI) {
  const Vec3 u_B = C_BI * sun.u_sun_I;  // Eq. VII-35
  // Eq. VII-34; cos^-1(x_B . u) as atan2(|x_B x u|, x_B . u), accurate near 0 and pi.
  const double off_axis = std::sqrt(u_B.y() * u_B.y() + u_B.z() * u_B.z());  // |x_B x u|
  return SunAngles{.cone_rad = std::atan2(off_axis, u_B.x()),
                   .clock_rad = std::atan2(u_B.y(), u_B.z())};
}

Shadow shadow(const SunGeometry& sun, const Vec3& r_I, double shadow_radius_m) {
  const Vec3& u = sun.u_sun_I;
  const double r_u = r_I.dot(u);
  const double A = (r_I - r_u * u).norm();  // distance from the shadow axis
  // Eq. VII-36, read so that S changes sign only on the night side's cylinder: A - R behind the
  // planet (r . u < 0), A + R (> 0) on the day side.
  const double S = r_u < 0.0 ? A - shadow_radius_m : A + shadow_radius_m;
  return Shadow{.perpendicular_m = A, .function_m = S};
}

}  // namespace openpost::auxiliary
