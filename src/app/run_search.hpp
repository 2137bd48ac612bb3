#pragma once
// `openpost run` on a deck with $SEARCH (DECK.md section 4): the search, its POST-style iteration
// summary on standard output and iterations.csv, then the final trajectory's outputs with the
// search block of summary.json.

#include <cstddef>
#include <stop_token>

#include "openpost/input/deck.hpp"
#include "openpost/output/output_folder.hpp"

namespace openpost::app {

// The exit status: 0 converged, 3 the search ended without converging (the best point's
// trajectory is written, and why), 4 the final trajectory aborted, kExitInterrupted when `stop`
// was requested (iterations.csv and summary.json hold the iterations so far).
// `threads`: for the sensitivities' perturbed trajectories (0: one per core).
int run_search(const input::Deck& deck, const output::OutputFolder& folder, std::size_t threads,
               const std::stop_token& stop);

}  // namespace openpost::app
