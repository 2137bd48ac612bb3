#pragma once
// The deck's events (EVENT, EVTYPE, CRITR, VALUE, CRTOL, CRDIR, REPINC/REPNUM/REPVAL) as the
// event schedule takes them, one per $GENDAT in deck order.

#include <vector>

#include "openpost/events/event_spec.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::scenario {

[[nodiscard]] std::vector<events::EventSpec> event_specs(const input::Deck& deck);

}  // namespace openpost::scenario
