// The columns of trajectory.csv from the deck's print lists (flight.hpp).
#include <algorithm>

#include "openpost/input/schema.hpp"
#include "openpost/scenario/flight_settings.hpp"

namespace openpost::scenario {

std::vector<VariableId> print_columns(const input::Deck& deck) {
  std::vector<VariableId> columns;
  constexpr input::InputId kPrint = input::input_id("PRNT");
  for (const input::Phase& phase : deck.phases)
    if (const input::InputValue* list = phase.inputs.find(kPrint))
      for (std::size_t e = 1; e <= list->elements.size(); ++e)
        if (const std::optional<VariableId> v = phase.inputs.variable(kPrint, e))
          if (std::find(columns.begin(), columns.end(), *v) == columns.end()) columns.push_back(*v);
  return columns;
}

}  // namespace openpost::scenario
