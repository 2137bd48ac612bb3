#pragma once
// What `openpost check` and `openpost vars` print for people.

#include <string>
#include <vector>

#include "openpost/core/variables.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::app {

// A short summary of a valid deck: units, each event and the models of the phase it starts,
// the tables, the search problem.
[[nodiscard]] std::string summarize(const input::Deck& deck);

// Name, units (METRIC | ENGLISH), category and meaning, one variable a line.
[[nodiscard]] std::string format_variable_list(const std::vector<const VariableInfo*>& variables);

}  // namespace openpost::app
