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

Vec3 commanded_body_rates(const RateSteering& steering, const VariableValues& values) {
  const auto rate = [&](std::size_t axis) {  // Eq. V-45
    const PolynomialLaw& law = steering.body_rates[axis];
    return law.at(values[law.argument]);
  };
  return {rate(0), rate(1), rate(2)};
}

}  // namespace openpost::guidance
