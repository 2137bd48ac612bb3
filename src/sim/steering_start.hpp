#pragma once
// The steering's start when a phase starts at (t, x) (docs/steering.md): the launch frame [IL],
// the carried terms of the laws, which continue the angles at the event, and, under rate steering,
// the quaternion.

#include <optional>
#include <span>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::sim {

// [IL] of Eq. III-2 at the launch point: `launch` at event 1's position `initial_position_E_m`.
[[nodiscard]] Mat3 launch_frame(const LaunchFrameSettings& launch, const planet::Spheroid& spheroid,
                                const Vec3& initial_position_E_m);

// Completes model.steering when the phase starts at (t, x): the carried terms, which continue
// the angles `previous` holds (the values at the event, of the phase it ends; none at event 1: 0),
// and, under rate steering, the quaternion x[kQuaternionIndex..+3]. A problem is returned.
[[nodiscard]] std::optional<Diagnostic> start_steering(const SteeringStart& start, dynamics::FlightModel& model,
                                                       double event_number, const VariableValues* previous, double t,
                                                       std::span<double> x);

}  // namespace openpost::sim
