// DeckSession (app/deck_session.hpp): a deck in memory, changed by overrides, flown in memory and
// shared out as Monte Carlo runs. Expected values: closed forms (a circular orbit) and the
// session's own single-process run (the shares must give the same samples).

#include "deck_session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace openpost::app {
namespace {

constexpr double kMu = 3.986004418e14;  // m^3/s^2, as the deck gives it
constexpr double kRadius = 6378137.0;   // m: RE = RP, a sphere

// A 300 km circle about a non-rotating point mass, flown 5000 s at RK8 DT = 10 s.
const std::string kCircle = R"(
$GENDAT
  PLANET = 'SPHERE', RE = 6378137.0, RP = 6378137.0, MU = 3.986004418E14, OMEGA = 0.0, GRAV = 'POINT',
  ATMOS = 'NONE', ALTP = 300000.0, ALTA = 300000.0, INC = 28.5, TRUAN = 0.0, WGTSG = 1000.0,
  INTEG = 'RK8', DT = 10.0, FESN = 2, PRNT = 'TIME', 'ALTITO', 'VELI', PRNC = 500.0,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 5000.0 $END
)";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DeckSession, FliesACircularOrbitInMemoryInTheDecksUnits) {
  const DeckSession session(kCircle, "circle.deck");
  ASSERT_TRUE(session.ok());
  const TrajectoryRows rows = session.fly();
  ASSERT_EQ(rows.headers, (std::vector<std::string>{"TIME[s]", "ALTITO[m]", "VELI[m/s]", "EVENT"}));
  ASSERT_EQ(rows.values.size() % 4, 0u);
  const std::size_t count = rows.values.size() / 4;
  ASSERT_EQ(count, 11u);  // 0, 500, ..., 5000 s: the final event at 5000 s is the last print row
  const double circular_speed = std::sqrt(kMu / (kRadius + 300000.0));
  for (std::size_t i = 0; i < count; ++i) {
    // RK8 at 10 s holds a circle to far below a millimetre over 5000 s (n dt = 0.011 rad).
    EXPECT_NEAR(rows.values[i * 4 + 1], 300000.0, 1e-3) << "row " << i;
    EXPECT_NEAR(rows.values[i * 4 + 2], circular_speed, 1e-6) << "row " << i;
  }
  EXPECT_EQ(rows.values[3], 1.0);           // the first row is event 1
  EXPECT_TRUE(std::isnan(rows.values[7]));  // a print row is no event
  EXPECT_NE(rows.summary_json.find("\"status\": \"done\""), std::string::npos);
}

TEST(DeckSession, AnOverrideChangesTheFlightAndARefusedOneKeepsThePrevious) {
  DeckSession session(kCircle, "circle.deck");
  EXPECT_TRUE(session.set_overrides({"ALTA=500000.0", "ALTP=500000.0", "VALUE@2=1000.0"}).empty());
  const TrajectoryRows rows = session.fly();
  EXPECT_EQ(rows.values[rows.values.size() - 4], 1000.0);  // the final event at 1000 s
  EXPECT_NEAR(rows.values[2], std::sqrt(kMu / (kRadius + 500000.0)), 1e-9);
  const auto a = session.get("ALTA", 1.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(std::get<double>(*a[0]), 500000.0);

  const Diagnostics refused = session.set_overrides({"DT=-1"});
  ASSERT_TRUE(refused.has_errors());
  EXPECT_EQ(refused.items().front().id, "OUT_OF_RANGE");
  EXPECT_EQ(refused.items().front().loc.file, "--set 'DT=-1'");
  EXPECT_TRUE(session.ok());
  EXPECT_EQ(session.overrides().size(), 3u);  // the accepted ones stay
  EXPECT_THROW((void)session.get("ALTTIO", 1.0), std::invalid_argument);
}

TEST(DeckSession, ADeckWithErrorsIsReportedNotFlown) {
  const DeckSession session("$GENDAT ALTIT = 1.0 $END\n", "bad.deck");
  EXPECT_FALSE(session.ok());
  EXPECT_TRUE(session.diagnostics().has_errors());
  EXPECT_THROW((void)session.fly(), std::invalid_argument);
}

TEST(DeckSession, MonteCarloSharesGiveTheSamplesOfOneRun) {
  DeckSession session(read_file(OPENPOST_EXAMPLES_DIR "/ballistic_dispersion.deck"), "ballistic_dispersion.deck");
  ASSERT_TRUE(session.set_overrides({"NSAMP=12"}).empty());
  std::vector<std::string> whole = session.monte_share(0, 1, 1);
  std::vector<std::string> shared = session.monte_share(1, 3, 1);
  for (std::size_t rank : {0u, 2u})
    for (std::string& line : session.monte_share(rank, 3, 1)) shared.push_back(std::move(line));
  ASSERT_EQ(whole.size(), 12u);
  std::ranges::sort(whole);
  std::ranges::sort(shared);
  EXPECT_EQ(shared, whole);
  const MonteTexts one = session.monte_finish(whole, std::nullopt);
  const MonteTexts three = session.monte_finish(shared, std::nullopt);
  EXPECT_EQ(one.samples_csv, three.samples_csv);
  EXPECT_EQ(one.statistics_json, three.statistics_json);
  EXPECT_NE(one.summary_json.find("12 of 12 samples flown"), std::string::npos);
  EXPECT_THROW((void)session.monte_finish({"not a row\n"}, std::nullopt), std::invalid_argument);
}

}  // namespace
}  // namespace openpost::app
