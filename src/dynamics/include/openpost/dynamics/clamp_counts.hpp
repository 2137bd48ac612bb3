#pragma once
// Every clamped look-up of one phase's models, for the report at the end of a run (STYLE.md P9;
// deck OUTSIDE = 'CLAMP' for tables, ATMOUT = 'CLAMP' for the atmospheres' floors). The models
// count as they are evaluated (one relaxed atomic increment on the clamped path only); this
// collects the counts, by table NAME (the atmosphere's floor under the model's name, "US1976"),
// once, after the flight. The caller calls it once for each phase's FlightModel that was flown
// (a phase's models are built for it; a copy of a model starts from its original's count):
//
//   math::TableClampCounts counts;
//   for (const dynamics::FlightModel& phase : flown_phases) dynamics::add_clamp_counts(phase, counts);

#include "openpost/dynamics/flight_model.hpp"
#include "openpost/math/clamp_counter.hpp"

namespace openpost::dynamics {

// The atmosphere (its floor and its tables), the wind, the aerodynamic, propulsion, heating and
// trim tables, and the table laws of angular steering.
void add_clamp_counts(const FlightModel& model, math::TableClampCounts& counts);

}  // namespace openpost::dynamics
