// The NESC comparison harness checked on its own: the CSV reader and time lookup on small inline
// files; then, on the real NESC files (../shared/refdata/nesc), that it parses SIM 05, that SIM 04
// compared against SIM 05 gives the figures of the README's tables, and that a perturbed
// trajectory fails where it was perturbed.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "csv_table.hpp"
#include "nesc_cases.hpp"
#include "nesc_comparison.hpp"
#include "time_lookup.hpp"

namespace openpost::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

CsvTable read_text(const std::string& text) {
  std::istringstream in(text);
  return CsvTable::read(in, "inline.csv");
}

// ---------------------------------------------------------------------------------------------
// The reader and the lookup, on inline files.

TEST(CsvReader, ReadsOurTrajectoryFormatWithEmptyEventCells) {
  const CsvTable t = read_text("TIME[s],ALTITO[ft],EVENT\n0,30000,1\n0,30000,\n0.1,29999.84,\n");
  ASSERT_EQ(t.rows(), 3U);
  EXPECT_EQ(t.names(), (std::vector<std::string>{"TIME[s]", "ALTITO[ft]", "EVENT"}));
  EXPECT_EQ(t.column("ALTITO[ft]")[2], 29999.84);
  EXPECT_EQ(t.column("EVENT")[0], 1.0);
  EXPECT_TRUE(std::isnan(t.column("EVENT")[1]));  // an empty cell is NaN
}

TEST(CsvReader, ARepeatedNameRefersToItsFirstColumn) {
  const CsvTable t = read_text("time,feVelocity_ft_s_Z,mach,feVelocity_ft_s_Z\n0.0,1.5E3,-0.0,2.5\n");
  EXPECT_EQ(t.find("feVelocity_ft_s_Z"), 1U);
  EXPECT_EQ(t.column("feVelocity_ft_s_Z")[0], 1500.0);
  EXPECT_EQ(t.column(3)[0], 2.5);
}

TEST(CsvReader, AcceptsCrlfBlankLinesNanAndPlusSigns) {
  const CsvTable t = read_text("a,b\r\n\r\n1,nan\r\n+2,3\r\n");
  ASSERT_EQ(t.rows(), 2U);
  EXPECT_TRUE(std::isnan(t.column("b")[0]));
  EXPECT_EQ(t.column("a")[1], 2.0);
}

TEST(CsvReader, RejectsTextRaggedRowsMissingHeaderAndUnknownColumns) {
  EXPECT_THROW((void)read_text("a,b\n1,x2\n"), CsvError);
  EXPECT_THROW((void)read_text("a,b\n1,2,3\n"), CsvError);
  EXPECT_THROW((void)read_text(""), CsvError);
  EXPECT_THROW((void)read_text("a\n1\n").column("b"), CsvError);
  try {
    (void)read_text("a,b\n1,2\n3,oops\n");
    FAIL() << "no CsvError";
  } catch (const CsvError& e) {
    EXPECT_STREQ(e.what(), "inline.csv:3: column 2 ('b'): 'oops' is not a number");
  }
}

TEST(TimeLookup, AStampWithin1e9SecondsIsTakenAsIsTheFirstOfEqualStamps) {
  const std::vector<double> time{0.0, 0.1, 0.1, 0.2};
  const std::vector<double> value{0.0, 1.0, 5.0, 2.0};  // an event row, then a print row at 0.1 s
  const auto at = value_at(time, value, 0.1 + 0.5e-9);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->value, 1.0);
  EXPECT_FALSE(at->interpolated);
  EXPECT_EQ(exact_row(time, 0.2 - 0.9e-9), 3U);
  EXPECT_FALSE(exact_row(time, 0.2 - 1.1e-9));
}

