#pragma once
// One row of the variable dictionary (variables.hpp).

#include <cstdint>
#include <string_view>

#include "openpost/core/units.hpp"

namespace openpost {

// When the equations of motion know a variable (docs/simulation.md section 1), which says what may
// read it: a model of the derivative reads only what is known before it.
enum class ComputedAt : std::uint8_t {
  state,   // from the state, before the attitude (time, position, velocity, air data, mass, the
           // orbit, ranges and impact): a steering law may read it
  forces,  // with or after the attitude: the angles, forces, propulsion, trim, heating and losses
  late,    // after the forces and the target vehicle (tracking, Sun, target, velocity margin):
           // no model of the derivative may read it, a user integral (INTGV) may
};

struct VariableInfo {
  std::string_view name;      // upper case, as decks write it
  Dimension dimension;        // SI inside; the deck's unit system at the boundary
  std::string_view category;  // groups the dictionary for people: "position", "air data", ...
  std::string_view meaning;   // one line
  ComputedAt computed_at;     // what may read it (not the category, which is for people)
};

}  // namespace openpost
