#include "attitude.hpp"

#include <cmath>
#include <variant>

#include "openpost/dynamics/state_layout.hpp"
#include "openpost/guidance/steering.hpp"
#include "openpost/math/angle_extraction.hpp"
#include "openpost/math/quaternion.hpp"
#include "openpost/vehicle/aerodynamics.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {
namespace {

using namespace variable_groups;

constexpr Triple kInertialEuler{variable_id("ROLI"), variable_id("YAWI"), variable_id("PITI")};
constexpr Triple kRelativeEuler{variable_id("YAWR"), variable_id("PITR"), variable_id("ROLR")};
constexpr Triple kAerodynamicAngles{variable_id("ALPHA"), variable_id("BETA"), variable_id("BNKANG")};
constexpr Triple kBodyRates{variable_id("ROLBD"), variable_id("PITBD"), variable_id("YAWBD")};

math::Quaternion quaternion_of(std::span<const double> x) {
  return {x[kQuaternionIndex], x[kQuaternionIndex + 1], x[kQuaternionIndex + 2], x[kQuaternionIndex + 3]};
}

void set_angles(VariableValues& values, const Triple& ids, const std::array<double, 3>& angles) {
  set_components(values, ids, Vec3(angles[0], angles[1], angles[2]));
}

}  // namespace

Mat3 velocity_frame_C_AG(const Vec3& v_G) {
  const double horizontal = std::hypot(v_G.x(), v_G.y());
  const double speed = std::hypot(horizontal, v_G.z());
  const double cos_az = horizontal > 0.0 ? v_G.x() / horizontal : 1.0;
  const double sin_az = horizontal > 0.0 ? v_G.y() / horizontal : 0.0;
  const double cos_gamma = speed > 0.0 ? horizontal / speed : 1.0;
  const double sin_gamma = speed > 0.0 ? -v_G.z() / speed : 0.0;
  Mat3 C;
  C << cos_gamma * cos_az, cos_gamma * sin_az, -sin_gamma,
       -sin_az, cos_az, 0.0,
       sin_gamma * cos_az, sin_gamma * sin_az, cos_gamma;
  return C;
}

Mat3 evaluate_attitude(const FlightModel& model, std::span<const double> x, const Mat3& C_GI, const Vec3& v_air_G,
                       VariableValues& values, std::span<double> dxdt) {
  const guidance::ReferenceFrames frames{.C_LI = model.C_LI, .C_GI = C_GI, .C_AG = velocity_frame_C_AG(v_air_G)};
  Mat3 C_BI;
  std::optional<guidance::AngleSet> steered_set;  // its angles are written as commanded
  Vec3 body_rates = Vec3::Zero();
  if (const auto* angular = std::get_if<guidance::AngularSteering>(&model.steering)) {
    const std::array<double, 3> angles = guidance::commanded_angles(*angular, values);
    C_BI = guidance::attitude_C_BI(angular->set, angles, frames);
    steered_set = angular->set;
    const Triple& ids = angular->set == guidance::AngleSet::aerodynamic  ? kAerodynamicAngles
                        : angular->set == guidance::AngleSet::inertial_euler ? kInertialEuler
                                                                            : kRelativeEuler;
    set_angles(values, ids, angles);
  } else {
    // Rate steering: [LB] from the integrated quaternion (Eq. III-4, normalised on use) and its
    // rate from the commanded body rates (Eqs. V-40, V-41).
    const auto& rates = std::get<guidance::RateSteering>(model.steering);
    const math::Quaternion q = quaternion_of(x);
    body_rates = guidance::commanded_body_rates(rates, values);
    C_BI = math::make_C_BL(q) * model.C_LI;
    const math::Quaternion q_dot = math::quaternion_rate(q, body_rates);
    dxdt[kQuaternionIndex] = q_dot.e0;
    dxdt[kQuaternionIndex + 1] = q_dot.e1;
    dxdt[kQuaternionIndex + 2] = q_dot.e2;
    dxdt[kQuaternionIndex + 3] = q_dot.e3;
  }
  set_components(values, kBodyRates, body_rates);
  // The angle sets not steered, from the actual body axes: the aerodynamic angles from [AB] =
  // [IB][IA]^T, whose first column is the relative wind in body axes (Eqs. V-19, VII-8); the
  // Euler angles by Eqs. VII-9 and VII-10.
  if (steered_set != guidance::AngleSet::aerodynamic) {
    const math::AerodynamicAngles aero = math::aerodynamic_from_C_BA(C_BI * (frames.C_AG * C_GI).transpose());
    set_angles(values, kAerodynamicAngles, {aero.attack_rad, aero.sideslip_rad, aero.bank_rad});
  }
  if (steered_set != guidance::AngleSet::inertial_euler) {
    const math::InertialEulerAngles e = math::inertial_euler_from_C_BL(C_BI * model.C_LI.transpose());
    set_angles(values, kInertialEuler, {e.roll_rad, e.yaw_rad, e.pitch_rad});
  }
  if (steered_set != guidance::AngleSet::relative_euler) {
    const math::RelativeEulerAngles e = math::relative_euler_from_C_BG(C_BI * C_GI.transpose());
    set_angles(values, kRelativeEuler, {e.yaw_rad, e.pitch_rad, e.roll_rad});
  }
  values[kTotalAlpha] = vehicle::total_angle_of_attack_rad(values[kAlpha], values[kBeta]);  // Eq. V-20
  return C_BI;
}

}  // namespace openpost::dynamics
