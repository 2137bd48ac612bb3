#pragma once
// The deck checks that need a phase's models, for `openpost check` and before `openpost run`
// flies anything: every phase of the deck is set up as the carry-over rule gives its inputs in
// deck order, and the problems that do not depend on the flight are returned. They are a model
// of the derivative reading an output computed after it: a coefficient, engine or throttle table
// taking a force or acceleration (SIM_TABLE_READS_FORCES), a table, the wind or generalized
// acceleration steering taking a tracking, Sun, target, velocity-margin or attitude-rate output
// (SIM_MODEL_READS_LATE_OUTPUT), or a steering law taking a variable computed after the attitude
// (SIM_STEERING_READS_LATE_VARIABLE). A problem carried through several phases is reported once, at
// the first. The flight checks the same again at each phase it starts, with the inputs in force
// then (a secondary or roving event's may differ from deck order).

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::sim {

[[nodiscard]] Diagnostics check_phase_models(const input::Deck& deck);

}  // namespace openpost::sim
