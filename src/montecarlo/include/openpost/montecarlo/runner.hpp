#pragma once
// Flying the samples of a Monte Carlo run (docs/montecarlo.md) on the threads of one process, the
// share of one MPI rank: sample i belongs to rank i mod ranks. Each sample is drawn (sampler.hpp)
// and flown (sample_flight.hpp) on its own, so the rows do not depend on the threads, the ranks or
// the order the samples finish in.

#include <cstddef>
#include <functional>
#include <stop_token>
#include <vector>

#include "openpost/core/units.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/montecarlo/sample_flight.hpp"
#include "openpost/output/samples_csv.hpp"

namespace openpost::montecarlo {

struct RunOptions {
  std::size_t threads = 0;  // 0: one per core
  std::size_t rank = 0;     // this process's share: the samples i with i mod ranks == rank
  std::size_t ranks = 1;
  std::stop_token stop;     // no sample is started after it; one in flight is dropped (not a row)
  std::function<bool(std::size_t sample)> already_done;  // samples a resumed run keeps; empty: none
  // Each finished sample's row, in deck units, called one at a time (under a lock), in the order
  // the samples finish.
  std::function<void(output::SampleRow)> on_sample;
};

// Flies the samples; false when the stop came before all of them were flown.
bool run_samples(const input::Deck& nominal, const input::MonteDefinition& definition, const RunOptions& options);

// The row of a sample as samples.csv holds it: values in the deck's units.
[[nodiscard]] output::SampleRow sample_row(std::size_t sample, const input::MonteDefinition& definition,
                                           const std::vector<double>& inputs_si, const SampleOutcome& outcome,
                                           UnitSystem units);

}  // namespace openpost::montecarlo
