#include "trajectory_outputs.hpp"

#include <fmt/format.h>

#include <optional>

#include "openpost/core/variables.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/scenario/flight_settings.hpp"

namespace openpost::app {
namespace {

// INTG<i> carries the dimension of its integrand INTGV(i) (set in event 1), times seconds.
output::Column column_of(const input::Deck& deck, VariableId variable) {
  const std::optional<std::size_t> integral = user_integral_index(variable);
  if (!integral) return output::dictionary_column(variable);
  const std::optional<VariableId> integrand = deck.phases.front().inputs.variable(input::input_id("INTGV"), *integral + 1);
  return output::Column{variable, integrand ? variable_info(*integrand).dimension : Dimension::dimensionless, true};
}

}  // namespace

std::vector<output::Column> printed_columns(const input::Deck& deck) {
  std::vector<VariableId> variables = scenario::print_columns(deck);
  if (variables.empty())
    for (const char* name : {"TIME", "ALTITO", "GDLAT", "LONG", "VELI", "VELR", "GAMMAR", "AZVELR"})
      variables.push_back(*find_variable(name));
  std::vector<output::Column> columns;
  for (VariableId v : variables) columns.push_back(column_of(deck, v));
  return columns;
}

output::RunSummary summary_of(const input::Deck& deck, const sim::FlightResult& result,
                              const std::vector<output::Column>& columns) {
  output::RunSummary summary;
  summary.status = result.end == sim::FlightEnd::final_event   ? output::RunStatus::done
                   : result.end == sim::FlightEnd::interrupted ? output::RunStatus::interrupted
                                                               : output::RunStatus::aborted;
  summary.reason = result.failure ? fmt::format("{}: {}", result.failure->id, result.reason) : result.reason;
  summary.deck = deck.path;
  summary.overrides = deck.overrides;
  summary.units = deck.units;
  summary.clamped_lookups = result.clamp_counts;
  for (const sim::EventOccurrence& e : result.events) {
    output::EventRecord record{e.number, e.time_s, {}};
    for (const output::Column& c : columns) record.values_si.emplace_back(c, output::printed_value(c, e.values[c.variable]));
    summary.events.push_back(std::move(record));
  }
  return summary;
}

}  // namespace openpost::app
