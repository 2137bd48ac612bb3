#pragma once
// Event 1 as fly() starts it: the first phase's settings, the initial state, the launch frame and
// the steering's start, or the diagnostic that stops the flight before it begins.

#include <variant>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::sim {

struct StartedPhase {
  PhaseSettings setup;
  std::vector<double> state;
};

[[nodiscard]] std::variant<StartedPhase, Diagnostic> start_first_phase(const FlightSettings& flight);

}  // namespace openpost::sim
