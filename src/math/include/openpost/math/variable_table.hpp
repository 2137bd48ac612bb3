#pragma once
// A table of dictionary variables: a 1-3 argument table whose arguments, and optionally its MULT
// multiplier, are variables resolved to ids once, and read from the current values when it is
// evaluated. The aerodynamic, engine, trim and heating coefficients (vehicle::CoefficientSum) and
// the steering tables (guidance::TableLaw) are made of these.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "openpost/core/variable_values.hpp"
#include "openpost/math/table.hpp"

namespace openpost::math {

struct VariableTable {
  AnyTable table;                                // its MULT constant inside
  std::vector<VariableId> arguments;             // in table order
  std::optional<VariableId> multiplier_variable;

  // The table at the arguments' current values, times MULT (the constant, and the variable's
  // value when it names one). A NaN argument gives NaN; a table whose OUTSIDE is ERROR throws
  // DiagnosticError out of range. Allocates nothing.
  [[nodiscard]] double evaluate(const VariableValues& values) const;

  // The variables it reads: the arguments, then the multiplier's.
  [[nodiscard]] std::vector<VariableId> reads() const;

  // The table's NAME, and the look-ups it clamped so far (under deck OUTSIDE = 'CLAMP').
  [[nodiscard]] const std::string& name() const { return table_name(table); }
  [[nodiscard]] std::uint64_t clamp_count() const { return math::clamp_count(table); }
};

}  // namespace openpost::math