TEST(TimeLookup, InterpolatesLinearlyBetweenStampsAndNotOutside) {
  const std::vector<double> time{0.0, 0.009999999776482582, 0.019999999552965164};  // SIM 05's first stamps
  const std::vector<double> value{0.0, 1.0, 4.0};
  const auto mid = value_at(time, value, 0.015);
  ASSERT_TRUE(mid);
  EXPECT_TRUE(mid->interpolated);
  // 1 + 3 (0.015 - t1)/(t2 - t1), with the stamps as written
  EXPECT_DOUBLE_EQ(mid->value, 1.0 + 3.0 * (0.015 - time[1]) / (time[2] - time[1]));
  EXPECT_FALSE(value_at(time, value, -1e-6));
  EXPECT_FALSE(value_at(time, value, 0.02 + 1e-6));
  EXPECT_FALSE(value_at(std::vector<double>{}, std::vector<double>{}, 0.0));
}

TEST(TimeLookup, SinglePrecisionStampsOfARegularGridAreUndone) {
  std::vector<double> stamps;
  for (int k = 0; k <= 3000; ++k) stamps.push_back(static_cast<double>(static_cast<float>(k * 0.01)));
  EXPECT_EQ(stamps[10], 0.10000000149011612);  // as SIM 05 writes 0.1 s
  const std::vector<double> grid = undo_float_stamps(stamps);
  ASSERT_EQ(grid.size(), stamps.size());
  for (std::size_t k = 0; k < grid.size(); ++k) ASSERT_EQ(grid[k], static_cast<double>(k) * 0.01) << k;
  // one stamp that is not the float of its grid time: nothing is changed
  stamps[1604] += 1e-6;
  EXPECT_EQ(undo_float_stamps(stamps), stamps);
  // double-precision stamps (SIM 04's 0.1, 0.2, ...) stay as written
  const std::vector<double> decimal{0.0, 0.1, 0.2, 0.3};
  EXPECT_EQ(undo_float_stamps(decimal), decimal);
}

TEST(TimeLookup, FindsTheFirstDecreasingOrNanStamp) {
  EXPECT_FALSE(first_unordered_time(std::vector<double>{0.0, 0.1, 0.1, 0.2}));
  EXPECT_EQ(first_unordered_time(std::vector<double>{0.0, 0.2, 0.1}), 2U);
  EXPECT_EQ(first_unordered_time(std::vector<double>{0.0, kNaN}), 1U);
}

// ---------------------------------------------------------------------------------------------
// The real NESC files.

// Reads SIM `sim` of case `number` into `out`; a missing file FAILs the test when
// OPENPOST_REQUIRE_REFDATA is on (CI) and SKIPs it loudly otherwise (the caller then returns).
void read_sim(int number, int sim, std::optional<CsvTable>& out) {
  const std::optional<NescCase> c = nesc_case(number);
  ASSERT_TRUE(c);
  const std::filesystem::path path = sim_file(OPENPOST_REFDATA_DIR, *c, sim);
  if (!std::filesystem::is_regular_file(path)) {
    if (OPENPOST_REQUIRE_REFDATA) FAIL() << "NESC REFERENCE DATA MISSING: " << path.string();
    GTEST_SKIP() << "NESC REFERENCE DATA MISSING, TEST SKIPPED: " << path.string()
                 << " (set OPENPOST_REFDATA_DIR; CI sets OPENPOST_REQUIRE_REFDATA=ON and fails instead)";
  }
  out = CsvTable::read_file(path);
}

// A NESC file with its columns renamed to ours, as trajectory.csv would hold them, plus an empty
// EVENT column; SIM 05's float stamps become the exact times that OpenPOST would print.
CsvTable as_openpost(const CsvTable& sim) {
  std::vector<std::string> names{std::string(kOurTime)};
  std::vector<std::vector<double>> columns{undo_float_stamps(sim.column(kNescTime))};
  for (const Quantity& q : compared_quantities(*nesc_case(6))) {
    names.emplace_back(q.ours);
    columns.emplace_back(sim.column(q.nesc).begin(), sim.column(q.nesc).end());
  }
  names.emplace_back("EVENT");
  columns.emplace_back(sim.rows(), kNaN);
  return CsvTable("as_openpost(" + sim.source() + ")", std::move(names), std::move(columns));
}

