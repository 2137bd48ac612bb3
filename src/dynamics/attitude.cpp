#include "attitude.hpp"

#include <cmath>
#include <variant>

#include "openpost/dynamics/state_layout.hpp"
#include "openpost/guidance/rate_kinematics.hpp"
#include "openpost/guidance/steering.hpp"
#include "openpost/math/angle_extraction.hpp"
#include "openpost/math/quaternion.hpp"
#include "openpost/vehicle/aerodynamics.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {
namespace {

using namespace variable_groups;


math::Quaternion quaternion_of(std::span<const double> x) {
  return {x[kQuaternionIndex], x[kQuaternionIndex + 1], x[kQuaternionIndex + 2], x[kQuaternionIndex + 3]};
}

void set_angles(VariableValues& values, const Triple& ids, const std::array<double, 3>& angles) {
  set_components(values, ids, Vec3(angles[0], angles[1], angles[2]));
}

}  // namespace

Mat3 velocity_frame_C_AG(const Vec3& v_G) {
  // sqrt of the sums of squares, not std::hypot, which costs more than the rest of the matrix: no
  // overflow is possible at flight speeds.
  const double horizontal = std::sqrt(v_G.x() * v_G.x() + v_G.y() * v_G.y());
  const double speed = std::sqrt(horizontal * horizontal + v_G.z() * v_G.z());
  const double per_horizontal = 1.0 / horizontal, per_speed = 1.0 / speed;
  const double cos_az = horizontal > 0.0 ? v_G.x() * per_horizontal : 1.0;
  const double sin_az = horizontal > 0.0 ? v_G.y() * per_horizontal : 0.0;
  const double cos_gamma = speed > 0.0 ? horizontal * per_speed : 1.0;
  const double sin_gamma = speed > 0.0 ? -v_G.z() * per_speed : 0.0;
  Mat3 C;
  C << cos_gamma * cos_az, cos_gamma * sin_az, -sin_gamma,
       -sin_az, cos_az, 0.0,
       sin_gamma * cos_az, sin_gamma * sin_az, cos_gamma;
  return C;
}

Attitude evaluate_attitude(const FlightModel& model, std::span<const double> x, const Mat3& C_GI, const Vec3& v_air_G,
                           VariableValues& values, const SolvedAngles& solved) {
  const std::optional<guidance::AngleSet> steered_set = steered_angle_set(model);
  // [GA] only where it is read: aerodynamic steering and the aerodynamic angles' outputs; that of
  // the inertial velocity for the inertial aerodynamic angles.
  const bool needs_C_AG = steered_set == guidance::AngleSet::aerodynamic || model.derivative_needs_aerodynamic_angles;
  const bool needs_C_AG_inertial = steered_set == guidance::AngleSet::inertial_aerodynamic;
  const guidance::ReferenceFrames frames{
      .C_LI = model.C_LI, .C_GI = C_GI, .C_AG = needs_C_AG ? velocity_frame_C_AG(v_air_G) : Mat3::Identity(),
      .C_AG_inertial = needs_C_AG_inertial ? velocity_frame_C_AG(C_GI * components(values, kVelocity))
                                           : Mat3::Identity()};
  Attitude a;
  if (const auto* angular = std::get_if<guidance::AngularSteering>(&model.steering)) {
    std::array<double, 3> angles = guidance::commanded_angles(*angular, values);
    for (std::size_t k = 0; k < 3; ++k) angles[k] = solved[k].value_or(angles[k]);
    a.C_BI = guidance::attitude_C_BI(*angular, angles, frames);
    set_angles(values, guidance::angle_variables(angular->set), angles);
  } else {
    // Rate steering: [LB] from the integrated quaternion (Eq. III-4, normalised on use); its rate
    // comes after the forces (evaluate_body_rates).
    a.C_BI = math::make_C_BL(quaternion_of(x)) * model.C_LI;
  }
  set_body_axes(values, a.C_BI);
  // The angle of attack's cosine and sine: as commanded, else from the relative wind in body
  // axes, the first column of [AB] = [IB][IA]^T (Eqs. V-19, VII-8), as in its extraction. That
  // column is along v_air (its magnitude cancels below), or North at rest, as [GA] takes it.
  if (steered_set == guidance::AngleSet::aerodynamic) {
    a.attack = math::cos_sin(values[kAlpha]);
  } else {
    const Vec3 wind_G = v_air_G == Vec3::Zero() ? Vec3::UnitX() : v_air_G;
    const Vec3 wind_B = a.C_BI * (C_GI.transpose() * wind_G);
    const double n = std::sqrt(wind_B.x() * wind_B.x() + wind_B.z() * wind_B.z());
    if (n > 0.0) {
      const double per_n = 1.0 / n;
      a.attack = {.cos = wind_B.x() * per_n, .sin = wind_B.z() * per_n};
    }
  }
  evaluate_unsteered_attitude(model, a.C_BI, C_GI, frames.C_AG,
                              AttitudeOutputs{.aerodynamic = model.derivative_needs_aerodynamic_angles,
                                              .euler = model.derivative_needs_euler_angles},
                              values);
  return a;
}

std::optional<guidance::AngleSet> steered_angle_set(const FlightModel& model) {
  if (const auto* angular = std::get_if<guidance::AngularSteering>(&model.steering)) return angular->set;
  return std::nullopt;
}

