#pragma once
// The statistics of a Monte Carlo run's samples (output/statistics_json.hpp says what they are),
// computed from the values as samples.csv holds them (deck units), in sample order: a resumed
// run's statistics are those of one uninterrupted run, bit for bit, on any thread or rank count.

#include <span>
#include <string>

#include "openpost/core/units.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/output/samples_csv.hpp"
#include "openpost/output/statistics_json.hpp"

namespace openpost::montecarlo {

// `rows` sorted by sample; `output_headers` as samples.csv heads the outputs; `planet_radius_m`
// (the equatorial radius) turns latitude and longitude spreads into distances for the ellipses.
[[nodiscard]] output::MonteStatistics statistics(const input::MonteDefinition& definition,
                                                 std::span<const output::SampleRow> rows,
                                                 std::span<const std::string> output_headers, UnitSystem units,
                                                 double planet_radius_m);

}  // namespace openpost::montecarlo
