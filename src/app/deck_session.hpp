#pragma once
// A deck held in memory, as the Python package drives it (python/openpost/deck.py): its text, the
// inputs changed by a program (as `--set` overrides: input/overrides.hpp, so a bad value is a
// deck error located in its own text), and the deck read with them, with its flight settings and
// every diagnostic; flown in memory, into an output folder as `openpost run`, or a Monte Carlo
// run's share at a time.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/output/samples_csv.hpp"
#include "openpost/sim/flight_settings.hpp"

namespace openpost::app {

// A flown trajectory in memory: trajectory.csv's headers and rows (deck units; EVENT NaN on
// rows that are not events), and summary.json's text.
struct TrajectoryRows {
  std::vector<std::string> headers;
  std::vector<double> values;  // row-major, rows x headers.size()
  std::string summary_json;
};

// A Monte Carlo run's files: samples.csv, statistics.json and summary.json.
struct MonteTexts {
  std::string samples_csv, statistics_json, summary_json;
};

class DeckSession {
 public:
  // `name`: the deck's path (messages and summary.json's "deck").
  DeckSession(std::string text, std::string name);

  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::vector<std::string>& overrides() const { return overrides_; }
  [[nodiscard]] const Diagnostics& diagnostics() const { return diagnostics_; }
  [[nodiscard]] bool ok() const { return flight_.has_value(); }

  // Reads the deck again with these overrides; on an error keeps the previous ones and returns
  // the new read's diagnostics (empty: accepted).
  [[nodiscard]] Diagnostics set_overrides(std::vector<std::string> overrides);

  // An input's elements in the deck's units: of the $GENDAT of `event`, or of the $SEARCH or
  // $MONTE group for theirs. std::invalid_argument naming the nearest input when unknown.
  [[nodiscard]] std::vector<std::optional<input::Scalar>> get(const std::string& name, double event) const;
  [[nodiscard]] bool is_array(const std::string& name) const;  // an input of several elements

  // Flies the deck's trajectory (a $SEARCH deck's first guess unless `searched`), in memory.
  [[nodiscard]] TrajectoryRows fly() const;
  // `openpost run` into `folder` (a trajectory, or with `search` the $SEARCH): the exit status.
  [[nodiscard]] int run_into(const std::string& folder, bool search, std::size_t threads) const;

  // A Monte Carlo run's share: the samples i with i mod ranks == rank, as samples.csv lines.
  [[nodiscard]] std::vector<std::string> monte_share(std::size_t rank, std::size_t ranks, std::size_t threads) const;
  // The files of the rows of every share (written into `folder` when given, as `openpost run` would).
  [[nodiscard]] MonteTexts monte_finish(const std::vector<std::string>& lines, const std::optional<std::string>& folder) const;

 private:
  void require_ok() const;
  [[nodiscard]] const input::InputSet* group_of(const std::string& name, double event, input::InputId& id) const;

  std::string text_, name_;
  std::vector<std::string> overrides_;
  Diagnostics diagnostics_;
  std::optional<input::Deck> deck_;
  std::optional<sim::FlightSettings> flight_;
};

}  // namespace openpost::app