// Half a unit in the last digit of a printed figure ("16284.44377" -> 5e-6, "5.3379825e-05" ->
// 5e-13): how far the README's rounded table values may be from the files' full values.
double half_unit(std::string_view figure) {
  const std::size_t e = figure.find_first_of("eE");
  const std::string_view mantissa = figure.substr(0, e);
  const std::size_t point = mantissa.find('.');
  const int decimals = point == std::string_view::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  const int exponent = e == std::string_view::npos ? 0 : std::atoi(std::string(figure.substr(e + 1)).c_str());
  return 0.5 * std::pow(10.0, exponent - decimals);
}

const CheckpointDifference* find(const Comparison& c, double t, std::string_view quantity) {
  for (const CheckpointDifference& d : c.checkpoints)
    if (d.time_s == t && d.quantity == quantity) return &d;
  return nullptr;
}

TEST(NescReference, Sim05FilesParseWithTheReadmesShape) {
  for (const NescCase& c : nesc_cases()) {
    SCOPED_TRACE(c.number);
    std::optional<CsvTable> sim05;
    read_sim(c.number, 5, sim05);
    if (!sim05) return;
    // README 1.1: 3001 rows at about 0.01 s from 0 to 30 s; 38 columns, the last repeating
    // feVelocity_ft_s_Z with identical values.
    ASSERT_EQ(sim05->rows(), 3001U);
    ASSERT_EQ(sim05->names().size(), 38U);
    EXPECT_EQ(sim05->names().back(), "feVelocity_ft_s_Z");
    EXPECT_EQ(sim05->find("feVelocity_ft_s_Z"), 12U);
    const auto first = sim05->column(12);
    const auto last = sim05->column(37);
    for (std::size_t i = 0; i < sim05->rows(); ++i) ASSERT_EQ(first[i], last[i]) << "row " << i;
    const auto time = sim05->column(kNescTime);
    EXPECT_FALSE(first_unordered_time(time));
    EXPECT_EQ(time.front(), 0.0);
    EXPECT_EQ(time.back(), 30.0);
    // README 1.1: steps between 0.009998322 and 0.010000229 s (the figures rounded to 1e-9 s)
    for (std::size_t i = 1; i < time.size(); ++i) {
      ASSERT_GE(time[i] - time[i - 1], 0.009998322 - 1e-9) << "row " << i;
      ASSERT_LE(time[i] - time[i - 1], 0.010000229 + 1e-9) << "row " << i;
    }
    for (const double t : kCheckpoints_s) EXPECT_TRUE(exact_row(time, t)) << "no exact SIM 05 stamp at " << t;
    // every stamp is the single-precision rounding of k x 0.01 s (undo_float_stamps)
    const std::vector<double> grid = undo_float_stamps(time);
    EXPECT_EQ(grid[1604], 16.04);
    EXPECT_EQ(time[1604], 16.040000915527344);
    // the initial altitude of each case (README section 2): 30 000 ft, or sea level in case 9
    EXPECT_EQ(sim05->column("altitudeMsl_ft")[0], c.number == 9 ? 0.0 : 30000.0);
  }
}

