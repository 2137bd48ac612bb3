#pragma once
// Output columns: a dictionary variable shown in the deck's units, headed `NAME[unit]`
// (dimensionless: `NAME`), DECK.md section 5.

#include <span>
#include <string>
#include <vector>

#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"

namespace openpost::output {

// "ALTITO[ft]", "MACH"
[[nodiscard]] std::string column_name(VariableId variable, UnitSystem units);

// An SI value in the deck's units, as the shortest text that reads back to the same double.
[[nodiscard]] std::string format_value(double value_si, Dimension dimension, UnitSystem units);

}  // namespace openpost::output
