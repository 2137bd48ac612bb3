// Searches whose trial trajectories abort (docs/optimize.md, section 4 and 7): every method still
// reaches the closed-form answer, each failure reported with its cause. The transfer of
// trajectory_search_test.cpp (benchmark data README, section 5: mu = 398600.4418 km^3/s^2, r1 =
// 6678.137 km, r2 = 42164.17 km), with an ALTMAX of 36 000 km, 214 km above the geostationary
// altitude: the apogee altitude grows ever faster with the impulse (d ALTITO / d dv ~ 2.4e4 s
// there), so each linear correction from below overshoots and its trial flies through ALTMAX on
// the way up, before the apogee event the constraint is read at.
#include <gtest/gtest.h>

#include "method_name.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/search.hpp"
#include "openpost/optimize/trajectory_model.hpp"

namespace openpost::optimize {
namespace {

constexpr double kMu = 3.986004418e14, kR1 = 6678137.0, kR2 = 42164170.0;
// The Hohmann impulses: dv1 = V1 (sqrt(2 r2 / (r1 + r2)) - 1), dv2 = V2 (1 - sqrt(2 r1 / (r1 + r2))).
const double kDv1 = std::sqrt(kMu / kR1) * (std::sqrt(2.0 * kR2 / (kR1 + kR2)) - 1.0);
const double kDv2 = std::sqrt(kMu / kR2) * (1.0 - std::sqrt(2.0 * kR1 / (kR1 + kR2)));

input::Deck read(const std::string& text) {
  Diagnostics out;
  std::optional<input::Deck> deck = input::read_deck_text(text, "failures.deck", out);
  for (const Diagnostic& d : out.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!deck) throw std::runtime_error("the test deck does not read");
  return std::move(*deck);
}

// From a 300 km circle (event 1), the impulse of event 2, the apogee (event 3: TRUAN = 180 deg).
std::string transfer(const std::string& search) {
  return R"($GENDAT
  PLANET = 'SPHERE', RE = 6378137.0, RP = 6378137.0, MU = 3.986004418E14, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 300000.0, ALTA = 300000.0, INC = 28.5, TRUAN = 0.0,
  WGTSG = 10000.0, INTEG = 'RK8', DT = 10.0, FESN = 4, ALTMAX = 36000000.0 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2200.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TRUAN', VALUE = 180.0 $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 60.0 $END
)" + search;
}

struct Outcome {
  SearchResult result;
  std::vector<FailedEvaluation> failures;
};

Outcome search(const input::Deck& deck, SearchMethod method) {
  const TrajectoryModel model(deck, input::search_definition(deck));
  SearchSettings settings = search_settings(model.definition());
  Outcome o;
  settings.on_failure = [&](const FailedEvaluation& f) { o.failures.push_back(f); };
  o.result = solve(method, model, problem_spec(model.definition()), settings);
  std::printf("%s: %s; %zu iterations, %zu trajectories, %zu failed\n", std::string(method_description(method)).c_str(),
              o.result.reason.c_str(), o.result.iterations, o.result.evaluations, o.failures.size());
  return o;
}

using test::method_name;

class TrialsAbort : public testing::TestWithParam<SearchMethod> {};

TEST_P(TrialsAbort, TargetingTheApogeeThroughAltmaxStillFindsTheImpulse) {
  // The apogee altitude, read at the apogee event, to 1 m from a 2200 m/s first guess (apogee
  // 10 600 km short): the impulse to ~4e-5 m/s (1 m over d ALTITO / d dv); 1e-3 m/s asked. Every
  // method (the penalty methods minimize W e'e, the problem having no cost) meets it although its
  // trials abort: PGA, TARGET and the penalty methods cut the step, SLSQP halves it. Before, the
  // first failure ended SLSQP (2 iterations, 4 trajectories).
  const input::Deck deck = read(transfer(R"($SEARCH MAXITR = 50, INDVR = 'DELV', INDPH = 2, PERT = 0.01,
  DEPVR = 'ALTITO', DEPPH = 3, DEPVAL = 35786033.0, DEPTL = 1.0 $END
)"));
  const Outcome o = search(deck, GetParam());
  ASSERT_TRUE(o.result.converged) << o.result.reason;
  EXPECT_NEAR(o.result.u[0], kDv1, 1e-3);
  ASSERT_FALSE(o.failures.empty());
  for (const FailedEvaluation& f : o.failures) {
    EXPECT_FALSE(f.perturbed);  // trial points, each beyond the answer, aborted on the way up
    EXPECT_GT(f.u[0], kDv1);
    EXPECT_NE(f.reason.find("the trajectory was aborted before event 3 (ALTITO there is not known): ALTMAX = "
                            "36000000 m reached"),
              std::string::npos)
        << f.reason;
    EXPECT_NE(f.reason.find("in the phase of event 2"), std::string::npos) << f.reason;
  }
}

INSTANTIATE_TEST_SUITE_P(FailureRecovery, TrialsAbort,
                         testing::Values(SearchMethod::pga, SearchMethod::target, SearchMethod::slsqp,
                                         SearchMethod::steepest_descent, SearchMethod::conjugate_gradient,
                                         SearchMethod::davidon),
                         method_name);

class OptimizingTrialsAbort : public testing::TestWithParam<SearchMethod> {};

TEST_P(OptimizingTrialsAbort, TheLeastImpulseToTheApogeeIsHohmannsThroughAltmax) {
  // The least impulse whose apogee reaches the geostationary altitude (an inequality, active at
  // the optimum: the first Hohmann impulse), from the same start; the cost is the impulse, to
  // 1e-3 m/s as above. (The penalty methods end 7e-4 m/s above it but do not claim convergence:
  // P2 has its kink at the constraint, where its gradient does not vanish; docs/optimize.md,
  // section 6.)
  const input::Deck deck = read(transfer(R"($SEARCH MAXITR = 50, OPT = 'MIN', OPTVAR = 'VIDEAL', OPTPH = 3, WOPT = 0.001,
  INDVR = 'DELV', INDPH = 2, PERT = 0.01,
  DEPVR = 'ALTITO', DEPPH = 3, DEPVAL = 35786033.0, DEPTL = 1.0, IDEPVR = 1 $END
)"));
  const Outcome o = search(deck, GetParam());
  ASSERT_TRUE(o.result.converged) << o.result.reason;
  EXPECT_NEAR(o.result.final_values.cost, kDv1, 1e-3);
  EXPECT_GE(o.result.final_values.constraint_values[0], 35786033.0 - 1.0);
  EXPECT_FALSE(o.failures.empty());
}

INSTANTIATE_TEST_SUITE_P(FailureRecovery, OptimizingTrialsAbort, testing::Values(SearchMethod::pga, SearchMethod::slsqp),
                         method_name);

// The reverse transfer, from the geostationary circle down to 300 km: a retrograde impulse at
// event 2 and a second one (DELV, its pitch DVINCP and its time TDURP) at event 3, where the
// orbit must be the 300 km circle; the least total impulse, Hohmann's. The first guess's second
// burn, 90 s early and pitched 1 deg, leaves a perigee below ALTMIN = 250 km, which the
// trajectory reaches 340 s after event 3: after the events of the cost and of every constraint.
std::string descent(const std::string& method) {
  return R"($GENDAT
  PLANET = 'SPHERE', RE = 6378137.0, RP = 6378137.0, MU = 3.986004418E14, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 35786033.0, ALTA = 35786033.0, INC = 28.5, TRUAN = 0.0,
  WGTSG = 10000.0, INTEG = 'RK8', DT = 10.0, FESN = 4, ALTMIN = 250000.0 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 1440.0, ISPDV = 300.0, DVINCP = 180.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 18900.0, DELV = 2380.0, ISPDV = 300.0, DVINCP = 179.0 $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 600.0 $END
$SEARCH SRCHM = ')" + method + R"(', MAXITR = 30, OPT = 'MIN', OPTVAR = 'VIDEAL', OPTPH = 3, WOPT = 2.5E-4,
  INDVR = 'DELV', 'DELV', 'DVINCP', 'VALUE', INDPH = 2, 3, 3, 3, PERT = 0.01, 0.01, 1.0E-4, 0.01,
  DEPVR = 'ALTITO', 'GAMMAI', 'VELI', DEPPH = 3, 3, 3,
  DEPVAL = 300000.0, 0.0, 7725.7602320771, DEPTL = 100.0, 0.001, 0.01 $END
)";
}

TEST(FailureRecovery, AStartAbortedAfterTheLastConstraintsEventIsAGoodStart) {
  // Before, the start's ALTMIN abort ended every method ("the starting point failed"). Now its
  // values at event 3 are what the search needs: PGA and SLSQP reach Hohmann's 3892.557026 m/s
  // (dv1 + dv2 in closed form) to 0.01 m/s, the VELI tolerance; TARGET meets the constraints.
  const input::Deck start = read(descent("PGA"));
  const TrajectoryModel model(start, input::search_definition(start));
  const Evaluation e = model.evaluate(std::vector<double>{1440.0, 2380.0, 179.0 * std::numbers::pi / 180.0, 18900.0});
  ASSERT_FALSE(e.failure) << *e.failure;
  for (const char* method : {"PGA", "SLSQP"}) {
    const Outcome o = search(read(descent(method)), *search_method(method));
    ASSERT_TRUE(o.result.converged) << method << ": " << o.result.reason;
    EXPECT_NEAR(o.result.final_values.cost, kDv1 + kDv2, 0.01) << method;
  }
  const Outcome o = search(read(descent("TARGET")), SearchMethod::target);
  ASSERT_TRUE(o.result.converged) << o.result.reason;
  EXPECT_LT(o.result.constraint_error, 1.0);
}

TEST(FailureRecovery, AFailedStartSaysWhyWhereAndWhenAndKnowsNoConstraintError) {
  // The first guess of the transfer at 2700 m/s flies through ALTMAX before its apogee event:
  // the search ends at once, saying the cause, the phase and the time, with the constraint
  // error not known (NaN), not 0, and the constraint's value not known either.
  input::Deck deck = read(transfer(R"($SEARCH INDVR = 'DELV', INDPH = 2, U = 2700.0, PERT = 0.01,
  DEPVR = 'ALTITO', DEPPH = 3, DEPVAL = 35786033.0, DEPTL = 1.0 $END
)"));
  for (const SearchMethod method : {SearchMethod::pga, SearchMethod::slsqp, SearchMethod::davidon}) {
    const Outcome o = search(deck, method);
    EXPECT_FALSE(o.result.converged);
    EXPECT_NE(o.result.reason.find("the starting point failed: the trajectory was aborted before event 3 (ALTITO "
                                   "there is not known): ALTMAX = 36000000 m reached"),
              std::string::npos)
        << o.result.reason;
    EXPECT_NE(o.result.reason.find("at t = "), std::string::npos) << o.result.reason;
    EXPECT_NE(o.result.reason.find("in the phase of event 2"), std::string::npos) << o.result.reason;
    EXPECT_TRUE(std::isnan(o.result.constraint_error));
    ASSERT_EQ(o.result.final_values.constraint_values.size(), 1u);
    EXPECT_TRUE(std::isnan(o.result.final_values.constraint_values[0]));
    ASSERT_EQ(o.failures.size(), 1u);  // the start, reported as any failure
    EXPECT_EQ(o.failures[0].u, std::vector<double>{2700.0});
  }
}

}  // namespace
}  // namespace openpost::optimize