// README section 2, the tables at t = 30 s: SIM 04 and SIM 05 as printed there.
struct ReadmeFigure {
  int number;
  std::string_view quantity;  // our column name
  std::string_view sim04;
  std::string_view sim05;
};
constexpr ReadmeFigure kReadmeAt30s[] = {
    {1, "ALTITO[ft]", "15598.90435", "15598.90435"},
    {1, "LONG[deg]", "5.7455221e-05", "5.7455222e-05"},
    {1, "VR[ft/s]", "2.101011086", "2.101011091"},
    {1, "WR[ft/s]", "960.2930645", "960.2930645"},
    {4, "ALTITO[ft]", "16231.30592", "16231.30691"},
    {4, "GDLAT[deg]", "6.952e-21", "-2.216e-21"},
    {4, "UR[ft/s]", "1.059e-16", "-5.325e-14"},
    {4, "WR[ft/s]", "867.1049245", "867.1047769"},
    {6, "ALTITO[ft]", "16284.44377", "16284.44475"},
    {6, "LONG[deg]", "5.3379825e-05", "5.3379820e-05"},
    {6, "VR[ft/s]", "1.842930856", "1.842930477"},
    {6, "WR[ft/s]", "864.0109056", "864.0107594"},
    {7, "ALTITO[ft]", "16285.16125", "16285.16222"},
    {7, "LONG[deg]", "1.2854174e-04", "1.2854183e-04"},
    {7, "VR[ft/s]", "4.7083759", "4.708379684"},
    {7, "WR[ft/s]", "863.9669768", "863.9668306"},
    {9, "ALTITO[ft]", "10160.98976", "10160.97931"},
    {9, "LONG[deg]", "0.061647851", "0.061647813"},
    {9, "VR[ft/s]", "610.7465819", "610.7459749"},
    {9, "WR[ft/s]", "181.748229", "181.7485866"},
};

TEST(NescReference, Sim04AgainstSim05GivesTheReadmesFigures) {
  for (const NescCase& c : nesc_cases()) {
    SCOPED_TRACE(c.number);
    std::optional<CsvTable> sim04;
    std::optional<CsvTable> sim05;
    read_sim(c.number, 4, sim04);
    read_sim(c.number, 5, sim05);
    if (!sim04 || !sim05) return;
    const Comparison r = compare(c, as_openpost(*sim04), *sim05, &*sim04);
    EXPECT_TRUE(r.errors.empty()) << format_comparison(c, r);
    ASSERT_EQ(r.checkpoints.size(), 24U);  // 6 quantities x 4 checkpoints
    for (const ReadmeFigure& f : kReadmeAt30s) {
      if (f.number != c.number) continue;
      SCOPED_TRACE(f.quantity);
      const CheckpointDifference* d = find(r, 30.0, f.quantity);
      ASSERT_NE(d, nullptr);
      EXPECT_NEAR(d->ours, std::strtod(std::string(f.sim04).c_str(), nullptr), half_unit(f.sim04));
      EXPECT_NEAR(d->reference, std::strtod(std::string(f.sim05).c_str(), nullptr), half_unit(f.sim05));
      ASSERT_TRUE(d->information_difference);
      EXPECT_EQ(*d->information_difference, d->difference);  // SIM 04 is "ours" here
    }
    // The 0.1-s samples of SIM 04 all fall inside SIM 05's span: 301 common samples.
    for (const RunMaximum& m : r.maxima) EXPECT_EQ(m.samples, 301U) << m.quantity;
    // The tolerances are met by a consensus SIM: SIM 04 passes every check in cases 1 to 7 and
    // the altitude and velocity checks in case 9. (Its case 9 longitude differs from SIM 05's
    // by 2.2e-8 deg at 20 s and 3.7e-8 deg at 30 s, beyond 2e-8: docs/validation.md.)
    for (const CheckpointDifference& d : r.checkpoints) {
      if (c.number == 9 && d.quantity == "LONG[deg]") continue;
      EXPECT_TRUE(d.passed()) << "t = " << d.time_s << " " << d.quantity << ": " << d.difference;
    }
  }
}

