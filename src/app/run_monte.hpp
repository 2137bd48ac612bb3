#pragma once
// `openpost run` on a deck with $MONTE (docs/montecarlo.md): the samples on every thread (and
// MPI rank), samples.csv and statistics.json, progress on standard error.

#include <cstddef>
#include <stop_token>

#include "openpost/input/deck.hpp"
#include "openpost/output/output_folder.hpp"
#include "openpost/sim/flight_settings.hpp"
#include "ranks.hpp"

namespace openpost::app {

// Rank 0's part (the only one without MPI): the exit status: 0 every sample was flown (failed
// samples are rows, not errors), kExitInterrupted when `stop` was requested (the finished samples
// are written; --resume flies the rest). `resume`: keep the samples a killed or interrupted run
// into the folder finished.
int run_monte(const input::Deck& deck, const sim::FlightSettings& nominal, const output::OutputFolder& folder,
              Ranks& ranks, std::size_t threads, const std::stop_token& stop, bool resume);

// Another rank's part: its share of the samples, each row sent to rank 0. Called by every rank
// but 0 once rank 0 has its output folder (or failed to: `folder_ready` tells it apart).
int run_monte_share(const input::Deck& deck, Ranks& ranks, std::size_t threads, const std::stop_token& stop);

// Rank 0's word to the others that it could not take the output folder, so there is no run.
void cancel_monte_shares(const Ranks& ranks);

}  // namespace openpost::app
