#pragma once
// Output columns: a dictionary variable shown in the deck's units, headed `NAME[unit]`
// (dimensionless: `NAME`), DECK.md section 5.

#include <span>
#include <string>
#include <vector>

#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"

namespace openpost::output {

// One output column: a variable and the dimension its values carry. For a user integral (INTG1
// ...) that is the integrand's, and the values are its integral over time: unit "<unit>*s".
struct Column {
  VariableId variable{};
  Dimension dimension = Dimension::dimensionless;
  bool time_integral = false;
};

// The column of a dictionary variable, in the dimension the dictionary gives it.
[[nodiscard]] Column dictionary_column(VariableId variable);

// "ALTITO[ft]", "MACH", "INTG1[lbf/ft^2*s]"
[[nodiscard]] std::string column_name(const Column& column, UnitSystem units);
[[nodiscard]] inline std::string column_name(VariableId variable, UnitSystem units) {
  return column_name(dictionary_column(variable), units);
}

// An SI value in the deck's units, as the shortest text that reads back to the same double.
[[nodiscard]] std::string format_value(double value_si, Dimension dimension, UnitSystem units);

}  // namespace openpost::output
