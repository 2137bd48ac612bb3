// A table's value and a table's multiplier as independent variables of a search (POST Eq. V-63;
// INDVR = 'THRUST.F(1)', 'THRUST.MULT'; docs/optimize.md). The problem has a closed-form answer:
// a rocket of constant vacuum thrust T (the table's value) and specific impulse Isp burns for
// t_b = 100 s in vacuum from mass m0. Its ideal velocity VIDEAL, the integral of T / m, is
//   V = g0 Isp ln(m0 / (m0 - T t_b / (g0 Isp))),   so   T = g0 Isp m0 (1 - exp(-V / (g0 Isp))) / t_b.
// Targeting V = 1000 m/s finds that T: 38 454.3 N (8 644.9 lbf) here, by TARGET in 3 iterations.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/search.hpp"
#include "openpost/optimize/trajectory_model.hpp"

namespace openpost::optimize {
namespace {

constexpr double kG0 = 9.80665;             // m/s^2: weight = mass x g0 (and Isp's g0)
constexpr double kLbf = 4.4482216152605;    // N (NIST exact factors)
constexpr double kFt = 0.3048;              // m
constexpr double kIsp = 300.0;              // s
constexpr double kBurn = 100.0;             // s
constexpr double kTarget = 1000.0;          // m/s
const double kMass0 = 10000.0 * kLbf / kG0;  // WGTSG = 10 000 lbf
const double kThrust = kG0 * kIsp * kMass0 * (1.0 - std::exp(-kTarget / (kG0 * kIsp))) / kBurn;

// The burn, in ENGLISH units so that U and the table's values are converted; `table` the $TABLE's
// values and multiplier, `search` the independent variable and its inputs.
std::string burn_deck(const std::string& table, const std::string& search) {
  return R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'SPHERE', RE = 20925646.3, RP = 20925646.3, MU = 1.4076539E16, OMEGA = 0.0, GRAV = 'POINT',
  ATMOS = 'NONE', ALTP = 984251.97, ALTA = 984251.97, INC = 28.5, TRUAN = 0.0,
  WGTSG = 10000.0, WPROPI = 6000.0, TVACT = 'THRUST', ISPV = 300.0,
  INTEG = 'RK8', DT = 1.0, FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TDURP', VALUE = 100.0 $END
$TABLE NAME = 'THRUST', ARGS = 'TDURP', )" +
         table + R"( $END
$SEARCH SRCHM = 'TARGET', MAXITR = 20, )" +
         search + R"(,
        DEPVR = 'VIDEAL', DEPPH = 2, DEPVAL = 3280.839895013123, DEPTL = 1.0E-4 $END
)";
}

input::Deck read(const std::string& text, Diagnostics& out) {
  std::optional<input::Deck> deck = input::read_deck_text(text, "table_search.deck", out);
  if (!deck) {
    for (const Diagnostic& d : out.items()) ADD_FAILURE() << format_diagnostic(d);
    throw std::runtime_error("the test deck does not read");
  }
  return std::move(*deck);
}

SearchResult target(const TrajectoryModel& model) {
  SearchSettings settings;
  settings.max_iterations = model.definition().max_iterations;
  const SearchResult r = solve(SearchMethod::target, model, problem_spec(model.definition()), settings);
  std::printf("%s; %zu iterations, %zu trajectories\n", r.reason.c_str(), r.iterations, r.evaluations);
  return r;
}

