// A dispersed ballistic flight (tests/decks/run/ballistic_footprint_4000.deck: burnout speed,
// flight-path angle and heading dispersed, the speed and the angle correlated) against linear
// covariance propagation: the impact's downrange, crossrange and time have the covariance J S J',
// J their derivatives with respect to the dispersed inputs (central differences of flights), S the
// inputs' covariance. With n = 4000 samples the sample sigma has a relative standard error of
// 1 / sqrt(2 (n - 1)) = 1.1 % and the mean a standard error of sigma / sqrt(n): the test allows 4
// of each (the dispersions are small, 0.1 % of the speed: the second-order terms are far below).
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/montecarlo/runner.hpp"
#include "openpost/montecarlo/sample_flight.hpp"
#include "openpost/montecarlo/statistics.hpp"

namespace openpost::montecarlo {
namespace {

// A deck of tests/decks/run.
input::Deck run_deck(std::string_view name) {
  Diagnostics diagnostics;
  std::optional<input::Deck> deck =
      input::read_deck((std::filesystem::path(OPENPOST_TEST_DECKS_DIR) / "run" / name).string(), diagnostics);
  for (const Diagnostic& d : diagnostics.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!deck) throw std::runtime_error("a test deck does not read");
  return std::move(*deck);
}

TEST(Dispersion, ImpactStatisticsMatchLinearCovariancePropagation) {
  const input::Deck deck = run_deck("ballistic_footprint_4000.deck");
  const input::MonteDefinition m = input::monte_definition(deck);
  ASSERT_EQ(m.sample_count(), 4000u);
  const std::size_t n_in = m.dispersions.size();
  std::vector<double> nominal;
  for (const input::Dispersion& d : m.dispersions) nominal.push_back(d.nominal_si);
  const auto outputs_at = [&](const std::vector<double>& values) {
    const SampleOutcome o = fly_sample(deck, m, SampleInputs{values, std::nullopt}, {});
    EXPECT_EQ(o.status, SampleStatus::done) << o.reason;
    return o.outputs_si;
  };
  const std::vector<double> at_nominal = outputs_at(nominal);
  const std::size_t first = 2, count = 3;  // DWNRNG, CRSRNG, TIME at the impact
  Eigen::MatrixXd jacobian(count, n_in);
  for (std::size_t k = 0; k < n_in; ++k) {
    const double h = 0.1 * m.dispersions[k].sigma_si;
    std::vector<double> plus = nominal, minus = nominal;
    plus[k] += h;
    minus[k] -= h;
    const std::vector<double> up = outputs_at(plus), down = outputs_at(minus);
    for (std::size_t j = 0; j < count; ++j)
      jacobian(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = (up[first + j] - down[first + j]) / (2.0 * h);
  }
  Eigen::MatrixXd input_covariance(n_in, n_in);
  for (std::size_t a = 0; a < n_in; ++a)
    for (std::size_t b = 0; b < n_in; ++b)
      input_covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
          m.correlation[a * n_in + b] * m.dispersions[a].sigma_si * m.dispersions[b].sigma_si;
  const Eigen::MatrixXd output_covariance = jacobian * input_covariance * jacobian.transpose();

  std::map<std::size_t, output::SampleRow> rows;
  std::mutex lock;
  RunOptions options;
  options.on_sample = [&](output::SampleRow row) {
    const std::scoped_lock guard(lock);
    rows.emplace(row.sample, std::move(row));
  };
  ASSERT_TRUE(run_samples(deck, m, options));
  ASSERT_EQ(rows.size(), 4000u);
  std::vector<output::SampleRow> sorted;
  for (auto& [i, row] : rows) sorted.push_back(row);
  const std::vector<std::string> headers = {"GDLAT", "LONG", "DWNRNG", "CRSRNG", "TIME"};
  const output::MonteStatistics s = statistics(m, sorted, headers, deck.units, 6378137.0);
  const double n = 4000.0;
  for (std::size_t j = 0; j < count; ++j) {
    const output::OutputStatistics& o = s.outputs[first + j];
    const double sigma = std::sqrt(output_covariance(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)));
    EXPECT_EQ(o.n, 4000u);
    EXPECT_NEAR(o.sigma / sigma, 1.0, 4.0 / std::sqrt(2.0 * (n - 1.0))) << o.name << ": linear sigma " << sigma;
    EXPECT_NEAR(o.mean, at_nominal[first + j], 4.0 * sigma / std::sqrt(n)) << o.name;
  }
  // The footprint: one ellipse of the impact's latitude and longitude.
  ASSERT_EQ(s.ellipses.size(), 1u);
  EXPECT_GT(s.ellipses[0].semi_major, s.ellipses[0].semi_minor);
}

// RETARG: each sample's own search. The burn that raises a dispersed orbit's apogee to the
// geostationary radius differs from sample to sample, and every sample still meets the target to
// its tolerance (DEPTL = 1 m): the closed loop removes the dispersion the open loop would leave.
TEST(Dispersion, RetargetedSamplesEachMeetTheSearchsTarget) {
  const std::optional<input::Deck> deck = run_deck("transfer_burn_retarget.deck");
  const input::MonteDefinition m = input::monte_definition(*deck);
  ASSERT_TRUE(m.retarget);
  std::vector<output::SampleRow> rows;
  std::mutex lock;
  RunOptions options;
  options.on_sample = [&](output::SampleRow row) {
    const std::scoped_lock guard(lock);
    rows.push_back(std::move(row));
  };
  ASSERT_TRUE(run_samples(*deck, m, options));
  ASSERT_EQ(rows.size(), 20u);
  double least = 1e300, most = 0.0;
  for (const output::SampleRow& row : rows) {
    EXPECT_EQ(row.status, "done") << row.sample << ": " << row.reason;
    EXPECT_GE(row.outputs[0], 35786033.0 - 1.0) << "ALTA at the burn, sample " << row.sample;
    least = std::min(least, row.outputs[1]);
    most = std::max(most, row.outputs[1]);
  }
  EXPECT_GT(most - least, 0.5);  // m/s: each sample's own burn
}

}  // namespace
}  // namespace openpost::montecarlo
