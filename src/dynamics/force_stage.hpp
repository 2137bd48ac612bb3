#pragma once
// The force part of the equations of motion (docs/steering.md): attitude -> static trim ->
// aerodynamic forces -> propulsion -> sensed acceleration (Eq. V-22), everything in the
// derivative that depends on the steering. Under generalized acceleration steering (Eqs. V-66 to
// V-68) it is evaluated again for trial controls until the user's equations hold; the solved
// controls replace their channels' laws (and the throttle's ETA or ETAT).

#include <array>
#include <optional>
#include <span>

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/vehicle/aerodynamics.hpp"
#include "openpost/vehicle/propulsion.hpp"

namespace openpost::dynamics {

// What the force part reads of the state besides `values` (computed before it).
struct ForceConditions {
  Mat3 C_GI;     // [IG] at the position (Eq. III-6)
  Vec3 v_air_G;  // the atmosphere-relative velocity in G
  atmosphere::AtmosphereState air;
  double dynamic_pressure_Pa = 0.0;
  double mass_kg = 0.0;
};

struct Forces {
  Mat3 C_BI;  // inertial to body, [IB]
  vehicle::AeroForces aero;
  vehicle::PropulsionOutput thrust;
  Vec3 sensed_I = Vec3::Zero();  // (A_TB + A_AB) in I, Eq. VII-7
};

// The forces at the phase's steering, solving Eqs. V-66 under generalized acceleration steering
// (GASTR). Writes the attitude, trim, aerodynamic, propulsion and sensed-acceleration variables,
// GAERR1..3 and GAITN. Throws DiagnosticError when a table fails, the trim fails or the steering
// equations cannot be met.
[[nodiscard]] Forces evaluate_forces(const FlightModel& model, std::span<const double> x,
                                     const ForceConditions& conditions, VariableValues& values);

}  // namespace openpost::dynamics