TEST(NescReference, Case6AltitudeAt30sIsTheReadmesExample) {
  std::optional<CsvTable> sim04;
  std::optional<CsvTable> sim05;
  read_sim(6, 4, sim04);
  read_sim(6, 5, sim05);
  if (!sim04 || !sim05) return;
  const Comparison r = compare(*nesc_case(6), as_openpost(*sim04), *sim05, nullptr);
  const CheckpointDifference* d = find(r, 30.0, "ALTITO[ft]");
  ASSERT_NE(d, nullptr);
  // README case 6 table: SIM 04 16284.44377 ft, SIM 05 16284.44475 ft, so -0.00098 ft; the
  // files' full values give -9.756e-4 ft.
  EXPECT_NEAR(d->difference, 16284.44377 - 16284.44475, 1e-5);
  EXPECT_TRUE(d->passed());
  EXPECT_FALSE(d->information_difference);
  // On SIM 05's exact 0.01-s grid the difference grows smoothly, so its largest value over the
  // 301 samples is the one at 30 s. (Read at SIM 05's float stamps it would be -1.587e-3 ft at
  // 29.7 s, where the stamp is 7.6e-7 s late and the sphere falls 864 ft/s.)
  EXPECT_TRUE(r.reference_stamps_restored);
  EXPECT_EQ(r.maxima.front().quantity, "ALTITO[ft]");
  EXPECT_EQ(r.maxima.front().at_time_s, 30.0);
  EXPECT_EQ(r.maxima.front().max_abs_difference, std::abs(d->difference));
}

// SIM 05 compared with itself, then perturbed: the harness must see exactly the perturbation.
class PerturbedTrajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    read_sim(6, 5, sim05_);
    if (!sim05_) return;
    const CsvTable mapped = as_openpost(*sim05_);
    names_ = mapped.names();
    for (std::size_t i = 0; i < names_.size(); ++i) columns_.emplace_back(mapped.column(i).begin(), mapped.column(i).end());
  }

  std::size_t row_at(double t) const { return exact_row(columns_[0], t).value(); }
  std::vector<double>& column(std::string_view name) {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return columns_[i];
    throw std::logic_error("no such column");
  }
  Comparison compare_now() const { return compare(*nesc_case(6), CsvTable("perturbed", names_, columns_), *sim05_, nullptr); }
  static std::size_t failures(const Comparison& r) {
    std::size_t n = 0;
    for (const CheckpointDifference& d : r.checkpoints) n += d.passed() ? 0U : 1U;
    return n;
  }

  std::optional<CsvTable> sim05_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

TEST_F(PerturbedTrajectory, UnperturbedPassesWithZeroDifferences) {
  if (!sim05_) return;
  const Comparison r = compare_now();
  EXPECT_TRUE(r.passed()) << format_comparison(*nesc_case(6), r);
  for (const CheckpointDifference& d : r.checkpoints) EXPECT_EQ(d.difference, 0.0);
  for (const RunMaximum& m : r.maxima) {
    EXPECT_EQ(m.max_abs_difference, 0.0);
    EXPECT_EQ(m.samples, 3001U);
  }
}

TEST_F(PerturbedTrajectory, EachPerturbationBeyondToleranceFailsItsCheckOnly) {
  if (!sim05_) return;
  struct Case {
    std::string_view quantity;
    double time_s;
    double delta;
    bool fails;
  };
  // just inside and just outside each tolerance of case 6 (0.005 ft, 0.001 ft/s, 2e-8 deg)
  const Case cases[] = {
      {"ALTITO[ft]", 20.0, 0.0049, false}, {"ALTITO[ft]", 20.0, 0.0051, true},  {"WR[ft/s]", 30.0, -0.00099, false},
      {"WR[ft/s]", 30.0, -0.00101, true},  {"VR[ft/s]", 10.0, 0.00101, true},   {"UR[ft/s]", 0.0, 0.00101, true},
      {"LONG[deg]", 10.0, 1.9e-8, false},  {"LONG[deg]", 10.0, 2.1e-8, true},   {"GDLAT[deg]", 30.0, -2.1e-8, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.quantity) + " at " + std::to_string(c.time_s));
    double& value = column(c.quantity)[row_at(c.time_s)];
    const double saved = value;
    value += c.delta;
    const Comparison r = compare_now();
    EXPECT_EQ(r.passed(), !c.fails);
    EXPECT_EQ(failures(r), c.fails ? 1U : 0U);
    // (saved + delta) - saved is delta up to the rounding of the sum
    EXPECT_NEAR(find(r, c.time_s, c.quantity)->difference, c.delta,
                4.0 * std::numeric_limits<double>::epsilon() * std::abs(saved) + 1e-20);
    value = saved;
  }
}

