#include "openpost/events/event_spec.hpp"

namespace openpost::events {

std::vector<double> repeating_values(double value, double increment, std::size_t count) {
  // VALUE + k REPINC rather than a running sum, so that the k-th value carries one rounding.
  std::vector<double> values(count);
  for (std::size_t k = 0; k < count; ++k) values[k] = value + static_cast<double>(k) * increment;
  return values;
}

std::string_view kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::primary: return "PRIMARY";
    case EventKind::secondary: return "SECONDARY";
    case EventKind::roving: return "ROVING";
    case EventKind::repeating: return "REPEATING";
  }
  return "?";
}

}  // namespace openpost::events
