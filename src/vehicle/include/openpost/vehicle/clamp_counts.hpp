#pragma once
// The clamped table look-ups of the vehicle's models (deck OUTSIDE = 'CLAMP'; STYLE.md P9: each
// clamp is counted and reported at the end of a run). The tables count as they are evaluated
// (math::Table::clamp_count: one relaxed atomic increment on the clamped path only); these collect
// the counts, by table name, for the caller's report, once, after the flight.
//
//   math::TableClampCounts counts;
//   for (const auto& phase : phases) add_clamp_counts(phase.aerodynamics, counts);  // and the others
//   for (const auto& [table, n] : counts) ...  // "table 'CD' clamped 12 look-ups"

#include "openpost/math/table.hpp"
#include "openpost/vehicle/aerodynamics.hpp"
#include "openpost/vehicle/heating.hpp"
#include "openpost/vehicle/propulsion.hpp"
#include "openpost/vehicle/trim.hpp"

namespace openpost::vehicle {

// Each adds its model's tables' counts to `counts` (math::add_clamp_count: an entry per table
// name, copies of one table summed; tables that clamped nothing are left out).
void add_clamp_counts(const AerodynamicsModel& model, math::TableClampCounts& counts);  // CDT/CAT, CLT/CNT, CYT
void add_clamp_counts(const PropulsionModel& model, math::TableClampCounts& counts);    // TVACT, WDOTT, ETAT
void add_clamp_counts(const HeatingModel& model, math::TableClampCounts& counts);       // HEATT, HFACT
void add_clamp_counts(const TrimModel& model, math::TableClampCounts& counts);          // c.g., C_M, C_n

}  // namespace openpost::vehicle
