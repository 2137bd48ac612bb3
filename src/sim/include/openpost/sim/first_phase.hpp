#pragma once
// The first phase's equations-of-motion model and initial state, built exactly as fly() builds
// them: for benchmarks and tools that evaluate the derivative (dynamics::evaluate_derivative)
// directly on a deck's vehicle.
//
//   Diagnostic why;
//   std::optional<sim::FirstPhase> phase = sim::first_phase(deck, &why);

#include <optional>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::sim {

struct FirstPhase {
  dynamics::FlightModel model;
  std::vector<double> state;  // at t = 0 (dynamics/state_layout.hpp)
};

// Nothing, with the reason in `failure` (if not null), when the phase cannot be set up.
[[nodiscard]] std::optional<FirstPhase> first_phase(const input::Deck& deck, Diagnostic* failure = nullptr);

}  // namespace openpost::sim
