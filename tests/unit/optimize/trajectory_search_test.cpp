// The search on trajectory problems with closed-form answers (docs/optimize.md): a deck's
// $SEARCH flown by SLSQP. The first impulse of the coplanar transfer from a 300 km circular orbit
// to the geostationary radius (benchmark data README section 5: mu = 398600.4418 km^3/s^2,
// r1 = 6678.137 km, r2 = 42164.17 km), along the velocity (zero angle of attack, no planet
// rotation): targeted, and optimized under an inequality.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/slsqp.hpp"
#include "openpost/optimize/trajectory_model.hpp"

namespace openpost::optimize {
namespace {

constexpr double kMu = 3.986004418e14, kR1 = 6678137.0, kR2 = 42164170.0, kRe = 6378137.0;
// The Hohmann impulses: dv1 = V1 (sqrt(2 r2 / (r1 + r2)) - 1), dv2 = V2 (1 - sqrt(2 r1 / (r1 + r2))).
const double kDv1 = std::sqrt(kMu / kR1) * (std::sqrt(2.0 * kR2 / (kR1 + kR2)) - 1.0);
const double kDv2 = std::sqrt(kMu / kR2) * (1.0 - std::sqrt(2.0 * kR1 / (kR1 + kR2)));

// The circular 300 km orbit at event 1, ending at event `final_event`.
std::string orbit(int final_event) {
  return R"($GENDAT
  PLANET = 'SPHERE', RE = 6378137.0, MU = 3.986004418E14, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 300000.0, ALTA = 300000.0, INC = 28.5, TRUAN = 0.0,
  WGTSG = 10000.0, INTEG = 'RK8', DT = 10.0, FESN = )" + std::to_string(final_event) + " $END\n";
}

input::Deck read(const std::string& text) {
  Diagnostics out;
  std::optional<input::Deck> deck = input::read_deck_text(text, "search.deck", out);
  for (const Diagnostic& d : out.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!deck) throw std::runtime_error("the test deck does not read");
  return std::move(*deck);
}

SearchResult search(const TrajectoryModel& model) {
  const input::SearchDefinition& d = model.definition();
  SlsqpSettings settings;
  settings.max_iterations = d.max_iterations;
  return solve_slsqp(model, problem_spec(d), settings);
}

TEST(TrajectorySearch, TargetsTheTransferApogeeWithTheFirstImpulse) {
  // Targeting only: DELV at event 2 such that the apogee altitude after it is r2 - R_E, to 1 m.
  // ALTA on the event's plus side is the conic of the state just after the impulse (no
  // integration), d ALTA / d dv = 2 a^2 V / mu ~ 2.4e4 s: dv to ~1e-4 m/s; 1e-3 m/s asked.
  const input::Deck deck = read(orbit(3) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2300.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH SRCHM = 'SLSQP', MAXITR = 50, INDVR = 'DELV', INDPH = 2, PERT = 0.01,
        DEPVR = 'ALTA', DEPPH = 2, DEPVAL = 35786033.0, DEPTL = 1.0 $END
)");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kDv1, 1e-3);
  EXPECT_NEAR(r.final_values.constraint_values[0], kR2 - kRe, 1.0);
}

TEST(TrajectorySearch, TheLeastImpulseThatReachesTheApogeeIsHohmanns) {
  // Minimize the ideal velocity (VIDEAL, the impulse) at the final event subject to an apogee
  // altitude of at least r2 - R_E: the inequality is active at the optimum, the first Hohmann
  // impulse. Started 300 m/s high; dv to 1e-3 m/s as above (the cost is the variable itself).
  const input::Deck deck = read(orbit(3) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2700.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH SRCHM = 'SLSQP', MAXITR = 50, OPT = 'MIN', OPTVAR = 'VIDEAL', OPTPH = 3, WOPT = 0.001,
        INDVR = 'DELV', INDPH = 2, PERT = 0.01,
        DEPVR = 'ALTA', DEPPH = 2, DEPVAL = 35786033.0, DEPTL = 1.0, IDEPVR = 1 $END
)");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kDv1, 1e-3);
  EXPECT_NEAR(r.final_values.cost, kDv1, 1e-3);
  EXPECT_GE(r.final_values.constraint_values[0], kR2 - kRe - 1.0);
}

TEST(TrajectorySearch, AnUpperBoundHoldsTheVariable) {
  // Maximize the apogee altitude with DELV <= UMAX = 2000 m/s: the optimum is on the bound.
  const input::Deck deck = read(orbit(3) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 1500.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH SRCHM = 'SLSQP', MAXITR = 30, OPT = 'MAX', OPTVAR = 'ALTA', OPTPH = 2, WOPT = 1.0E-7,
        INDVR = 'DELV', INDPH = 2, PERT = 0.01, UMAX = 2000.0 $END
)");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_DOUBLE_EQ(r.u[0], 2000.0);
}

TEST(TrajectorySearch, ValueOfAnEventCriterionTakesTheCriterionsUnits) {
  // U and PERT of 'VALUE' are in the unit of its event's CRITR (TRUAN: degrees).
  const input::Deck deck = read(orbit(4) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2400.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TRUAN', VALUE = 170.0 $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH SRCHM = 'SLSQP', INDVR = 'VALUE', INDPH = 3, U = 175.0, PERT = 0.5, UMIN = 160.0, UMAX = 200.0,
        DEPVR = 'ALTA', DEPPH = 4, DEPVAL = 35786033.0, DEPTL = 10.0 $END
)");
  const input::SearchDefinition d = input::search_definition(deck);
  ASSERT_EQ(d.independents.size(), 1u);
  EXPECT_NEAR(d.independents[0].start_si, 175.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(*d.independents[0].perturbation_si, 0.5 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(*d.independents[0].lower_si, 160.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(*d.independents[0].upper_si, 200.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(d.independents[0].event, 3.0);
}

TEST(TrajectorySearch, AnAbortedTrajectoryIsAFailedEvaluationWithItsReason) {
  // MAXTIM stops the flight 100 s into the transfer, long before the constraint's event 3.
  const input::Deck deck = read(orbit(4) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2400.0, ISPDV = 300.0, MAXTIM = 100.0 $END
$GENDAT EVENT = 3, CRITR = 'TRUAN', VALUE = 170.0 $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH SRCHM = 'SLSQP', INDVR = 'DELV', INDPH = 2, DEPVR = 'ALTA', DEPPH = 3, DEPVAL = 35786033.0, DEPTL = 10.0 $END
)");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const Evaluation e = model.evaluate(std::vector<double>{2400.0});
  ASSERT_TRUE(e.failure);
  EXPECT_NE(e.failure->find("aborted"), std::string::npos) << *e.failure;
  EXPECT_NE(e.failure->find("MAXTIM"), std::string::npos) << *e.failure;
}

}  // namespace
}  // namespace openpost::optimize
