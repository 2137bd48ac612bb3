#pragma once
// `openpost run` on a deck with $MONTE (docs/montecarlo.md): the samples on every thread (and
// MPI rank), samples.csv and statistics.json, progress on standard error.

#include <cstddef>
#include <stop_token>

#include "openpost/input/deck.hpp"
#include "openpost/output/output_folder.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::app {

// The exit status: 0 every sample was flown (failed samples are rows, not errors), kExitInterrupted
// when `stop` was requested (the finished samples are written; --resume flies the rest).
// `resume`: keep the samples a killed or interrupted run into the folder finished.
int run_monte(const input::Deck& deck, const sim::FlightSettings& nominal, const output::OutputFolder& folder,
              std::size_t threads, const std::stop_token& stop, bool resume);

}  // namespace openpost::app
