#pragma once
// `openpost run` on a deck with $SEARCH (DECK.md section 4): the search, its POST-style iteration
// summary on standard output and iterations.csv, then the final trajectory's outputs with the
// search block of summary.json.

#include <filesystem>

#include "openpost/input/deck.hpp"

namespace openpost::app {

// The exit status: 0 converged, 3 the search ended without converging (the best point's
// trajectory is written, and why), 4 the final trajectory aborted. A method not yet built
// flies the nominal trajectory only and says so (3).
int run_search(const input::Deck& deck, const std::filesystem::path& out_dir);

}  // namespace openpost::app
