#include "run_trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <span>
#include <string_view>
#include <cstdio>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "console.hpp"
#include "openpost/atmosphere/factory.hpp"
#include "openpost/core/units.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/output/atomic_file.hpp"
#include "openpost/output/columns.hpp"
#include "openpost/output/run_summary.hpp"
#include "openpost/output/trajectory_csv.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/sim/flight.hpp"
#include "openpost/sim/messages.hpp"
#include "trajectory_outputs.hpp"

namespace openpost::app {
namespace {

// Whether a clamp count's name is an atmosphere model's (its floor, ATMOUT) rather than a table's.
bool is_atmosphere_name(std::string_view name) {
  const std::span<const std::string_view> models = atmosphere::atmosphere_names();
  return std::find(models.begin(), models.end(), name) != models.end();
}

class CsvRows final : public sim::TrajectoryObserver {
 public:
  CsvRows(const std::filesystem::path& path, std::vector<output::Column> columns, UnitSystem units)
      : csv_(path, columns, units), columns_(std::move(columns)), row_(columns_.size()) {}

  void row(const VariableValues& values, std::optional<double> event) override {
    for (std::size_t i = 0; i < columns_.size(); ++i)
      row_[i] = output::printed_value(columns_[i], values[columns_[i].variable]);
    csv_.add_row(row_, event);
  }
  void commit() { csv_.commit(); }

 private:
  output::TrajectoryCsv csv_;
  std::vector<output::Column> columns_;
  std::vector<double> row_;
};

// The readable event table of standard output: event, time, and the print variables.
void print_event_table(const sim::FlightResult& result, const std::vector<output::Column>& columns, UnitSystem units) {
  std::string header = fmt::format("{:>10} {:>16}", "event", "time[s]");
  for (const output::Column& c : columns) header += fmt::format(" {:>18}", output::column_name(c, units));
  say("{}\n", header);
  for (const sim::EventOccurrence& e : result.events) {
    std::string line = fmt::format("{:>10} {:>16.6f}", e.number, e.time_s);
    for (const output::Column& c : columns)
      line += fmt::format(" {:>18.10g}", from_si(output::printed_value(c, e.values[c.variable]), c.dimension, units));
    say("{}\n", line);
  }
}

}  // namespace

int run_nominal(const input::Deck& deck, const sim::FlightSettings& flight, const output::OutputFolder& folder,
                const std::stop_token& stop) {
  if (!deck.search) return run_trajectory(deck, flight, folder, stop);
  const input::Deck guess = input::first_guess(deck, input::search_definition(deck));
  Diagnostics problems;
  const std::optional<sim::FlightSettings> settings = scenario::flight_settings(guess, problems);
  if (!settings) {
    say(stderr, "the first guess's trajectory cannot be set up: {}\n", sim::messages::first_error_text(problems));
    return kExitAborted;
  }
  say("the first guess of the search (not searched)\n");
  return run_trajectory(guess, *settings, folder, stop);
}

std::optional<std::filesystem::path> default_output_dir(const std::filesystem::path& deck_path) {
  std::filesystem::path dir = deck_path;
  dir.replace_extension();
  const std::filesystem::path name = dir.filename();
  if (name.empty() || name == "." || name == "..") return std::nullopt;
  return dir;
}

int run_trajectory(const input::Deck& deck, const sim::FlightSettings& flight, const output::OutputFolder& folder,
                   const std::stop_token& stop, const std::optional<output::SearchRecord>& search) {
  const std::vector<output::Column> columns = printed_columns(deck);
  CsvRows rows(folder.staged("trajectory.csv"), columns, deck.units);
  // On a long run, where the trajectory is, every few seconds (standard error).
  sim::FlightOptions options;
  options.stop = stop;
  ProgressClock clock;
  options.progress = [&](double time_s, double phase_event) {
    if (!clock.due()) return;
    say(stderr, "  ... t = {:.3f} s, in the phase of event {}\n", time_s, phase_event);
  };
  const sim::FlightResult result = sim::fly(flight, &rows, options);
  rows.commit();
  output::RunSummary summary = summary_of(deck, result, columns);
  summary.search = search;
  if (search && search->interrupted) summary.status = output::RunStatus::interrupted;
  if (search && !search->converged && summary.status == output::RunStatus::done)
    summary.status = output::RunStatus::not_converged;
  output::write_file_atomically(folder.staged("summary.json"), output::summary_json(summary));

  print_event_table(result, columns, deck.units);
  // Data used outside its range (STYLE.md P9): each table and atmosphere floor that clamped, once.
  for (const math::TableClampCount& c : result.clamp_counts)
    say(stderr, "warning: {} '{}' was asked outside its range {} time(s) and held its end value ({}){}\n",
               is_atmosphere_name(c.table) ? "atmosphere" : "table", c.table, c.count,
               is_atmosphere_name(c.table) ? "ATMOUT = 'CLAMP'" : "OUTSIDE = 'CLAMP'",
               search ? ": the search's result used clamped data" : "");
  const bool done = result.end == sim::FlightEnd::final_event;
  const bool interrupted = result.end == sim::FlightEnd::interrupted;
  say(done ? stdout : stderr, "{}{}\n", done || interrupted ? "" : "trajectory aborted: ", result.reason);
  say("{} steps ({} more while locating events)\n", result.steps, result.trial_steps);
  if (interrupted) return kExitInterrupted;
  if (!done) return kExitAborted;
  if (search && search->interrupted) return kExitInterrupted;
  return search && !search->converged ? kExitNotConverged : kExitDone;
}

}  // namespace openpost::app
