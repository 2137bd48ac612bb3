#pragma once
// Test helper: read a deck from text (failing the test on any deck error) and fly it.

#include <gtest/gtest.h>

#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/sim/flight.hpp"

namespace openpost::sim::test {

inline input::Deck read_test_deck(const std::string& text) {
  Diagnostics diagnostics;
  std::optional<input::Deck> deck = input::read_deck_text(text, "test.deck", diagnostics);
  for (const Diagnostic& d : diagnostics.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!deck) throw std::runtime_error("the test deck does not read");
  return std::move(*deck);
}

inline FlightResult fly_text(const std::string& text, TrajectoryObserver* observer = nullptr) {
  return fly(read_test_deck(text), observer);
}

// The value of `name` at the k-th event that occurred.
inline double at_event(const FlightResult& result, std::size_t k, std::string_view name) {
  return result.events.at(k).values[*find_variable(name)];
}

}  // namespace openpost::sim::test
