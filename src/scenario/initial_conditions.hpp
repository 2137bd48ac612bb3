#pragma once
// The initial state from the first $GENDAT's initialization inputs (manual Eqs. VI-4 to VI-13):
// exactly one position option and one velocity option (the deck reader has checked that), or
// the orbital parameters, which give both.

#include <vector>

#include "openpost/input/deck.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::scenario {

// x at t = 0 (state_layout.hpp), integrals 0. Throws DiagnosticError (SIM_INITIAL_STATE) when no
// state has those inputs.
[[nodiscard]] std::vector<double> initial_state(const input::InputSet& first_event, const sim::PhaseSettings& setup);

}  // namespace openpost::scenario
