// The vehicle examples of examples/, flown through the engine and checked against published and
// closed-form values.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fly_deck.hpp"
#include "openpost/core/constants.hpp"
#include "openpost/core/units.hpp"

namespace openpost::sim {
namespace {

using test::at_event;

std::string example(const std::string& name) {
  std::ifstream in(std::filesystem::path(OPENPOST_EXAMPLES_DIR) / name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The columns of ../shared/refdata/benchmarks/delta3_ascent/phases.csv (benchmark README, section
// 1): phase, ..., mass_start_kg (column 10), mass_end_kg_at_t_end_max (11).
std::vector<std::vector<double>> delta3_phases() {
  const std::filesystem::path path = std::filesystem::path(OPENPOST_REFDATA_DIR) / "benchmarks/delta3_ascent/phases.csv";
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  if (!in) return rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    for (int i = 0; i < 11 && std::getline(cells, cell, ','); ++i) row.push_back(std::atof(cell.c_str()));
    rows.push_back(row);
  }
  return rows;
}

TEST(Examples, Delta3AscentMassesLossesAndOrbit) {
  const FlightResult result = test::fly_text(example("delta3_ascent.deck"));
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 7u);
  // Eq. VII-28 on the whole ascent: the losses add up to the speed change at every event. Both are
  // RK4 integrals of the same motion at DT = 1 s; they agree to ~2e-7 m/s, 1e-6 relative is the
  // issue's requirement.
  const double v0 = at_event(result, 0, "VELI");
  for (std::size_t k = 1; k < result.events.size(); ++k) {
    const double dv = at_event(result, k, "VELI") - v0;
    EXPECT_NEAR(at_event(result, k, "DVLOSS"), dv, 1e-6 * std::abs(dv)) << "event " << result.events[k].number;
  }
  // In orbit: cut-off when the perigee altitude reaches 185 km (to the event's tolerance).
  EXPECT_NEAR(at_event(result, 5, "ALTP"), 185000.0, 1.0);
  EXPECT_GT(at_event(result, 5, "ALTA"), 185000.0);

  // The masses at the staging events against the benchmark's phase table: the flow rates are
  // constant, so RK4 integrates the mass exactly; the table's 1e-4 kg rounding sets the tolerance.
  const std::vector<std::vector<double>> phases = delta3_phases();
  if (phases.empty()) {
    if (OPENPOST_REQUIRE_REFDATA) FAIL() << "REFERENCE DATA MISSING: benchmarks/delta3_ascent/phases.csv in " << OPENPOST_REFDATA_DIR;
    GTEST_SKIP() << "REFERENCE DATA MISSING, TEST SKIPPED: benchmarks/delta3_ascent/phases.csv in " << OPENPOST_REFDATA_DIR;
  }
  ASSERT_EQ(phases.size(), 4u);
  EXPECT_NEAR(at_event(result, 0, "MASS"), phases[0][9], 1e-6);
  for (std::size_t p = 1; p < 4; ++p) {
    const std::size_t event = p + 1;  // events 3, 4, 5 end the benchmark's phases 1, 2, 3
    const double after_kg = at_event(result, event, "MASS");
    const double before_kg = after_kg + at_event(result, event, "WJETTM") / kStandardGravity_m_s2;
    EXPECT_NEAR(before_kg, phases[p - 1][10], 1e-4) << "end of phase " << p;
    EXPECT_NEAR(after_kg, phases[p][9], 1e-4) << "start of phase " << p + 1;
  }
}

TEST(Examples, ShuttleEntryStaysBelowTheOptimalCrossrange) {
  // Betts (2010) ch. 6, as quoted in Dymos' test_reentry.py: the maximum crossrange is 34.1412 deg.
  // The example's hand-chosen bank programme must reach less (it is not optimal), and reaches the
  // TAEM interface (80 000 ft) with the speed and flight-path angle of a real entry.
  const FlightResult result = test::fly_text(example("shuttle_entry.deck"));
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  constexpr double kDeg = 0.017453292519943295;
  const double crossrange_deg = at_event(result, 1, "GCLAT") / kDeg;
  EXPECT_LT(crossrange_deg, 34.1412);
  EXPECT_GT(crossrange_deg, 30.0);
  RecordProperty("crossrange_below_optimum_deg", std::to_string(34.1412 - crossrange_deg));
  EXPECT_NEAR(at_event(result, 1, "ALTITO"), 80000.0 * kFoot_m, 1e-3);
  EXPECT_LT(at_event(result, 1, "VELR"), 3000.0 * kFoot_m);
  EXPECT_GT(at_event(result, 1, "TLHEAT"), 0.0);
}

}  // namespace
}  // namespace openpost::sim
