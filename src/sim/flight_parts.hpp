#pragma once
// The pieces of the propagation loop (flight.cpp) that are not the loop itself: the derivative as
// the integrators see it, what a step watches, and what a flown phase clamped.

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/dynamics/flight_model.hpp"
#include "openpost/events/event_spec.hpp"
#include "openpost/dynamics/equations_of_motion.hpp"
#include "openpost/integrators/system.hpp"
#include "openpost/math/clamp_counter.hpp"
#include "openpost/sim/flight.hpp"

namespace openpost::sim::detail {

// The derivative as the integrators see it: a table asked outside its range under
// OUTSIDE = 'ERROR' stops the step with the table's own message.
struct PhaseSystem {
  const dynamics::FlightModel* model;
  VariableValues* scratch;
  std::optional<Diagnostic>* error;
  std::size_t* evaluations;
  integrators::DerivativeStatus operator()(double t, std::span<const double> x, std::span<double> dxdt) const {
    ++*evaluations;
    try {
      dynamics::evaluate_derivative(*model, t, x, dxdt, *scratch);
      return integrators::DerivativeStatus::ok;
    } catch (const DiagnosticError& e) {
      *error = e.diagnostic();
      return integrators::DerivativeStatus::fatal;
    }
  }
};

// A pseudo-abort (manual p. VI-1): MAXTIM, ALTMAX, ALTMIN, watched like an event.
struct AbortLimit {
  PseudoAbort kind;
  std::string_view input;
  VariableId variable;
  double limit;
  events::CrossingDirection direction;
};

// What is watched inside a step: an event of the schedule or an abort limit.
struct Watch {
  VariableId variable;
  double target;
  double tolerance;
  events::CrossingDirection direction;
  std::optional<std::size_t> event;  // index into the schedule; empty for an abort limit
  std::size_t abort = 0;             // index into the abort limits
};

// Adds to `flown` what the phase's models clamped while it was flown: its tables are its own (a
// phase's models are copied when it starts); its atmosphere is shared with the settings' phase,
// so only what it counted since `atmosphere_at_start` (its counts when the phase began).
void add_flown_clamp_counts(const dynamics::FlightModel& model, const math::TableClampCounts& atmosphere_at_start,
                            math::TableClampCounts& flown);

}  // namespace openpost::sim::detail
