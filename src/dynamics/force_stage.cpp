#include "force_stage.hpp"

#include <limits>
#include <variant>

#include "openpost/core/constants.hpp"
#include "openpost/guidance/acceleration_steering.hpp"
#include "attitude.hpp"
#include "trim_stage.hpp"
#include "variable_groups.hpp"

namespace openpost::dynamics {
namespace {

using namespace variable_groups;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::array kResiduals{variable_id("GAERR1"), variable_id("GAERR2"), variable_id("GAERR3")};
constexpr VariableId kIterations = variable_id("GAITN");

// What generalized acceleration steering sets instead of the laws.
struct Trial {
  SolvedAngles angles;
  std::optional<double> throttle;
};

Forces forces_at(const FlightModel& model, std::span<const double> x, const ForceConditions& c, const Trial& trial,
                 VariableValues& values) {
  Forces f;
  // Attitude from the phase's steering (Eqs. V-40 to V-65, docs/steering.md).
  const Attitude attitude = evaluate_attitude(model, x, c.C_GI, c.v_air_G, values, trial.angles);
  f.C_BI = attitude.C_BI;

  // Static trim (Eqs. VI-18 to VI-26): the trimming engines' gimbal angles, or the flap deflections
  // the aerodynamic tables below read; the thrust moments at the solved throttle when it is one.
  const vehicle::GimbalTrim gimbal = evaluate_trim(model, values, trial.throttle);

  // Aerodynamic forces (Eqs. V-14 to V-21).
  f.aero = vehicle::aerodynamic_forces(model.aerodynamics, values, c.dynamic_pressure_Pa, attitude.attack);
  values[kCd] = f.aero.coefficients.cd;
  values[kCl] = f.aero.coefficients.cl;
  values[kCy] = f.aero.coefficients.cy;
  values[kCa] = f.aero.coefficients.ca;
  values[kCn] = f.aero.coefficients.cn;
  values[kDrag] = f.aero.drag_N;
  values[kLift] = f.aero.lift_N;
  values[kSide] = f.aero.side_N;
  set_components(values, kAeroForceB, f.aero.force_B_N);

  // Propulsion (Eqs. V-6 to V-13), at the solved throttle when it is a control.
  const double p = c.air.pressure_Pa, T = c.air.temperature_K;
  if (model.propulsion.thrusting())
    f.thrust = trial.throttle ? vehicle::evaluate_propulsion_at(model.propulsion, *trial.throttle, values, p, T, gimbal)
                              : vehicle::evaluate_propulsion(model.propulsion, values, p, T, gimbal);
  const vehicle::PropulsionOutput& thrust = f.thrust;
  values[kThrottle] = thrust.throttle;
  values[kThrust] = thrust.thrust_N;
  values[kVacuumThrust] = thrust.vacuum_thrust_N;
  set_components(values, kThrustForceB, thrust.force_B_N);
  values[kWeightRate] = -thrust.weight_flow_N_s;
  const double per_flow = thrust.weight_flow_N_s > 0.0 ? 1.0 / thrust.weight_flow_N_s : kNaN;
  values[kDeliveredIsp] = thrust.thrust_N * per_flow;
  values[kVacuumIsp] = thrust.vacuum_thrust_N * per_flow;

  // The sensed acceleration, Eq. V-22. A massless vehicle (no WGTSG) can only coast: the flight
  // refuses one with aerodynamics or engines.
  const Vec3 sensed_B = c.mass_kg > 0.0 ? Vec3((f.aero.force_B_N + thrust.force_B_N) * (1.0 / c.mass_kg)) : Vec3::Zero();
  f.sensed_I = f.C_BI.transpose() * sensed_B;  // Eq. VII-7: [IB]^-1 (A_TB + A_AB)
  set_components(values, kSensedB, sensed_B);
  set_components(values, kSensed, f.sensed_I);
  values[kSensedMagnitude] = f.sensed_I.norm();
  return f;
}

Trial trial_of(const guidance::AccelerationSteering& steering, const guidance::Controls& u) {
  Trial trial;
  for (std::size_t j = 0; j < steering.count; ++j) {
    const guidance::SteeringControl& control = steering.controls[j];
    if (control.kind == guidance::ControlKind::throttle)
      trial.throttle = u[j];
    else
      trial.angles[control.channel] = u[j];
  }
  return trial;
}

// The force part as generalized acceleration steering varies it. The solver's last evaluation is
// at its solution (it returns right after it), so `last()` is the solution's forces.
class SteeredForces final : public guidance::ControlledForces {
 public:
  SteeredForces(const FlightModel& model, std::span<const double> x, const ForceConditions& conditions)
      : model_(model), x_(x), conditions_(conditions) {}

  void evaluate(const guidance::Controls& controls, VariableValues& values) const override {
    last_ = forces_at(model_, x_, conditions_, trial_of(model_.acceleration_steering, controls), values);
  }
  [[nodiscard]] const Forces& last() const { return last_; }

 private:
  const FlightModel& model_;
  std::span<const double> x_;
  const ForceConditions& conditions_;
  mutable Forces last_;
};

// Where the iteration starts: each control's own law (its channel's, or ETA / ETAT), so the
// derivative depends on (t, x) only.
guidance::Controls nominal_controls(const FlightModel& model, const VariableValues& values) {
  const guidance::AccelerationSteering& steering = model.acceleration_steering;
  const auto& angular = std::get<guidance::AngularSteering>(model.steering);
  guidance::Controls u{};
  for (std::size_t j = 0; j < steering.count; ++j) {
    const guidance::SteeringControl& control = steering.controls[j];
    u[j] = control.kind == guidance::ControlKind::throttle
               ? vehicle::throttle_setting(model.propulsion, values)
               : guidance::commanded_angle(angular.channels[control.channel], values);
  }
  return u;
}

}  // namespace

Forces evaluate_forces(const FlightModel& model, std::span<const double> x, const ForceConditions& conditions,
                       VariableValues& values) {
  const guidance::AccelerationSteering& steering = model.acceleration_steering;
  for (VariableId v : kResiduals) values[v] = 0.0;
  values[kIterations] = 0.0;
  if (steering.count == 0) return forces_at(model, x, conditions, {}, values);
  const SteeredForces forces(model, x, conditions);
  const guidance::AccelerationSolution solution =
      guidance::solve_acceleration_steering(steering, nominal_controls(model, values), forces, values);
  for (std::size_t i = 0; i < steering.count; ++i)
    values[kResiduals[i]] = solution.residuals[i] / steering.equations[i].tolerance;
  values[kIterations] = static_cast<double>(solution.iterations);
  return forces.last();
}

}  // namespace openpost::dynamics
