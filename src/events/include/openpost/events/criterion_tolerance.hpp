#pragma once
// The tolerance on an event criterion when the deck gives no CRTOL (DECK.md section 2: "default
// chosen per variable"), by the criterion's dimension. Each is far below what a NESC check case
// resolves and well above the rounding of the criterion's typical values: docs/events.md,
// section 4, gives the reasoning and the event-time error each implies.

#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"

namespace openpost::events {

// In SI (m, s, rad, kg, N, ...).
[[nodiscard]] double default_criterion_tolerance(Dimension dimension);

// default_criterion_tolerance() of the variable's dimension (variable catalog).
[[nodiscard]] double default_criterion_tolerance(VariableId criterion);

}  // namespace openpost::events
