#include "steering_start.hpp"

#include <array>
#include <cmath>
#include <utility>
#include <variant>
#include <vector>

#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/guidance/steering.hpp"
#include "openpost/math/frames.hpp"
#include "openpost/math/quaternion.hpp"
#include "openpost/planet/geodetic.hpp"
#include "openpost/sim/steering_messages.hpp"

namespace openpost::sim {
namespace {

using guidance::ChannelLaw;
using messages::number_text;

// The constant term of a law that has one (c0 of Eq. V-62, c1 of Eq. V-65).
double* constant_of(ChannelLaw& law) {
  if (auto* p = std::get_if<guidance::PolynomialLaw>(&law)) return &p->coefficients[0];
  if (auto* f = std::get_if<guidance::FeedbackLaw>(&law)) return &f->nominal_rad;
  return nullptr;
}

// Every variable at the phase's start with its models: what the laws' arguments are there. The
// laws read only variables computed before the attitude (the deck checks that), so the attitude
// is held at the angles of the event meanwhile: a carried constant is not known yet, and no
// table is asked at an attitude that is never flown.
VariableValues values_at_start(dynamics::FlightModel& model, const VariableValues* previous, double t,
                               std::span<const double> x) {
  VariableValues at_start;
  std::vector<double> dxdt(x.size(), 0.0);
  auto* angular = std::get_if<guidance::AngularSteering>(&model.steering);
  if (!angular || !previous) {
    dynamics::evaluate_all(model, t, x, dxdt, at_start);
    return at_start;
  }
  guidance::AngularSteering held{.set = angular->set, .channels = {}, .constant_angles = {}};
  const std::array<VariableId, 3> angles = guidance::angle_variables(angular->set);
  for (std::size_t k = 0; k < 3; ++k)
    held.channels[k] = guidance::PolynomialLaw{.argument = variable_id("TDURP"),
                                               .coefficients = {(*previous)[angles[k]], 0.0, 0.0, 0.0}};
  guidance::Steering laws = std::exchange(model.steering, guidance::Steering{std::move(held)});
  try {
    dynamics::evaluate_all(model, t, x, dxdt, at_start);
  } catch (...) {
    model.steering = std::move(laws);
    throw;
  }
  model.steering = std::move(laws);
  return at_start;
}

}  // namespace

Mat3 launch_frame(const LaunchFrameSettings& launch, const planet::Spheroid& spheroid, const Vec3& initial_position_E_m) {
  const planet::GeodeticPosition site = planet::geodetic_from_r_E(spheroid, initial_position_E_m);
  // The site's own latitude of the kind asked: geodetic (x_L along the normal, the local vertical)
  // or geocentric (x_L along the radius vector), p. III-3.
  const Vec3& r = initial_position_E_m;
  const double site_lat_rad = launch.latitude_kind == LaunchLatitude::geocentric
                                  ? std::atan2(r.z(), std::sqrt(r.x() * r.x() + r.y() * r.y()))
                                  : site.lat_rad;
  return math::make_C_LI(launch.latitude_rad.value_or(site_lat_rad), launch.longitude_rad.value_or(site.lon_rad),
                         launch.azimuth_rad);
}

std::optional<Diagnostic> start_steering(const SteeringStart& start, dynamics::FlightModel& model,
                                         double event_number, const VariableValues* previous, double t,
                                         std::span<double> x) {
  const VariableValues at_start = values_at_start(model, previous, t, x);
  if (auto* angular = std::get_if<guidance::AngularSteering>(&model.steering)) {
    const std::array<VariableId, 3> angles = guidance::angle_variables(angular->set);
    for (std::size_t k = 0; k < 3; ++k) {
      ChannelLaw& law = angular->channels[k];
      const double carried_angle = previous ? (*previous)[angles[k]] : 0.0;
      if (auto* linear = std::get_if<guidance::PiecewiseLinearLaw>(&law)) {
        linear->start_argument = at_start[linear->argument];
        if (start.carried[k]) linear->start_angle_rad = carried_angle;
        if (linear->start_argument == linear->end_argument)
          return make_diagnostic(messages::steering_event_already_met, number_text(event_number),
                                 linear->start_argument, variable_info(linear->argument).name);
        continue;
      }
      double* constant = constant_of(law);
      if (!start.carried[k] || !constant || !previous) continue;
      // Carried: the constant that makes the angle continue from its value at the event.
      *constant = 0.0;
      *constant = carried_angle - guidance::commanded_angle(law, at_start);
    }
    guidance::remember_constant_angles(*angular);
    return std::nullopt;
  }
  math::Quaternion q;  // rate steering: the initial quaternion (Eqs. V-42 to V-44)
  const std::array<double, 3>& a = start.initial_angles;
  switch (start.quaternion) {
    case QuaternionStart::inertial:
      q = math::quaternion_from_inertial_euler({.roll_rad = a[0], .yaw_rad = a[1], .pitch_rad = a[2]});
      break;
    case QuaternionStart::aerodynamic:
      q = math::quaternion_from_aerodynamic({.bank_rad = a[2], .sideslip_rad = a[1], .attack_rad = a[0]},
                                            at_start[variable_id("AZVELA")], at_start[variable_id("GAMMAA")],
                                            math::make_C_GI(dynamics::position_I(x)), model.C_LI);
      break;
    case QuaternionStart::current:
    case QuaternionStart::none:
      q = previous ? math::quaternion_from_inertial_euler({.roll_rad = (*previous)[variable_id("ROLI")],
                                                           .yaw_rad = (*previous)[variable_id("YAWI")],
                                                           .pitch_rad = (*previous)[variable_id("PITI")]})
                   : math::Quaternion{};
      break;
  }
  x[dynamics::kQuaternionIndex] = q.e0;
  x[dynamics::kQuaternionIndex + 1] = q.e1;
  x[dynamics::kQuaternionIndex + 2] = q.e2;
  x[dynamics::kQuaternionIndex + 3] = q.e3;
  return std::nullopt;
}

}  // namespace openpost::sim
