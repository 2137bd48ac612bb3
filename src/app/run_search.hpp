#pragma once
// `openpost run` on a deck with $SEARCH (DECK.md section 4): the search, its POST-style iteration
// summary on standard output and iterations.csv, then the final trajectory's outputs with the
// search block of summary.json.

#include <cstddef>
#include <filesystem>

#include "openpost/input/deck.hpp"

namespace openpost::app {

// The exit status: 0 converged, 3 the search ended without converging (the best point's
// trajectory is written, and why), 4 the final trajectory aborted. A method not yet built
// flies the nominal trajectory only and says so (3).
// `threads`: for the sensitivities' perturbed trajectories (0: one per core).
int run_search(const input::Deck& deck, const std::filesystem::path& out_dir, std::size_t threads);

}  // namespace openpost::app
