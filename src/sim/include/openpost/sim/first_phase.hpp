#pragma once
// The first phase's equations-of-motion model and initial state, built exactly as fly() builds
// them: for benchmarks and tools that evaluate the derivative (dynamics::evaluate_derivative)
// directly on a flight's vehicle.
//
//   Diagnostic why;
//   std::optional<sim::FirstPhase> phase = sim::first_phase(settings, &why);

#include <optional>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::sim {

struct FirstPhase {
  dynamics::FlightModel model;
  std::vector<double> state;  // at t = 0 (dynamics/state_layout.hpp)
};

// What makes `flight` unable to start whatever it meets (SIM_INITIAL_STATE: no phase or event, an
// initial state that does not fit the first phase, a vehicle with aerodynamics or engines and no
// mass), or nothing.
[[nodiscard]] std::optional<Diagnostic> check_start(const FlightSettings& flight);

// Nothing, with the reason in `failure` (if not null), when the phase cannot be started.
[[nodiscard]] std::optional<FirstPhase> first_phase(const FlightSettings& flight, Diagnostic* failure = nullptr);

}  // namespace openpost::sim
