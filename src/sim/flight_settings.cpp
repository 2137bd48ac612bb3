#include "openpost/sim/flight_settings.hpp"

#include <algorithm>
#include <tuple>

namespace openpost::sim {
namespace {

bool before(const PhaseTransition& a, std::size_t from, std::size_t event) {
  return std::tie(a.from, a.event) < std::tie(from, event);
}

}  // namespace

const PhaseTransition* FlightSettings::transition(std::size_t from, std::size_t event) const {
  const auto it = std::ranges::lower_bound(transitions, std::pair{from, event}, {},
                                           [](const PhaseTransition& t) { return std::pair{t.from, t.event}; });
  return it != transitions.end() && it->from == from && it->event == event ? &*it : nullptr;
}

void FlightSettings::set_transition(PhaseTransition transition) {
  const auto it = std::ranges::find_if(transitions, [&](const PhaseTransition& t) {
    return !before(t, transition.from, transition.event);
  });
  if (it != transitions.end() && it->from == transition.from && it->event == transition.event) *it = std::move(transition);
  else transitions.insert(it, std::move(transition));
}

bool FlightSettings::same_structure(const FlightSettings& other) const {
  if (events.size() != other.events.size() || phases.size() != other.phases.size() ||
      transitions.size() != other.transitions.size())
    return false;
  for (std::size_t i = 0; i < events.size(); ++i)
    if (events[i].spec.number != other.events[i].spec.number || events[i].spec.kind != other.events[i].spec.kind)
      return false;
  return std::ranges::equal(transitions, other.transitions, [](const PhaseTransition& a, const PhaseTransition& b) {
    return a.from == b.from && a.event == b.event && a.to == b.to;
  });
}

}  // namespace openpost::sim
