#pragma once
// The messages of turning a deck into flight settings (STYLE.md P10). Identifiers are stable.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::scenario::messages {

// {0} the limit
inline constexpr MessageSpec too_many_event_orders{
    "SCENARIO_TOO_MANY_EVENT_ORDERS", Severity::error,
    "the deck's secondary, roving and repeating events can occur in more than {0} combinations of what has "
    "occurred and the phase in force, too many to check each phase they can start: use fewer such events, or "
    "primary events"};

inline constexpr std::array all_messages{too_many_event_orders};

}  // namespace openpost::scenario::messages
