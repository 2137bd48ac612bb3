#pragma once
// What `openpost check` does to a deck (src/app/commands.cpp, read_and_report), on fuzzer bytes,
// with its invariants: every diagnostic points into the text and says something, and the deck
// and its flight settings exist exactly when no error was reported. A broken invariant traps.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/scenario/flight_settings.hpp"

namespace openpost::fuzz {

struct CheckedDeck {
  input::Deck deck;
  sim::FlightSettings flight;
};

inline std::optional<CheckedDeck> check_deck(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Diagnostics diagnostics;
  std::optional<CheckedDeck> checked;
  std::optional<input::Deck> deck = input::read_deck_text(text, "fuzz.deck", diagnostics);
  if (deck.has_value() == diagnostics.has_errors()) __builtin_trap();
  if (deck) {
    std::optional<sim::FlightSettings> flight = scenario::flight_settings(*deck, diagnostics);
    if (flight.has_value() == diagnostics.has_errors()) __builtin_trap();
    if (flight) checked = CheckedDeck{std::move(*deck), std::move(*flight)};
  }
  for (const Diagnostic& d : diagnostics.items()) {
    if (d.loc.line == 0 || d.loc.column == 0 || d.loc.line > size + 1 || d.message.empty() || d.id.empty())
      __builtin_trap();
    if (format_diagnostic(d).empty()) __builtin_trap();
  }
  return checked;
}

}  // namespace openpost::fuzz
