#pragma once
// One phase's settings from the inputs in force when it starts (STYLE.md P2): the FlightModel of
// the equations of motion, the integrator and step, the print list and interval, and the
// pseudo-abort limits, with every deck problem they have.

#include <optional>
#include <span>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::scenario {

// The settings of `phase` (its inputs after the carry-over rule) for a deck whose inputs name the
// variables `referenced` (referenced_variables.hpp). Every problem is appended to `out` (then
// the result is empty), each at the input that causes it.
[[nodiscard]] std::optional<sim::PhaseSettings> build_phase(const input::Deck& deck, const input::Phase& phase,
                                                            std::span<const VariableId> referenced, Diagnostics& out);

}  // namespace openpost::scenario
