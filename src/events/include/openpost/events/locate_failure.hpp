#pragma once
// The error for an event that could not be located (crossing.hpp's locate_crossing() did not
// converge): it names the event, its criterion and value, the phase and the time.

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/units.hpp"
#include "openpost/events/crossing.hpp"
#include "openpost/events/event_spec.hpp"

namespace openpost::events {

// EVENT_NOT_LOCATED or EVENT_CRITERION_NOT_FINITE, at the event's $GENDAT. `target` is the value
// being located (SI), `phase_event_number` the number of the event that began the phase; values
// are shown in `units`. Precondition: !result.ok().
[[nodiscard]] Diagnostic locate_failure_diagnostic(const LocateResult& result, const EventSpec& event,
                                                   double target, double phase_event_number, UnitSystem units);

}  // namespace openpost::events
