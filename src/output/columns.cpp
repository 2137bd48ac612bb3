#include "openpost/output/columns.hpp"

#include <fmt/format.h>

#include <cmath>

namespace openpost::output {

Column dictionary_column(VariableId variable) { return Column{variable, variable_info(variable).dimension, false}; }

std::string column_name(const Column& column, UnitSystem units) {
  const std::string_view name = variable_info(column.variable).name;
  const std::string_view unit = deck_unit(column.dimension, units).symbol;
  if (column.time_integral) return unit.empty() ? fmt::format("{}[s]", name) : fmt::format("{}[{}*s]", name, unit);
  return unit.empty() ? std::string(name) : fmt::format("{}[{}]", name, unit);
}

std::string format_value(double value_si, Dimension dimension, UnitSystem units) {
  const double v = from_si(value_si, dimension, units);
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

}  // namespace openpost::output
