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

// The range an angle is printed in (docs/variables.md, "Angle ranges"): trajectory.csv, the
// events of summary.json and standard output, and the Python package's trajectory show the value
// normalized; the flight itself (steering, event criteria, tables, the search's constraints and
// cost) keeps the continuous value, which a carried steering law can take far past a turn.
enum class PrintedRange {
  as_computed,  // not an angle, or one its computation already puts in its range
  half_turn,    // (-180, 180] deg: the attitude angles and the longitudes
};

[[nodiscard]] PrintedRange printed_range(VariableId variable);

// The variables printed normalized, for the documentation.
[[nodiscard]] std::span<const VariableId> normalized_angles();

// value_si as printed: an angle of a normalized variable (or a peak MAX, MIN of one) brought into
// its range by whole turns; anything else unchanged.
[[nodiscard]] double printed_value(VariableId variable, double value_si);
[[nodiscard]] inline double printed_value(const Column& column, double value_si) {
  return column.time_integral ? value_si : printed_value(column.variable, value_si);
}

// An SI value in the deck's units, as the shortest text that reads back to the same double.
[[nodiscard]] std::string format_value(double value_si, Dimension dimension, UnitSystem units);

}  // namespace openpost::output
