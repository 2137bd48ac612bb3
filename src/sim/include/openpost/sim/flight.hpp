#pragma once
// Flying a deck's trajectory (manual Section VI): the phases one after the other, each started by
// its event and flown with its own models, integrator and step, the events located inside the
// steps, until the final event (FESN), a pseudo-abort (MAXTIM, ALTMAX, ALTMIN) or a failure.
//
//   struct Rows : sim::TrajectoryObserver { void row(...) override { ... } } rows;
//   sim::FlightResult result = sim::fly(deck, &rows);

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::sim {

enum class FlightEnd {
  final_event,  // the event FESN occurred
  aborted,      // MAXTIM, ALTMAX or ALTMIN was reached (DECK.md: exit status 4)
  failed,       // a numerical failure or a phase that could not be set up: `failure` says which
};

struct EventOccurrence {
  double number = 0.0;
  double time_s = 0.0;
  VariableValues values;  // every variable at the event, with the models of the phase it starts
};

struct FlightResult {
  FlightEnd end = FlightEnd::failed;
  std::string reason;                // one line: "final event 100 at t = 30 s", "ALTMIN reached ..."
  std::optional<Diagnostic> failure;  // when end == failed
  std::vector<EventOccurrence> events;
  VariableValues final_values;       // where the trajectory ended
  std::size_t steps = 0;             // accepted integration steps, event iterations excluded
  std::size_t trial_steps = 0;       // steps taken while locating events
};

// Receives the trajectory's rows as they are flown: each print time (PRNC) and each event.
class TrajectoryObserver {
 public:
  TrajectoryObserver() = default;
  TrajectoryObserver(const TrajectoryObserver&) = default;
  TrajectoryObserver& operator=(const TrajectoryObserver&) = default;
  TrajectoryObserver(TrajectoryObserver&&) = default;
  TrajectoryObserver& operator=(TrajectoryObserver&&) = default;
  virtual ~TrajectoryObserver() = default;

  // `event` is the event number on an event row (an event at a print time gives one row).
  virtual void row(const VariableValues& values, std::optional<double> event) = 0;
};

struct FlightOptions {
  // A phase that takes more steps stops with SIM_TOO_MANY_STEPS (an event never reached); at
  // ~1 us a step, the default is ~20 s of computing.
  std::size_t max_steps_per_phase = 20'000'000;
  // Called every `progress_every_steps` steps with the time and the event that began the phase,
  // for progress reports on long runs; empty: none.
  std::function<void(double time_s, double phase_event)> progress;
  std::size_t progress_every_steps = 4096;
};

// Flies `deck` (validated by input::read_deck). `observer` may be null.
[[nodiscard]] FlightResult fly(const input::Deck& deck, TrajectoryObserver* observer, const FlightOptions& options = {});

// The columns of trajectory.csv: every variable of every phase's print list (PRNT), in the order
// of first appearance, so a print list that changes at an event adds columns rather than
// reshuffling them.
[[nodiscard]] std::vector<VariableId> print_columns(const input::Deck& deck);

}  // namespace openpost::sim
