#include "deck_session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <stop_token>

#include "monte_outputs.hpp"
#include "openpost/core/nearest_name.hpp"
#include "openpost/core/text.hpp"
#include "openpost/core/units.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/montecarlo/runner.hpp"
#include "openpost/output/atomic_file.hpp"
#include "openpost/output/output_folder.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/sim/flight.hpp"
#include "openpost/sim/messages.hpp"
#include "run_search.hpp"
#include "run_trajectory.hpp"
#include "trajectory_outputs.hpp"

namespace openpost::app {
namespace {

// The rows of a flight, converted to the deck's units as trajectory.csv writes them.
class RowCollector final : public sim::TrajectoryObserver {
 public:
  RowCollector(const std::vector<output::Column>& columns, UnitSystem units, std::vector<double>& values)
      : columns_(columns), units_(units), values_(values) {}

  void row(const VariableValues& values, std::optional<double> event) override {
    for (const output::Column& c : columns_)
      values_.push_back(from_si(output::printed_value(c, values[c.variable]), c.dimension, units_));
    values_.push_back(event.value_or(std::numeric_limits<double>::quiet_NaN()));
  }

 private:
  const std::vector<output::Column>& columns_;
  UnitSystem units_;
  std::vector<double>& values_;
};

std::string error_text(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics.items())
    if (d.severity == Severity::error) return format_diagnostic(d);
  return "the deck has errors";
}

}  // namespace

DeckSession::DeckSession(std::string text, std::string name) : text_(std::move(text)), name_(std::move(name)) {
  (void)set_overrides({});
}

Diagnostics DeckSession::set_overrides(std::vector<std::string> overrides) {
  Diagnostics read;
  std::optional<input::Deck> deck = input::read_deck_text(text_, name_, read, overrides);
  std::optional<sim::FlightSettings> flight;
  if (deck) flight = scenario::flight_settings(*deck, read);
  const bool accepted = deck && flight && !read.has_errors();
  // The first read is kept whatever it found (check() reports it); a later one only when good.
  if (!accepted && deck_) return read;
  overrides_ = std::move(overrides);
  diagnostics_ = read;
  deck_ = accepted ? std::move(deck) : std::nullopt;
  flight_ = accepted ? std::move(flight) : std::nullopt;
  return accepted ? Diagnostics{} : read;
}

void DeckSession::require_ok() const {
  if (!ok()) throw std::invalid_argument(fmt::format("{}: the deck has errors: {}", name_, error_text(diagnostics_)));
}

const input::InputSet* DeckSession::group_of(const std::string& name, double event, input::InputId& id) const {
  require_ok();
  const std::string upper = to_upper(name);
  if (const std::optional<input::InputId> found = input::find_input(input::GroupKind::gendat, upper)) {
    id = *found;
    const input::Phase* phase = deck_->find_phase(event);
    if (!phase) throw std::invalid_argument(fmt::format("{}: the deck has no $GENDAT of event {}", name_, event));
    return &phase->inputs;
  }
  for (const auto& [group, set] : {std::pair{input::GroupKind::search, &deck_->search}, {input::GroupKind::monte, &deck_->monte}})
    if (const std::optional<input::InputId> found = input::find_input(group, upper)) {
      id = *found;
      if (!*set) throw std::invalid_argument(fmt::format("{}: {} is a {} input, and the deck has no {}", name_, upper,
                                                         input::group_label(group), input::group_label(group)));
      return &**set;
    }
  std::vector<std::string_view> names = input::input_names(input::GroupKind::gendat);
  for (const input::GroupKind g : {input::GroupKind::search, input::GroupKind::monte})
    for (std::string_view n : input::input_names(g)) names.push_back(n);
  const auto near = nearest_name(upper, names);
  throw std::invalid_argument(fmt::format("no input named '{}'{}", name, near ? fmt::format("; did you mean '{}'?", *near) : ""));
}

std::vector<std::optional<input::Scalar>> DeckSession::get(const std::string& name, double event) const {
  input::InputId id{};
  const input::InputSet* set = group_of(name, event, id);
  const input::InputSpec& spec = input::input_spec(id);
  const std::size_t count = std::max<std::size_t>(set->element_count(id), spec.is_array() ? 0 : 1);
  std::vector<std::optional<input::Scalar>> elements;
  for (std::size_t i = 1; i <= count; ++i) {
    const input::Scalar* given = set->element(id, i);
    std::optional<input::Scalar> value = given ? std::optional(*given) : input::catalog_default(id);
    if (value && std::holds_alternative<double>(*value))
      value = from_si(std::get<double>(*value), set->dimension_of(id, i), deck_->units);
    elements.push_back(std::move(value));
  }
  return elements;
}

