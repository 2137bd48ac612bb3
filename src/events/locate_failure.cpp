#include "openpost/events/locate_failure.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "openpost/core/variables.hpp"
#include "openpost/events/messages.hpp"

namespace openpost::events {

Diagnostic locate_failure_diagnostic(const LocateResult& result, const EventSpec& event, double target,
                                     double phase_event_number, UnitSystem units) {
  const VariableInfo& criterion = variable_info(event.criterion);
  const std::string value = quantity_text(target, criterion.dimension, units);
  Diagnostic d =
      result.status == LocateStatus::not_finite
          ? make_diagnostic(messages::event_criterion_not_finite, event.number, criterion.name, value,
                            phase_event_number, result.t)
          : make_diagnostic(messages::event_not_located, event.number, criterion.name, value, phase_event_number,
                            result.t, result.evaluations,
                            quantity_text(std::abs(result.g), criterion.dimension, units),
                            quantity_text(event.tolerance, criterion.dimension, units));
  d.loc = event.loc;
  d.key_path = fmt::format("$GENDAT (event {}) / CRITR", event.number);
  return d;
}

}  // namespace openpost::events
