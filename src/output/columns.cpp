#include "openpost/output/columns.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "openpost/core/deck_variables.hpp"
#include "openpost/math/angles.hpp"

namespace openpost::output {
namespace {

// The angles a steering law commands unwrapped (a carried polynomial runs on through a long
// coast), and the longitudes.
constexpr std::array kHalfTurnAngles{
    variable_id("ALPHA"), variable_id("BETA"),  variable_id("BNKANG"), variable_id("ALPHAI"), variable_id("BETAI"),
    variable_id("BNKANI"), variable_id("ROLI"), variable_id("YAWI"),   variable_id("PITI"),   variable_id("YAWR"),
    variable_id("PITR"),   variable_id("ROLR"), variable_id("LONG"),   variable_id("LONGT"),  variable_id("LONIMP")};

}  // namespace

PrintedRange printed_range(VariableId variable) {
  if (const std::optional<PeakDefinition> peak = peak_definition(variable))
    return peak->is_time() ? PrintedRange::as_computed : printed_range(peak->of);
  return std::ranges::find(kHalfTurnAngles, variable) != kHalfTurnAngles.end() ? PrintedRange::half_turn
                                                                               : PrintedRange::as_computed;
}

std::span<const VariableId> normalized_angles() { return kHalfTurnAngles; }

double printed_value(VariableId variable, double value_si) {
  return printed_range(variable) == PrintedRange::half_turn ? math::wrap_pi(value_si) : value_si;
}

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
