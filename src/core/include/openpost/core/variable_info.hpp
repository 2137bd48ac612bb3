#pragma once
// One row of the variable dictionary (variables.hpp).

#include <string_view>

#include "openpost/core/units.hpp"

namespace openpost {

struct VariableInfo {
  std::string_view name;      // upper case, as decks write it
  Dimension dimension;        // SI inside; the deck's unit system at the boundary
  std::string_view category;  // groups the dictionary for people: "position", "air data", ...
  std::string_view meaning;   // one line
};

}  // namespace openpost
