#pragma once
// Flying a trajectory (manual Section VI): the phases one after the other, each started by its
// event and flown with its own models, integrator and step, the events located inside the steps,
// until the final event (FESN), a pseudo-abort (MAXTIM, ALTMAX, ALTMIN) or a failure. The flight
// takes its settings only (flight_settings.hpp; scenario::flight_settings makes them of a deck).
//
//   struct Rows : sim::TrajectoryObserver { void row(...) override { ... } } rows;
//   sim::FlightResult result = sim::fly(settings, &rows);

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/math/clamp_counter.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::sim {

enum class FlightEnd {
  final_event,  // the event FESN occurred
  aborted,      // MAXTIM, ALTMAX or ALTMIN was reached (DECK.md: exit status 4): `abort` says which
  failed,       // a numerical failure or a phase that could not be started: `failure` says which
  interrupted,  // FlightOptions::stop was requested (SIGINT, SIGTERM): the rows end where it stopped
};

// The pseudo-abort that ended an aborted flight (manual p. VI-1).
enum class PseudoAbort { max_time, max_altitude, min_altitude };

struct EventOccurrence {
  double number = 0.0;
  double time_s = 0.0;
  VariableValues values;  // every variable at the event, with the models of the phase it starts
};

struct FlightResult {
  FlightEnd end = FlightEnd::failed;
  std::string reason;                // one line: "final event 100 at t = 30 s", "ALTMIN reached ..."
  std::optional<Diagnostic> failure;  // when end == failed
  std::optional<PseudoAbort> abort;   // when end == aborted
  std::vector<EventOccurrence> events;
  VariableValues final_values;       // where the trajectory ended
  std::size_t steps = 0;             // accepted integration steps, event iterations excluded
  std::size_t trial_steps = 0;       // steps taken while locating events
  std::size_t derivative_evaluations = 0;  // of the equations of motion by the integrators, all steps
  // The look-ups each table (by NAME) and each atmosphere below its floor (by model name) clamped
  // under OUTSIDE = 'CLAMP' or ATMOUT = 'CLAMP', in the order first met; none: nothing clamped.
  math::TableClampCounts clamp_counts;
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

class FlightCheckpoint;

struct FlightOptions {
  // A phase that takes more steps stops with SIM_TOO_MANY_STEPS (an event never reached); at
  // ~1 us a step, the default is ~20 s of computing.
  std::size_t max_steps_per_phase = 20'000'000;
  // A flight that has given its observer this many rows stops with SIM_TOO_MANY_ROWS: over a
  // gigabyte of trajectory.csv, 116 days of flight printed every second, which no analyst reads,
  // and a bound on the disk a PRNC far below what was meant fills.
  std::size_t max_rows = 10'000'000;
  // A flight that takes more steps in all stops with SIM_TOO_MANY_STEPS_IN_FLIGHT: its phases can
  // be many (a repeating event starts one at each occurrence). The default: no bound.
  std::size_t max_steps = std::numeric_limits<std::size_t>::max();
  // Called every `progress_every_steps` steps with the time and the event that began the phase,
  // for progress reports on long runs; empty: none.
  std::function<void(double time_s, double phase_event)> progress;
  std::size_t progress_every_steps = 4096;
  // A request to stop (the command line's SIGINT and SIGTERM): the flight ends, interrupted, before
  // its next step. progress() may be called from several flights at once (a search's threads).
  std::stop_token stop;
  // When set, receives a checkpoint at every event occurrence (resume() flies on from one).
  std::vector<FlightCheckpoint>* checkpoints = nullptr;
};

namespace detail {
class FlightSnapshot;
}  // namespace detail

// The whole state of a flight at the instant events occur, before their phases start: the
// trajectory so far (its events, its steps) and everything the flight carries. A flight resumed
// from it with settings of the same structure (FlightSettings::same_structure) that differ only
// in what cannot have acted before it (see scenario::resume_point) is, bit for bit, the flight of
// those settings from the start: POST's saving for the perturbed trajectories of a search.
class FlightCheckpoint {
 public:
  explicit FlightCheckpoint(std::shared_ptr<const detail::FlightSnapshot> snapshot);
  [[nodiscard]] double time_s() const;
  [[nodiscard]] const std::vector<double>& event_numbers() const;  // the events about to occur
  [[nodiscard]] std::size_t steps() const;  // integration steps flown to here, event location's included
  [[nodiscard]] const detail::FlightSnapshot& snapshot() const { return *snapshot_; }

 private:
  std::shared_ptr<const detail::FlightSnapshot> snapshot_;
};

// Flies `settings`, which must outlive the call. `observer` may be null.
[[nodiscard]] FlightResult fly(const FlightSettings& settings, TrajectoryObserver* observer,
                               const FlightOptions& options = {});

// Flies on from `from` with `settings` (of the same structure as the flight's), which must
// outlive the call. A settings change that acted before the checkpoint is not seen.
[[nodiscard]] FlightResult resume(const FlightCheckpoint& from, const FlightSettings& settings,
                                  TrajectoryObserver* observer, const FlightOptions& options = {});

}  // namespace openpost::sim
