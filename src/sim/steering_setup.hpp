#pragma once
// The steering of a phase from its inputs (docs/steering.md): angular steering of one angle
// triplet, each channel by its own law (Eqs. V-62 to V-65), or rate steering (Eqs. V-40 to
// V-45). Built in two steps: build_steering when the phase is set up (every deck problem is found
// there), start_steering when it starts, which takes what the laws carry from the state at the
// event (constant terms, the start of a piecewise-linear law, the quaternion).

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::sim {

// Where rate steering's quaternion starts (Eqs. V-42 to V-44).
enum class QuaternionStart {
  none,         // angular steering: the quaternion is not used
  current,      // the attitude at the event (event 1: the launch frame's axes)
  inertial,     // the inertial Euler angles ROLPC(1), YAWPC(1), PITPC(1) of the event's group
  aerodynamic,  // the aerodynamic angles ALPHA (or ALPPC(1)), BETA, BNKANG of the event's group
};

// What the phase's steering takes from the state when it starts.
struct SteeringStart {
  std::array<bool, 3> carried{};  // channel's constant term (c0, or c1 of Eq. V-64/V-65) is carried
  QuaternionStart quaternion = QuaternionStart::none;
  std::array<double, 3> initial_angles{};  // for QuaternionStart::inertial and ::aerodynamic (rad)
};

// Sets model.steering from the phase's inputs, and says what it carries; appends every problem
// to `out` (then nothing is returned).
[[nodiscard]] std::optional<SteeringStart> build_steering(const input::Deck& deck, const input::Phase& phase,
                                                          dynamics::FlightModel& model, Diagnostics& out);

// The variables the steering's laws take as arguments.
[[nodiscard]] std::vector<VariableId> variables_read_by(const guidance::Steering& steering);

// Completes model.steering when the phase starts at (t, x): the launch frame [IL] from event 1's
// position `initial_position_E_m` (LATL, LONL, AZL; Eq. III-2), the carried terms, which continue
// the angles `previous` holds (the values at the event, of the phase it ends; none at event 1: 0),
// and, under rate steering, the quaternion x[kQuaternionIndex..+3]. A problem is returned.
[[nodiscard]] std::optional<Diagnostic> start_steering(const input::Deck& deck, const SteeringStart& start,
                                                       dynamics::FlightModel& model, double event_number,
                                                       const Vec3& initial_position_E_m,
                                                       const VariableValues* previous, double t,
                                                       std::span<double> x);

}  // namespace openpost::sim