TEST_F(PerturbedTrajectory, BetweenCheckpointsOnlyTheRunMaximumShowsIt) {
  if (!sim05_) return;
  constexpr std::size_t kRow = 1604;  // t = 16.04 s
  column("ALTITO[ft]")[kRow] += 1.0;
  const Comparison r = compare_now();
  EXPECT_TRUE(r.passed());
  EXPECT_NEAR(r.maxima.front().max_abs_difference, 1.0, 1e-9);
  EXPECT_EQ(r.maxima.front().at_time_s, columns_[0][kRow]);
}

TEST_F(PerturbedTrajectory, ANanValueFails) {
  if (!sim05_) return;
  column("WR[ft/s]")[row_at(30.0)] = kNaN;
  const Comparison r = compare_now();
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(std::isnan(r.maxima.back().max_abs_difference));
}

TEST_F(PerturbedTrajectory, OfTwoRowsAtOneTimeTheFirstCounts) {
  if (!sim05_) return;
  // An event row and a print row at 30 s: a second, wrong row after the right one is ignored...
  for (auto& c : columns_) c.push_back(c.back());
  column("ALTITO[ft]").back() += 1.0;
  EXPECT_TRUE(compare_now().passed());
  // ...but a wrong first row is what is compared.
  std::vector<double>& altitude = column("ALTITO[ft]");
  std::swap(altitude[altitude.size() - 1], altitude[altitude.size() - 2]);
  EXPECT_FALSE(compare_now().passed());
}

TEST_F(PerturbedTrajectory, AMissingCheckpointRowOrColumnIsAnError) {
  if (!sim05_) return;
  const std::size_t row = row_at(20.0);
  for (auto& c : columns_) c.erase(c.begin() + static_cast<std::ptrdiff_t>(row));
  Comparison r = compare_now();
  EXPECT_FALSE(r.passed());
  ASSERT_EQ(r.errors.size(), 6U);  // one per quantity
  EXPECT_NE(r.errors.front().find("no row at TIME = 20 s"), std::string::npos) << r.errors.front();

  names_[1] = "ALTITO[m]";  // a METRIC run
  r = compare_now();
  EXPECT_FALSE(r.passed());
  EXPECT_NE(format_comparison(*nesc_case(6), r).find("no column 'ALTITO[ft]'"), std::string::npos);
}

TEST(NescCases, FiveCasesWithIssue5sTolerancesAndTheirFiles) {
  // issue 5: 0.005 ft and 0.001 ft/s in cases 1 to 7, 0.05 ft and 0.005 ft/s in case 9, 2e-8 deg
  for (const NescCase& c : nesc_cases()) {
    EXPECT_EQ(c.tolerances.altitude_ft, c.number == 9 ? 0.05 : 0.005);
    EXPECT_EQ(c.tolerances.velocity_ft_s, c.number == 9 ? 0.005 : 0.001);
    EXPECT_EQ(c.tolerances.angle_deg, 2e-8);
  }
  EXPECT_EQ(nesc_cases().size(), 5U);
  EXPECT_FALSE(nesc_case(2));
  EXPECT_EQ(sim_file("/r", *nesc_case(7), 5), std::filesystem::path("/r/nesc/Atmos_07_DroppedSphereSteadyWind/Atmos_07_sim_05.csv"));
}

}  // namespace
}  // namespace openpost::validation
