#pragma once
// What a Monte Carlo run reports, shared by `openpost run` (run_monte.cpp) and the Python package
// (python/bindings): the columns of samples.csv, statistics.json and summary.json.

#include <span>
#include <string>
#include <vector>

#include "openpost/input/deck.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/output/samples_csv.hpp"

namespace openpost::app {

// samples.csv's headers: 'PITPC(2)@2[deg]', 'ALTITO@3[ft]'; an output where the trajectory ended: 'ALTITO[ft]'.
struct MonteColumns {
  std::vector<std::string> inputs, outputs;
  std::string header;  // samples.csv's first line, with its newline
};
[[nodiscard]] MonteColumns monte_columns(const input::Deck& deck, const input::MonteDefinition& definition);

struct MonteReport {
  std::string statistics_json, summary_json;
  std::string reason;  // "N of M samples flown: ..." (summary.json's reason)
};
// The statistics of `rows` (sorted by sample) and the run's summary; `complete`: every one of
// the definition's samples was flown. `planet_radius_m`: the nominal's equatorial radius.
[[nodiscard]] MonteReport monte_report(const input::Deck& deck, const input::MonteDefinition& definition,
                                       const MonteColumns& columns, std::span<const output::SampleRow> rows,
                                       double planet_radius_m, bool complete);

}  // namespace openpost::app