void evaluate_unsteered_attitude(const FlightModel& model, const Mat3& C_BI, const Mat3& C_GI, const Mat3& C_AG,
                                 AttitudeOutputs outputs, VariableValues& values) {
  const std::optional<guidance::AngleSet> steered_set = steered_angle_set(model);
  if (outputs.aerodynamic) {
    // [AB] = [IB][IA]^T, whose first column is the relative wind in body axes (Eqs. V-19, VII-8).
    const Mat3 C_BA = C_BI * (C_AG * C_GI).transpose();
    if (steered_set != guidance::AngleSet::aerodynamic) {
      const math::AerodynamicAngles aero = math::aerodynamic_from_C_BA(C_BA);
      set_angles(values, kAerodynamicAngles, {aero.attack_rad, aero.sideslip_rad, aero.bank_rad});
    }
    values[kTotalAlpha] = vehicle::total_angle_of_attack_rad(C_BA.col(0));  // Eq. V-20
    // The same angles about the inertial velocity (Fig. III-8): [GA] of V_I in G.
    if (steered_set != guidance::AngleSet::inertial_aerodynamic) {
      const Mat3 C_AG_inertial = velocity_frame_C_AG(C_GI * components(values, kVelocity));
      const math::AerodynamicAngles aero = math::aerodynamic_from_C_BA(C_BI * (C_AG_inertial * C_GI).transpose());
      set_angles(values, kInertialAerodynamicAngles, {aero.attack_rad, aero.sideslip_rad, aero.bank_rad});
    }
  }
  if (!outputs.euler) return;
  if (steered_set != guidance::AngleSet::inertial_euler) {
    const math::InertialEulerAngles e = math::inertial_euler_from_C_BL(C_BI * model.C_LI.transpose());
    set_angles(values, kInertialEuler, {e.roll_rad, e.yaw_rad, e.pitch_rad});
  }
  if (steered_set != guidance::AngleSet::relative_euler) {
    const math::RelativeEulerAngles e = math::relative_euler_from_C_BG(C_BI * C_GI.transpose());
    set_angles(values, kRelativeEuler, {e.yaw_rad, e.pitch_rad, e.roll_rad});
  }
}

void evaluate_body_rates(const FlightModel& model, std::span<const double> x, const BodyRateConditions& c,
                         VariableValues& values, std::span<double> dxdt) {
  const auto* rates = std::get_if<guidance::RateSteering>(&model.steering);
  if (!rates) {
    set_components(values, kBodyRates, Vec3::Zero());
    return;
  }
  const Vec3 given_body = guidance::commanded_body_rates(*rates, values);
  const Vec3 given_angles = guidance::commanded_angle_rates(*rates, values);
  Vec3 body_rates = given_body;  // option 1, Eq. V-45
  const Vec3 geographic_rate_G = guidance::geographic_frame_rate_G(c.r_I, c.v_I, c.C_GI);
  if (rates->option == 9) {  // relative Euler angle rates (Eqs. V-54, V-55)
    const Vec3 reference_B = c.C_BI * c.C_GI.transpose() * geographic_rate_G;
    const math::RelativeEulerAngles angles{.yaw_rad = values[kRelativeEuler[0]], .pitch_rad = values[kRelativeEuler[1]],
                                           .roll_rad = values[kRelativeEuler[2]]};
    body_rates = guidance::option_body_rates(9, given_body, given_angles,
                                             guidance::relative_rate_kinematics(angles, reference_B));
  } else if (rates->option != 1) {
    // Aerodynamic angle rates (Eqs. V-46 to V-53): the velocity system A turns with the
    // atmosphere-relative velocity, whose rate in G's axes is [IG](a_I - omega x v_I) - omega_G x
    // v_G (Eqs. V-56 to V-61; the wind's own rate of change is left out).
    const Vec3 v_air_dot_G = c.C_GI * (c.a_I - c.planet_rate_I.cross(c.v_I)) - geographic_rate_G.cross(c.v_air_G);
    const Mat3 C_AG = velocity_frame_C_AG(c.v_air_G);
    const Vec3 velocity_frame_rate_A = C_AG * geographic_rate_G + guidance::velocity_frame_rate_A(c.v_air_G, v_air_dot_G);
    const Vec3 reference_B = c.C_BI * (C_AG * c.C_GI).transpose() * velocity_frame_rate_A;
    const math::AerodynamicAngles angles{.bank_rad = values[kBank], .sideslip_rad = values[kBeta],
                                         .attack_rad = values[kAlpha]};
    body_rates = guidance::option_body_rates(rates->option, given_body, given_angles,
                                             guidance::aerodynamic_rate_kinematics(angles, reference_B));
  }
  set_components(values, kBodyRates, body_rates);
  const math::Quaternion q_dot = math::quaternion_rate(quaternion_of(x), body_rates);  // Eqs. V-40, V-41
  dxdt[kQuaternionIndex] = q_dot.e0;
  dxdt[kQuaternionIndex + 1] = q_dot.e1;
  dxdt[kQuaternionIndex + 2] = q_dot.e2;
  dxdt[kQuaternionIndex + 3] = q_dot.e3;
}

}  // namespace openpost::dynamics
