#pragma once
// The steering of a phase from its inputs (docs/steering.md): angular steering of one angle
// triplet, each channel by its own law (Eqs. V-62 to V-65), or rate steering (Eqs. V-40 to
// V-45), and generalized acceleration steering. Every deck problem is found here; what the laws
// carry from the state at the event the flight resolves when the phase starts
// (sim/steering_start.hpp).

#include <optional>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::scenario {

// Sets model.steering from the phase's inputs, and says what it carries; appends every problem
// to `out` (then nothing is returned).
[[nodiscard]] std::optional<sim::SteeringStart> build_steering(const input::Deck& deck, const input::Phase& phase,
                                                               dynamics::FlightModel& model, Diagnostics& out);

// The variables the steering's laws take as arguments.
[[nodiscard]] std::vector<VariableId> variables_read_by(const guidance::Steering& steering);

}  // namespace openpost::scenario
