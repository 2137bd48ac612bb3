#pragma once
// Words for messages: what a written value is, what an input expects.

#include <string>

#include "openpost/core/units.hpp"
#include "openpost/input/input_spec.hpp"
#include "openpost/input/namelist.hpp"

namespace openpost::input {

// "the number 3.5", "the string 'RK5'", "the logical .TRUE."
[[nodiscard]] std::string describe(const Value& v);

// What an input of this spec accepts, in the deck's units: "a number in ft, > 0",
// "one of 'RK4', 'RK8'", "a variable of the dictionary (openpost vars)".
[[nodiscard]] std::string expectation(const InputSpec& spec, Dimension dimension, UnitSystem units);

// The allowed range of a real in the deck's units: "> 0 ft", "from -90 to 90 deg"; empty if none.
[[nodiscard]] std::string range_text(const InputSpec& spec, Dimension dimension, UnitSystem units);

}  // namespace openpost::input
