#pragma once
// Every variable a deck names: in print lists, event criteria, user integrands, tables, steering
// and the search. The phases compute the auxiliary outputs of these for every printed row and
// event (FlightModel::row_auxiliary), and no other costly ones.

#include <vector>

#include "openpost/core/variables.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::scenario {

// Each once, in no particular order.
[[nodiscard]] std::vector<VariableId> referenced_variables(const input::Deck& deck);

}  // namespace openpost::scenario
