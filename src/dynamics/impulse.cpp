#include "openpost/dynamics/impulse.hpp"

#include <cmath>
#include <vector>

#include "openpost/core/constants.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/vehicle/propulsion.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {
namespace {

using namespace variable_groups;

// The body axes at (t, x), as the derivative's force part puts them (generalized acceleration
// steering solved: its last evaluation is at the solution): the derivative's [IB].
Mat3 body_axes_at(const FlightModel& model, double t, std::span<const double> x, VariableValues& values) {
  std::vector<double> dxdt(x.size());
  evaluate_derivative(model, t, x, dxdt, values);
  return body_axes_C_BI(values);
}

// The speed the velocity losses are taken along.
double loss_speed(const FlightModel& model, const VariableValues& values, const Vec3& v_I) {
  if (model.velocity_loss_frame == VelocityLossFrame::inertial) return v_I.norm();
  return (v_I - (components(values, kVelocity) - components(values, kAirVelocity))).norm();
}

}  // namespace

ImpulseResult apply_impulse(const FlightModel& model, double t, std::span<double> x, const ImpulseSpec& spec) {
  const double weight_N = x[kMassIndex] * kStandardGravity_m_s2;
  const double exhaust_speed = kStandardGravity_m_s2 * spec.isp_s;
  ImpulseResult result;
  if (spec.delta_v_m_s) {
    result.delta_v_m_s = *spec.delta_v_m_s;
    result.propellant_N = weight_N * -std::expm1(-result.delta_v_m_s / exhaust_speed);  // Eq. VI-16
  } else {
    result.propellant_N = spec.propellant_N.value_or(0.0);
    result.delta_v_m_s = -exhaust_speed * std::log1p(-result.propellant_N / weight_N);  // Eq. VI-15
  }
  VariableValues values;
  const Mat3 C_BI = body_axes_at(model, t, x, values);
  const Vec3 v_before = velocity_I(x);
  const Vec3 direction_I =
      C_BI.transpose() * vehicle::thrust_direction_B(spec.incidence_pitch_rad, spec.incidence_yaw_rad);
  const Vec3 v_after = v_before + result.delta_v_m_s * direction_I;  // Eq. VI-17
  set_vector(x, kVelocityIndex, v_after);
  x[kMassIndex] -= result.propellant_N / kStandardGravity_m_s2;
  x[kPropellantConsumedIndex] += result.propellant_N;
  const double speed_change = loss_speed(model, values, v_after) - loss_speed(model, values, v_before);
  x[kVelocityLossIndex] += result.delta_v_m_s;                      // VIDEAL
  x[kVelocityLossIndex + 1] += result.delta_v_m_s - speed_change;   // TVLR
  return result;
}

}  // namespace openpost::dynamics
