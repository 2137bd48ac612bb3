#pragma once
// What a plain run reports, shared by `openpost run` (run_trajectory.cpp) and the Python package
// (python/bindings): the columns of trajectory.csv and the content of summary.json.

#include <vector>

#include "openpost/input/deck.hpp"
#include "openpost/output/columns.hpp"
#include "openpost/output/run_summary.hpp"
#include "openpost/sim/flight.hpp"

namespace openpost::app {

// The print list's columns, or, when no phase gives one, the state an analyst looks at first.
[[nodiscard]] std::vector<output::Column> printed_columns(const input::Deck& deck);

// summary.json of a flown trajectory: its end, why, and each event's values of `columns`.
[[nodiscard]] output::RunSummary summary_of(const input::Deck& deck, const sim::FlightResult& result,
                                            const std::vector<output::Column>& columns);

}  // namespace openpost::app
