#pragma once
// One aerodynamic coefficient as POST forms it (manual Eqs. V-15, V-16): the sum of up to eight
// tables, each times its mnemonic multiplier,
//   C_D = C_D1 M_D1 + C_D2 M_D2 + ... + C_D8 M_D8,
// where each table C_Dk takes one to three dictionary variables (typically ALPHA, BETA, MACH) and
// M_Dk is the table's MULT: a constant times, optionally, the current value of a variable (a
// control deflection, BETA for a C_Y_beta table, ...). POST allows a variable multiplier on seven
// of the eight tables; OpenPOST allows one on each. Argument and multiplier names are resolved to
// VariableIds once, when the sum is built; evaluation reads the values by id.
//
//   Diagnostics diags;
//   auto cd = make_coefficient_sum("CDT", specs, diags);  // nullopt, every problem in diags
//   double value = cd->evaluate(values);                  // the caller has set ALPHA, MACH, ...

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/variable_values.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/math/table.hpp"
#include "openpost/math/variable_table.hpp"

namespace openpost::vehicle {

// "In general, eight tables are allocated to each coefficient" (manual, Aerodynamic Calculations).
inline constexpr std::size_t kMaxCoefficientTables = 8;

// One table of a sum: the table (its MULT constant inside), the variables that are its arguments
// in table order, and the variable its MULT names, if any.
using CoefficientTable = math::VariableTable;

class CoefficientSum;

// Builds the sum of `tables` for the coefficient the deck input `coefficient` (CDT, CLT, CYT, CAT
// or CNT; used in messages) names. Appends every problem to `out` and returns nothing if there is
// any: more than kMaxCoefficientTables tables (AERO_TOO_MANY_TABLES); an invalid table (the math
// domain's TABLE_* messages, among them an ARGS count different from the table's dimension); a
// table without ARGS (AERO_TABLE_ARGUMENTS_MISSING); an argument or multiplier that is not a
// dictionary variable (AERO_TABLE_ARGUMENT_UNKNOWN, AERO_TABLE_MULTIPLIER_UNKNOWN, each with the
// nearest name). No tables give the empty sum, the coefficient 0.
[[nodiscard]] std::optional<CoefficientSum> make_coefficient_sum(std::string_view coefficient,
                                                                 std::span<const math::TableSpec> tables,
                                                                 Diagnostics& out);

class CoefficientSum {
 public:
  CoefficientSum() = default;  // no tables: the coefficient is 0

  // Eq. V-15/V-16 at the current `values`. Allocates nothing. A NaN argument (a variable not yet
  // computed) gives NaN; a table whose OUTSIDE is ERROR throws DiagnosticError out of range.
  [[nodiscard]] double evaluate(const VariableValues& values) const;

  [[nodiscard]] bool empty() const { return tables_.empty(); }
  [[nodiscard]] std::span<const CoefficientTable> tables() const { return tables_; }

  // Adds each table's clamped look-ups (deck OUTSIDE = 'CLAMP') to `counts`, by table name.
  void add_clamp_counts(math::TableClampCounts& counts) const {
    for (const CoefficientTable& t : tables_) math::add_clamp_count(counts, t.name(), t.clamp_count());
  }

 private:
  explicit CoefficientSum(std::vector<CoefficientTable> tables) : tables_(std::move(tables)) {}
  friend std::optional<CoefficientSum> make_coefficient_sum(std::string_view, std::span<const math::TableSpec>,
                                                            Diagnostics&);

  std::vector<CoefficientTable> tables_;
};

}  // namespace openpost::vehicle
