#pragma once
// A validated deck written back as NAMELIST text in its own units: each $GENDAT with the inputs
// its group set (carried inputs are not repeated), each $TABLE, the $SEARCH. Reading the text
// again gives the same deck (tested), so it also shows exactly what the reader understood.

#include <string>

#include "openpost/input/deck.hpp"

namespace openpost::input {

[[nodiscard]] std::string write_deck(const Deck& deck);

}  // namespace openpost::input
