#include "monte_outputs.hpp"

#include <fmt/format.h>

#include <optional>
#include <string_view>

#include "openpost/core/units.hpp"
#include "openpost/core/variables.hpp"
#include "openpost/montecarlo/statistics.hpp"
#include "openpost/output/run_summary.hpp"
#include "openpost/output/statistics_json.hpp"

namespace openpost::app {
namespace {

std::string sample_header(std::string_view name, std::optional<double> event, std::string_view unit) {
  const std::string at = event ? fmt::format("@{}", *event) : std::string();
  return unit.empty() ? fmt::format("{}{}", name, at) : fmt::format("{}{}[{}]", name, at, unit);
}

}  // namespace

MonteColumns monte_columns(const input::Deck& deck, const input::MonteDefinition& definition) {
  MonteColumns columns;
  for (const input::Dispersion& d : definition.dispersions) columns.inputs.push_back(sample_header(d.name, d.event, d.unit));
  for (const input::MonteOutput& o : definition.outputs)
    columns.outputs.push_back(sample_header(variable_info(o.variable).name, o.event,
                                            deck_unit(variable_info(o.variable).dimension, deck.units).symbol));
  columns.header = output::samples_csv_header(columns.inputs, columns.outputs);
  return columns;
}

MonteReport monte_report(const input::Deck& deck, const input::MonteDefinition& definition,
                         const MonteColumns& columns, std::span<const output::SampleRow> rows, double planet_radius_m,
                         bool complete) {
  const output::MonteStatistics stats =
      montecarlo::statistics(definition, rows, columns.outputs, deck.units, planet_radius_m);
  std::string counts;
  for (const auto& [status, n] : stats.statuses)
    if (n > 0) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, status);
  output::RunSummary summary;
  summary.status = complete ? output::RunStatus::done : output::RunStatus::interrupted;
  summary.reason = fmt::format("{} of {} samples flown{}: {}", rows.size(), definition.sample_count(),
                               complete ? "" : " (interrupted: --resume flies the rest)", counts.empty() ? "none" : counts);
  summary.deck = deck.path;
  summary.overrides = deck.overrides;
  summary.units = deck.units;
  return {output::statistics_json(stats), output::summary_json(summary), summary.reason};
}

}  // namespace openpost::app
