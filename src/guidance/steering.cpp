#include "openpost/guidance/steering.hpp"

#include "openpost/math/frames.hpp"

namespace openpost::guidance {

std::array<double, 3> commanded_angles(const AngularSteering& steering, const VariableValues& values) {
  return {commanded_angle(steering.channels[0], values), commanded_angle(steering.channels[1], values),
          commanded_angle(steering.channels[2], values)};
}

Mat3 attitude_C_BI(AngleSet set, const std::array<double, 3>& angles, const ReferenceFrames& frames) {
  switch (set) {
    case AngleSet::aerodynamic:
      return math::make_C_BA(math::AerodynamicAngles{.bank_rad = angles[2], .sideslip_rad = angles[1],
                                                     .attack_rad = angles[0]}) *
             frames.C_AG * frames.C_GI;
    case AngleSet::inertial_euler:
      return math::make_C_BL(math::InertialEulerAngles{.roll_rad = angles[0], .yaw_rad = angles[1],
                                                       .pitch_rad = angles[2]}) *
             frames.C_LI;
    case AngleSet::relative_euler:
      return math::make_C_BG(math::RelativeEulerAngles{.yaw_rad = angles[0], .pitch_rad = angles[1],
                                                       .roll_rad = angles[2]}) *
             frames.C_GI;
  }
  return Mat3::Identity();
}

namespace {

Vec3 polynomials_at(const std::array<PolynomialLaw, 3>& laws, const VariableValues& values) {  // Eq. V-45
  return {laws[0].at(values[laws[0].argument]), laws[1].at(values[laws[1].argument]),
          laws[2].at(values[laws[2].argument])};
}

}  // namespace

Vec3 commanded_body_rates(const RateSteering& steering, const VariableValues& values) {
  return polynomials_at(steering.body_rates, values);
}

Vec3 commanded_angle_rates(const RateSteering& steering, const VariableValues& values) {
  return polynomials_at(steering.angle_rates, values);
}

}  // namespace openpost::guidance