bool DeckSession::is_array(const std::string& name) const {
  input::InputId id{};
  (void)group_of(name, 1.0, id);
  return input::input_spec(id).is_array();
}

TrajectoryRows DeckSession::fly() const {
  require_ok();
  std::optional<input::Deck> guess;
  std::optional<sim::FlightSettings> guess_flight;
  if (deck_->search) {  // the first guess (its U), as `openpost run --nominal`
    guess = input::first_guess(*deck_, input::search_definition(*deck_));
    Diagnostics problems;
    guess_flight = scenario::flight_settings(*guess, problems);
    if (!guess_flight)
      throw std::invalid_argument(fmt::format("the first guess's trajectory cannot be set up: {}",
                                              sim::messages::first_error_text(problems)));
  }
  const input::Deck& deck = guess ? *guess : *deck_;
  const std::vector<output::Column> columns = printed_columns(deck);
  TrajectoryRows rows;
  for (const output::Column& c : columns) rows.headers.push_back(output::column_name(c, deck.units));
  rows.headers.emplace_back("EVENT");
  RowCollector collector(columns, deck.units, rows.values);
  const sim::FlightResult result = sim::fly(guess_flight ? *guess_flight : *flight_, &collector, {});
  rows.summary_json = output::summary_json(summary_of(deck, result, columns));
  return rows;
}

int DeckSession::run_into(const std::string& folder, bool search, std::size_t threads) const {
  require_ok();
  output::OutputFolder out(folder);
  const std::stop_source never;
  const int status = search ? run_search(*deck_, out, threads, never.get_token())
                            : run_nominal(*deck_, *flight_, out, never.get_token());
  out.publish();
  return status;
}

std::vector<std::string> DeckSession::monte_share(std::size_t rank, std::size_t ranks, std::size_t threads) const {
  require_ok();
  if (!deck_->monte) throw std::invalid_argument(fmt::format("{}: the deck has no $MONTE", name_));
  const input::MonteDefinition definition = input::monte_definition(*deck_);
  std::vector<std::string> lines;
  montecarlo::RunOptions options;
  options.threads = threads;
  options.rank = rank;
  options.ranks = ranks;
  options.on_sample = [&](const output::SampleRow& row) { lines.push_back(output::samples_csv_line(row)); };
  (void)montecarlo::run_samples(*deck_, definition, options);
  return lines;
}

MonteTexts DeckSession::monte_finish(const std::vector<std::string>& lines, const std::optional<std::string>& folder) const {
  require_ok();
  if (!deck_->monte) throw std::invalid_argument(fmt::format("{}: the deck has no $MONTE", name_));
  const input::MonteDefinition definition = input::monte_definition(*deck_);
  const MonteColumns columns = monte_columns(*deck_, definition);
  std::map<std::size_t, output::SampleRow> by_sample;
  for (const std::string& line : lines) {
    std::string_view text = line;
    if (text.ends_with('\n')) text.remove_suffix(1);
    std::optional<output::SampleRow> row = output::parse_samples_csv_line(text, columns.inputs.size(), columns.outputs.size());
    if (!row) throw std::invalid_argument(fmt::format("not a samples.csv line of this deck: {}", line));
    by_sample.emplace(row->sample, std::move(*row));
  }
  std::vector<output::SampleRow> rows;
  for (auto& [sample, row] : by_sample) rows.push_back(std::move(row));
  MonteTexts texts{columns.header, {}, {}};
  for (const output::SampleRow& row : rows) texts.samples_csv += output::samples_csv_line(row);
  const MonteReport report = monte_report(*deck_, definition, columns, rows,
                                                    flight_->phases.front().model.planet.equatorial_radius_m,
                                                    rows.size() == definition.sample_count());
  texts.statistics_json = report.statistics_json;
  texts.summary_json = report.summary_json;
  if (folder) {
    output::OutputFolder out(*folder);
    output::write_file_atomically(out.staged("samples.csv"), texts.samples_csv);
    output::write_file_atomically(out.staged("statistics.json"), texts.statistics_json);
    output::write_file_atomically(out.staged("summary.json"), texts.summary_json);
    out.publish();
  }
  return texts;
}

}  // namespace openpost::app
