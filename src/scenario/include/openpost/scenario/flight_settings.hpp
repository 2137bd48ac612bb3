#pragma once
// A deck turned into the settings sim::fly takes (sim/flight_settings.hpp), with every deck error
// found before anything flies (openpost check and openpost run): every phase the deck's events
// can start is built, in each order the event logic allows (a secondary or roving event changes
// the inputs in force, so the phases after it), and the problems of each are reported at the
// input that causes them, once for a problem carried through several phases.
//
//   Diagnostics problems;
//   std::optional<sim::FlightSettings> settings = scenario::flight_settings(deck, problems);
//   if (settings) sim::FlightResult result = sim::fly(*settings, &rows);

#include <optional>
#include <span>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/sim/flight.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::scenario {

// At most this many combinations of occurred events and phase in force are explored; a deck whose
// events can occur in more is refused (SCENARIO_TOO_MANY_EVENT_ORDERS).
inline constexpr std::size_t kMaxEventStates = 100'000;

// The settings of `deck` (validated by input::read_deck); nothing, with every problem in `out`,
// when it has a deck error.
[[nodiscard]] std::optional<sim::FlightSettings> flight_settings(const input::Deck& deck, Diagnostics& out);

// The columns of trajectory.csv: every variable of every phase's print list (PRNT), in the order
// of first appearance, so a print list that changes at an event adds columns rather than
// reshuffling them.
[[nodiscard]] std::vector<VariableId> print_columns(const input::Deck& deck);

// Of a flight's checkpoints (in the order taken), the latest before which input `input` of
// event `event_number` cannot have acted: the event's first occurrence, where its phase starts,
// for the inputs of its phase; for its criterion inputs (VALUE, CRTOL, REPVAL, REPINC, REPNUM:
// when it occurs), the first occurrence of the primary event before it, from which it is
// watched. Null when there is none (the inputs of event 1, an event that did not occur): fly
// from the start.
[[nodiscard]] const sim::FlightCheckpoint* resume_point(std::span<const sim::FlightCheckpoint> checkpoints,
                                                        const input::Deck& deck, double event_number,
                                                        input::InputId input);

}  // namespace openpost::scenario