TEST(TableSearch, TheDefinitionNamesTheTablesValueInSI) {
  Diagnostics out;
  const input::Deck deck = read(burn_deck("X = 0.0, F = 5000.0", "INDVR = 'thrust.f(1)', U = 6000.0, PERT = 0.5"), out);
  EXPECT_TRUE(out.empty());
  const input::SearchDefinition d = input::search_definition(deck);
  ASSERT_EQ(d.independents.size(), 1U);
  const input::SearchIndependent& v = d.independents[0];
  EXPECT_EQ(v.name, "THRUST.F(1)");  // canonical: upper case
  ASSERT_TRUE(v.table_item.has_value());
  EXPECT_EQ(v.table_item->table, 0U);
  EXPECT_EQ(v.table_item->value, 0U);
  EXPECT_EQ(v.dimension, Dimension::force);  // the dimension of TVACT, the input that uses the table
  EXPECT_NEAR(v.start_si, 6000.0 * kLbf, 1e-9);  // U in lbf, the deck's unit of a force
  EXPECT_NEAR(*v.perturbation_si, 0.5 * kLbf, 1e-12);
  EXPECT_EQ(problem_spec(d).variables[0].name, "THRUST.F(1)");
  // Without U the search starts from the table's value; the deck the search flies has u in it.
  const input::Deck plain = read(burn_deck("X = 0.0, F = 5000.0", "INDVR = 'THRUST.F(1)'"), out);
  const input::SearchDefinition from_table = input::search_definition(plain);
  EXPECT_NEAR(from_table.independents[0].start_si, 5000.0 * kLbf, 1e-9);
  const TrajectoryModel model(plain, from_table);
  EXPECT_EQ(model.deck_at(std::vector<double>{1234.5}).tables[0].spec.values[0], 1234.5);
}

// The table's value in a grid of two arguments, by its grid position or by its place in F; and
// INDPH, which a table's value does not use, is a warning.
TEST(TableSearch, AGridValueByPositionOrPlaceAndAnUnusedEventIsAWarning) {
  Diagnostics out;
  const std::string two_d = "ARGS(2) = 'MACH', X = 0.0, 200.0, Y = 0.0, 1.0, F = 5000.0, 5000.0, 5000.0, 5000.0";
  const input::Deck deck = read(burn_deck(two_d, "INDVR = 'THRUST.F(2,2)', 'THRUST.F(3)', INDPH = 1.0"), out);
  ASSERT_EQ(out.items().size(), 1U);
  EXPECT_EQ(out.items()[0].id, "SEARCH_TABLE_EVENT_UNUSED");
  EXPECT_EQ(out.items()[0].severity, Severity::warning);
  const input::SearchDefinition d = input::search_definition(deck);
  ASSERT_EQ(d.independents.size(), 2U);
  EXPECT_EQ(d.independents[0].table_item->value, 3U);  // X(2), Y(2): 1 + 1 x 2, first argument fastest
  EXPECT_EQ(d.independents[1].table_item->value, 2U);
}

// Newton's method on a smooth, nearly linear problem. Tolerances: VIDEAL within DEPTL = 1e-4 ft/s
// (3.05e-5 m/s), where the search stops; dV/dT = t_b / m(t_b) = 0.031 (m/s)/N, so T within
// 3.05e-5 / 0.031 = 1e-3 N of the closed form; 2e-3 N leaves room for the integration error of
// RK8 at 1 s steps on this smooth burn (below 1e-9 m/s). Observed: 4.4e-4 N, 1.3e-5 m/s.
TEST(TableSearch, TargetingFindsTheTableThrustOfAnIdealVelocity) {
  Diagnostics out;
  const input::Deck deck = read(burn_deck("X = 0.0, F = 5000.0", "INDVR = 'THRUST.F(1)'"), out);
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = target(model);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kThrust, 2e-3);
  EXPECT_NEAR(r.final_values.constraint_values[0], kTarget, 1e-4 * kFt);
}

// The multiplier: MULT x 5000 lbf is the same thrust, MULT = T / 5000 lbf (tolerance 2e-3 N / 5000 lbf,
// as above).
TEST(TableSearch, TargetingFindsTheTableMultiplierOfAnIdealVelocity) {
  Diagnostics out;
  const input::Deck deck = read(burn_deck("X = 0.0, F = 5000.0, MULT = 1.0", "INDVR = 'THRUST.MULT'"), out);
  const input::SearchDefinition d = input::search_definition(deck);
  ASSERT_FALSE(d.independents[0].table_item->value.has_value());
  EXPECT_EQ(d.independents[0].start_si, 1.0);
  const TrajectoryModel model(deck, d);
  const SearchResult r = target(model);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kThrust / (5000.0 * kLbf), 2e-3 / (5000.0 * kLbf));
  EXPECT_EQ(model.deck_at(r.u).tables[0].spec.multiplier.constant, r.u[0]);
}

}  // namespace
}  // namespace openpost::optimize
