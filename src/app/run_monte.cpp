#include "run_monte.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "console.hpp"
#include "monte_outputs.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/montecarlo/runner.hpp"
#include "openpost/output/atomic_file.hpp"
#include "openpost/output/samples_csv.hpp"

namespace openpost::app {

namespace {

constexpr std::string_view kJournal = "samples.journal.csv";
// Broadcast by rank 0 instead of the finished samples when it has no output folder.
constexpr std::size_t kNoRun = static_cast<std::size_t>(-1);

// The rows a run into this folder finished: the journal a killed run left in the staging
// folder, else the samples.csv an interrupted run published. Refused when its columns are not
// this deck's.
std::map<std::size_t, output::SampleRow> finished_rows(const output::OutputFolder& folder, const std::string& columns,
                                                       std::size_t inputs, std::size_t outputs) {
  std::map<std::size_t, output::SampleRow> rows;
  const std::filesystem::path journal = folder.staged(kJournal), published = folder.path() / "samples.csv";
  const std::filesystem::path& source = std::filesystem::exists(journal) ? journal : published;
  std::ifstream in(source);
  if (!in) return rows;
  std::string line;
  std::getline(in, line);
  if (line + "\n" != columns)
    throw std::runtime_error(fmt::format("--resume: {} holds the samples of another $MONTE (its columns differ); "
                                         "run without --resume to start again",
                                         source.string()));
  while (std::getline(in, line))
    if (std::optional<output::SampleRow> row = output::parse_samples_csv_line(line, inputs, outputs))
      rows.emplace(row->sample, std::move(*row));  // a line a kill cut short is not one
  return rows;
}

// Where the samples are, every 2 s on standard error.
class MonteProgress {
 public:
  MonteProgress(std::size_t total, std::size_t already) : total_(total), already_(already) {}
  void sample_done(bool failed) {
    ++done_;
    failed_ += failed ? 1 : 0;
    if (!clock_.due(already_ + done_ == total_)) return;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = static_cast<double>(done_) / std::max(seconds, 1e-9);
    say(stderr, "  ... {}/{} samples ({} not done), {:.1f} samples/s, about {:.0f} s left\n", already_ + done_, total_,
        failed_, rate, static_cast<double>(total_ - already_ - done_) / std::max(rate, 1e-9));
  }

 private:
  std::size_t total_, already_, done_ = 0, failed_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  ProgressClock clock_;
};

}  // namespace

int run_monte(const input::Deck& deck, const sim::FlightSettings& nominal, const output::OutputFolder& folder,
              Ranks& ranks, std::size_t threads, const std::stop_token& stop, bool resume) {
  const input::MonteDefinition definition = input::monte_definition(deck);
  const MonteColumns monte = monte_columns(deck, definition);
  const std::vector<std::string>& input_headers = monte.inputs;
  const std::vector<std::string>& output_headers = monte.outputs;
  const std::string& columns = monte.header;

  std::map<std::size_t, output::SampleRow> rows;
  try {
    if (resume) rows = finished_rows(folder, columns, input_headers.size(), output_headers.size());
    // The journal: every finished row, appended as it comes (a killed run keeps them all).
    output::AtomicFile rewritten(folder.staged(kJournal));
    rewritten.write(columns);
    for (const auto& [sample, row] : rows) rewritten.write(output::samples_csv_line(row));
    rewritten.commit();
  } catch (...) {
    cancel_monte_shares(ranks);  // the other ranks wait for the samples to fly
    throw;
  }
  std::ofstream journal(folder.staged(kJournal), std::ios::app | std::ios::binary);

  const std::size_t total = definition.sample_count();
  std::vector<std::size_t> finished;
  for (const auto& [sample, row] : rows) finished.push_back(sample);
  ranks.broadcast(finished);
  say("monte carlo: {} samples of {} dispersed input(s), {} output(s){}{}{}\n", total, definition.dispersions.size(),
      definition.outputs.size(), definition.retarget ? ", the $SEARCH re-run for each" : "",
      ranks.size() > 1 ? fmt::format(", on {} MPI ranks", ranks.size()) : "",
      rows.empty() ? "" : fmt::format("; {} already flown (--resume)", rows.size()));
  MonteProgress progress(total, rows.size());
  const std::size_t kept = rows.size();
  montecarlo::RunOptions options;
  options.threads = threads;
  options.stop = stop;
  options.already_done = [&](std::size_t sample) { return sample < total && rows.contains(sample); };
  const auto keep = [&](output::SampleRow row) {
    journal << output::samples_csv_line(row) << std::flush;
    progress.sample_done(row.status != "done");
    rows.emplace(row.sample, std::move(row));
  };
  // The other ranks' rows, as samples.csv lines.
  const auto take = [&](const std::string& line) {
    if (std::optional<output::SampleRow> row = output::parse_samples_csv_line(
            std::string_view(line).substr(0, line.size() - 1), input_headers.size(), output_headers.size()))
      keep(std::move(*row));
  };
  options.ranks = ranks.size();
  options.on_sample = [&](output::SampleRow row) {
    keep(std::move(row));
    ranks.receive_rows(take, false);
  };
  const bool own_complete = montecarlo::run_samples(deck, definition, options);
  ranks.receive_rows(take, true);
  const bool complete = own_complete && !stop.stop_requested() && rows.size() == total;
  journal.close();
  if (!journal) throw std::runtime_error(fmt::format("writing {} failed (disk full?)", folder.staged(kJournal).string()));

  std::vector<output::SampleRow> sorted;
  for (auto& [sample, row] : rows) sorted.push_back(std::move(row));
  output::AtomicFile samples(folder.staged("samples.csv"));
  samples.write(columns);
  for (const output::SampleRow& row : sorted) samples.write(output::samples_csv_line(row));
  samples.commit();
  const MonteReport report = monte_report(deck, definition, monte, sorted,
                                          nominal.phases.front().model.planet.equatorial_radius_m, complete);
  output::write_file_atomically(folder.staged("statistics.json"), report.statistics_json);
  std::filesystem::remove(folder.staged(kJournal));
  output::write_file_atomically(folder.staged("summary.json"), report.summary_json);
  say("{} ({} this run)\n", report.reason, sorted.size() - kept);
  return complete ? kExitDone : kExitInterrupted;
}

int run_monte_share(const input::Deck& deck, Ranks& ranks, std::size_t threads, const std::stop_token& stop) {
  std::vector<std::size_t> finished;
  ranks.broadcast(finished);
  if (finished.size() == 1 && finished.front() == kNoRun) return kExitUsage;
  const std::set<std::size_t> done(finished.begin(), finished.end());
  const input::MonteDefinition definition = input::monte_definition(deck);
  montecarlo::RunOptions options;
  options.threads = threads;
  options.stop = stop;
  options.rank = ranks.rank();
  options.ranks = ranks.size();
  options.already_done = [&](std::size_t sample) { return done.contains(sample); };
  options.on_sample = [&](const output::SampleRow& row) { ranks.send_row(output::samples_csv_line(row)); };
  const bool complete = montecarlo::run_samples(deck, definition, options);
  ranks.send_done();
  return complete ? kExitDone : kExitInterrupted;
}

void cancel_monte_shares(const Ranks& ranks) {
  std::vector<std::size_t> no_run{kNoRun};
  ranks.broadcast(no_run);
}

}  // namespace openpost::app
