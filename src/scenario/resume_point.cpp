// Which checkpoint a flight with one input changed may resume from (flight.hpp).
#include <algorithm>
#include <array>

#include "openpost/input/schema.hpp"
#include "openpost/scenario/flight_settings.hpp"

namespace openpost::scenario {

const sim::FlightCheckpoint* resume_point(std::span<const sim::FlightCheckpoint> checkpoints, const input::Deck& deck,
                                     double event_number, input::InputId input) {
  using input::input_id;
  constexpr std::array kCriterionInputs = {input_id("VALUE"), input_id("CRTOL"), input_id("REPVAL"),
                                           input_id("REPINC"), input_id("REPNUM")};
  double at = event_number;
  if (std::ranges::find(kCriterionInputs, input) != kCriterionInputs.end()) {
    // The primary event before it by number: from its occurrence the event is watched.
    const input::Phase* primary = nullptr;
    for (const input::Phase& phase : deck.phases)
      if (phase.event_number < event_number && phase.event_type == input::EventType::primary) primary = &phase;
    if (primary == nullptr || primary == &deck.phases.front()) return nullptr;
    at = primary->event_number;
  }
  for (const sim::FlightCheckpoint& c : checkpoints) {
    const std::vector<double>& numbers = c.event_numbers();
    if (std::find(numbers.begin(), numbers.end(), at) != numbers.end()) return &c;
  }
  return nullptr;
}

}  // namespace openpost::scenario
