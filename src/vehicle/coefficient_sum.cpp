#include "openpost/vehicle/coefficient_sum.hpp"

#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "openpost/core/nearest_name.hpp"
#include "openpost/vehicle/messages.hpp"

namespace openpost::vehicle {

namespace {

// Problems of the tables of one coefficient, each located at its table's definition.
class SumReport {
 public:
  SumReport(std::string_view coefficient, Diagnostics& out) : coefficient_(coefficient), out_(out) {}

  void add(Diagnostic d, const math::TableSpec& spec, std::size_t index, std::string_view item,
           std::string expected, std::string suggestion = {}) {
    d.loc = spec.loc;
    d.key_path = item.empty() ? fmt::format("{}({}) = '{}'", coefficient_, index + 1, spec.name)
                              : fmt::format("{}({}) / $TABLE '{}' / {}", coefficient_, index + 1, spec.name, item);
    d.expected = std::move(expected);
    d.suggestion = std::move(suggestion);
    out_.add(std::move(d));
  }

  // The dictionary variable `name`, or a diagnostic made from `spec` with the nearest name.
  std::optional<VariableId> resolve(std::string_view name, const MessageSpec& unknown, const math::TableSpec& table,
                                    std::size_t index, std::string_view item) {
    if (const std::optional<VariableId> id = find_variable(name)) return id;
    const std::optional<std::string> near = nearest_name(name, variable_names());
    add(make_diagnostic(unknown, coefficient_, index + 1, table.name, name), table, index, item,
        "a variable of the dictionary (openpost vars)",
        near ? fmt::format("did you mean '{}'?", *near) : std::string());
    return std::nullopt;
  }

  [[nodiscard]] std::string_view coefficient() const { return coefficient_; }

 private:
  std::string_view coefficient_;
  Diagnostics& out_;
};

// The table at `index` of the sum, or nothing with its problems appended.
std::optional<CoefficientTable> make_entry(const math::TableSpec& spec, std::size_t index, SumReport& report,
                                           Diagnostics& out) {
  std::optional<math::AnyTable> table = math::make_any_table(spec, out);
  bool clean = table.has_value();
  if (spec.argument_names.empty()) {
    // A mismatched non-empty ARGS is the math domain's TABLE_ARGUMENT_NAMES_MISMATCH.
    report.add(make_diagnostic(messages::aero_table_arguments_missing, report.coefficient(), index + 1, spec.name,
                               spec.breakpoints.size()),
               spec, index, "ARGS", "one dictionary variable per breakpoint list, e.g. ARGS = 'MACH'");
    clean = false;
  }
  std::vector<VariableId> arguments;
  for (std::size_t k = 0; k < spec.argument_names.size(); ++k) {
    const auto id = report.resolve(spec.argument_names[k], messages::aero_table_argument_unknown, spec, index,
                                   fmt::format("ARGS({})", k + 1));
    if (id) arguments.push_back(*id);
    clean = clean && id.has_value();
  }
  std::optional<VariableId> multiplier;
  if (!spec.multiplier.variable.empty()) {
    multiplier = report.resolve(spec.multiplier.variable, messages::aero_table_multiplier_unknown, spec, index, "MULT");
    clean = clean && multiplier.has_value();
  }
  if (!clean) return std::nullopt;
  return CoefficientTable{std::move(*table), std::move(arguments), multiplier};
}

}  // namespace

std::optional<CoefficientSum> make_coefficient_sum(std::string_view coefficient,
                                                   std::span<const math::TableSpec> tables, Diagnostics& out) {
  SumReport report(coefficient, out);
  bool clean = true;
  if (tables.size() > kMaxCoefficientTables) {
    report.add(make_diagnostic(messages::aero_too_many_tables, coefficient, tables.size(), kMaxCoefficientTables),
               tables[kMaxCoefficientTables], kMaxCoefficientTables, "",
               fmt::format("at most {} tables", kMaxCoefficientTables));
    clean = false;
  }
  std::vector<CoefficientTable> entries;
  entries.reserve(tables.size());
  for (std::size_t i = 0; i < tables.size(); ++i) {
    std::optional<CoefficientTable> entry = make_entry(tables[i], i, report, out);
    if (entry) entries.push_back(std::move(*entry));
    clean = clean && entry.has_value();
  }
  if (!clean) return std::nullopt;
  return CoefficientSum(std::move(entries));
}

double CoefficientSum::evaluate(const VariableValues& values) const {
  double sum = 0.0;  // Eqs. V-15, V-16
  for (const CoefficientTable& entry : tables_) sum += entry.evaluate(values);
  return sum;
}

}  // namespace openpost::vehicle
