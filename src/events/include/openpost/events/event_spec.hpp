#pragma once
// One event as the deck defines it (manual p. VI-1 to VI-2, DECK.md section 2): a number, a
// kind, and "the event occurs when variable CRITR reaches VALUE". Values are SI.

#include <cstddef>
#include <string_view>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variables.hpp"

namespace openpost::events {

// EVTYPE (manual p. VI-2): the four kinds of event.
enum class EventKind {
  primary,    // the main sequence: must occur, in ascending number order
  secondary,  // may occur, between the primary event before it and the next primary event
  roving,     // primary roving: any time after every primary event with a smaller number
  repeating,  // repeating roving: a roving event that occurs once per value of its list
};

// Which sign change of g = value(criterion) - target counts as reaching the target. POST has no
// such input (always `either`); it lets an event ignore a crossing the wrong way.
enum class CrossingDirection {
  either,
  increasing,  // g goes from < 0 to >= 0
  decreasing,  // g goes from > 0 to <= 0
};

struct EventSpec {
  double number = 0.0;  // EVENT: real, strictly increasing through a deck
  EventKind kind = EventKind::primary;
  VariableId criterion{};  // CRITR (unused for the initial event)
  // The targets in SI: one VALUE, or a repeating event's list (REPVAL, or repeating_values()).
  // Empty only for the initial event.
  std::vector<double> values;
  double tolerance = 0.0;  // CRTOL in SI, > 0; default_criterion_tolerance() when not given
  CrossingDirection direction = CrossingDirection::either;
  SourceLoc loc;  // the event's $GENDAT, for diagnostics
};

// Repeating events, option 1 (manual p. VI-2): VALUE + k REPINC for k = 0 .. REPNUM - 1.
[[nodiscard]] std::vector<double> repeating_values(double value, double increment, std::size_t count);

// The deck spelling: "PRIMARY", "SECONDARY", "ROVING", "REPEATING".
[[nodiscard]] std::string_view kind_name(EventKind kind);

}  // namespace openpost::events
