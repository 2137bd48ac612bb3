#include "openpost/output/columns.hpp"

#include <fmt/format.h>

#include <cmath>

namespace openpost::output {

std::string column_name(VariableId variable, UnitSystem units) {
  const VariableInfo& v = variable_info(variable);
  const std::string_view unit = deck_unit(v.dimension, units).symbol;
  return unit.empty() ? std::string(v.name) : fmt::format("{}[{}]", v.name, unit);
}

std::string format_value(double value_si, Dimension dimension, UnitSystem units) {
  const double v = from_si(value_si, dimension, units);
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

}  // namespace openpost::output
