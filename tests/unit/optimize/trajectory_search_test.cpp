// The search on trajectory problems with closed-form answers (docs/optimize.md): a deck's
// $SEARCH flown by each method. The first impulse of the coplanar transfer from a 300 km circular orbit
// to the geostationary radius (benchmark data README section 5: mu = 398600.4418 km^3/s^2,
// r1 = 6678.137 km, r2 = 42164.17 km), along the velocity (zero angle of attack, no planet
// rotation): targeted, and optimized under an inequality.
#include <gtest/gtest.h>

#include "method_name.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <numbers>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/decomposition.hpp"
#include "openpost/optimize/pga.hpp"
#include "openpost/optimize/search.hpp"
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
  PLANET = 'SPHERE', RE = 6378137.0, RP = 6378137.0, MU = 3.986004418E14, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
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

SearchResult search(const TrajectoryModel& model, SearchMethod method) {
  const input::SearchDefinition& d = model.definition();
  SearchSettings settings;
  settings.max_iterations = d.max_iterations;
  settings.cost_tolerance = d.cost_tolerance;
  settings.variable_tolerance = d.variable_tolerance;
  const SearchResult r = solve(method, model, problem_spec(d), settings);
  std::printf("%s: %s; %zu iterations, %zu trajectories\n", std::string(method_description(method)).c_str(),
              r.reason.c_str(), r.iterations, r.evaluations);
  return r;
}

using test::method_name;

// examples/hohmann_transfer_search.deck: the two-impulse transfer problem of
// PgaFindsHohmannsTransferAmongTwoImpulseTransfers.
std::string read_text(const std::string& example) {
  std::ifstream in(std::filesystem::path(OPENPOST_EXAMPLES_DIR) / example);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

input::Deck read_example(const std::string& name) { return read(read_text(name)); }

input::Deck two_impulse_transfer() { return read_example("hohmann_transfer_search.deck"); }

class Targeting : public testing::TestWithParam<SearchMethod> {};
class Optimizing : public testing::TestWithParam<SearchMethod> {};

TEST_P(Targeting, TargetsTheTransferApogeeWithTheFirstImpulse) {
  // Targeting only: DELV at event 2 such that the apogee altitude after it is r2 - R_E, to 1 m.
  // ALTA on the event's plus side is the conic of the state just after the impulse (no
  // integration), d ALTA / d dv = 2 a^2 V / mu ~ 2.4e4 s: dv to ~1e-4 m/s; 1e-3 m/s asked.
  const input::Deck deck = read(orbit(3) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2300.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH MAXITR = 50, INDVR = 'DELV', INDPH = 2, PERT = 0.01,
        DEPVR = 'ALTA', DEPPH = 2, DEPVAL = 35786033.0, DEPTL = 1.0 $END
)");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model, GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kDv1, 1e-3);
  EXPECT_NEAR(r.final_values.constraint_values[0], kR2 - kRe, 1.0);
}

INSTANTIATE_TEST_SUITE_P(TrajectorySearch, Targeting,
                         testing::Values(SearchMethod::slsqp, SearchMethod::pga, SearchMethod::target), method_name);

TEST_P(Optimizing, TheLeastImpulseThatReachesTheApogeeIsHohmanns) {
  // Minimize the ideal velocity (VIDEAL, the impulse) at the final event subject to an apogee
  // altitude of at least r2 - R_E: the inequality is active at the optimum, the first Hohmann
  // impulse. Started 300 m/s high; dv to 1e-3 m/s as above (the cost is the variable itself).
  const input::Deck deck = read(orbit(3) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2700.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH MAXITR = 50, OPT = 'MIN', OPTVAR = 'VIDEAL', OPTPH = 3, WOPT = 0.001,
        INDVR = 'DELV', INDPH = 2, PERT = 0.01,
        DEPVR = 'ALTA', DEPPH = 2, DEPVAL = 35786033.0, DEPTL = 1.0, IDEPVR = 1 $END
)");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model, GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kDv1, 1e-3);
  EXPECT_NEAR(r.final_values.cost, kDv1, 1e-3);
  EXPECT_GE(r.final_values.constraint_values[0], kR2 - kRe - 1.0);
}

class Bounded : public testing::TestWithParam<SearchMethod> {};

TEST_P(Bounded, AnUpperBoundHoldsTheVariable) {
  // Maximize the apogee altitude with DELV <= UMAX = 2000 m/s: the optimum is on the bound.
  const input::Deck deck = read(orbit(3) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 1500.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH MAXITR = 30, OPT = 'MAX', OPTVAR = 'ALTA', OPTPH = 2, WOPT = 1.0E-7,
        INDVR = 'DELV', INDPH = 2, PERT = 0.01, UMAX = 2000.0 $END
)");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model, GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_DOUBLE_EQ(r.u[0], 2000.0);
}

// A penalty method too: the problem has no constraint, so P2 is the cost.
INSTANTIATE_TEST_SUITE_P(TrajectorySearch, Bounded,
                         testing::Values(SearchMethod::slsqp, SearchMethod::pga, SearchMethod::davidon), method_name);

INSTANTIATE_TEST_SUITE_P(TrajectorySearch, Optimizing,
                         testing::Values(SearchMethod::slsqp, SearchMethod::pga, SearchMethod::steepest_descent,
                                         SearchMethod::conjugate_gradient, SearchMethod::davidon),
                         method_name);

// examples/transfer_burn_search.deck as written (SLSQP) and under every other method. The
// constraint, ALTA >= GEO within 1 m, is d ALTA / d dv ~ 6.1e4 s from the impulse: met, the impulse is
// within 2e-5 m/s of Hohmann's; 0.01 m/s asked. Before issue 25 the penalty methods stalled near
// 2430 m/s for every PENWT from 1 to 1e6 (docs/optimize.md, section 6).
class TransferExample : public testing::TestWithParam<SearchMethod> {};

TEST_P(TransferExample, EveryMethodFindsHohmannsFirstImpulse) {
  std::string text = read_text("transfer_burn_search.deck");
  const std::string as_written = "SRCHM = 'SLSQP'";
  const std::size_t at = text.rfind(as_written);  // the $SEARCH group's, after the comments
  ASSERT_NE(at, std::string::npos);
  text.replace(at, as_written.size(), "SRCHM = '" + method_name(testing::TestParamInfo<SearchMethod>(GetParam(), 0)) + "'");
  const input::Deck deck = read(text);
  const TrajectoryModel model(deck, input::search_definition(deck));
  ASSERT_EQ(search_method(model.definition().method), GetParam());
  const SearchResult r = search(model, GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kDv1, 0.01);
  EXPECT_NEAR(r.final_values.cost, kDv1, 0.01);
  EXPECT_GE(r.final_values.constraint_values[0], kR2 - kRe - 1.0);
  std::printf("transfer example, %s: %.6f m/s (%.1e from Hohmann's), %zu iterations, %zu trajectories\n",
              method_name(testing::TestParamInfo<SearchMethod>(GetParam(), 0)).c_str(), r.u[0], r.u[0] - kDv1,
              r.iterations, r.evaluations);
}

INSTANTIATE_TEST_SUITE_P(TrajectorySearch, TransferExample,
                         testing::Values(SearchMethod::slsqp, SearchMethod::pga, SearchMethod::steepest_descent,
                                         SearchMethod::conjugate_gradient, SearchMethod::davidon),
                         method_name);

TEST(TrajectorySearch, PgaFindsHohmannsTransferAmongTwoImpulseTransfers) {
  // From the 300 km circle to the circle r2, two impulses: DELV at event 2 (along the velocity),
  // then, at the true anomaly VALUE of event 3, DELV pitched by DVINCP. Minimize their total
  // (VIDEAL at the final event) with the vehicle on the circle r2 just after the second burn:
  // ALTITO = r2 - R_E (100 m), GAMMAI = 0 (0.001 deg), VELI = sqrt(mu / r2) (0.01 m/s). (Not
  // ALTA = ALTP = r2 - R_E: apogee and perigee are a (1 +- |e|), which has a kink at the circle.)
  // Four variables, three constraints. Among coplanar two-impulse transfers between circles with
  // r2 / r1 = 6.3 < 11.94, Hohmann's is the least (Vallado, Fundamentals of Astrodynamics and
  // Applications, section 6.3): tangential burns half an orbit apart, dv1 + dv2 = 3892.56 m/s.
  // Started 10 deg short, 2 % off in each impulse and 2 deg off in the pitch. The cost is flat to
  // second order in the span, so it is asked to 0.01 deg and the pitch to 0.01 deg; the impulses
  // to 1e-3 m/s as in the one-impulse problems.
  const input::Deck deck = two_impulse_transfer();
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model, SearchMethod::pga);
  ASSERT_TRUE(r.converged) << r.reason;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  EXPECT_NEAR(r.final_values.cost, kDv1 + kDv2, 2e-3);
  EXPECT_NEAR(r.u[0], kDv1, 1e-3);
  EXPECT_NEAR(r.u[1], kDv2, 1e-3);
  EXPECT_NEAR(r.u[2] * kDeg, 0.0, 0.01);
  EXPECT_NEAR(r.u[3] * kDeg, 180.0, 0.01);
  std::printf("two-impulse transfer: dv %.5f m/s (Hohmann %.5f), span %.6f deg, pitch %.6f deg\n", r.final_values.cost,
              kDv1 + kDv2, r.u[3] * kDeg, r.u[2] * kDeg);
}

class CircularTarget : public testing::TestWithParam<SearchMethod> {};

TEST_P(CircularTarget, EccenZeroIsMetThroughItsSmoothComponents) {
  // Circularize the transfer orbit 5 deg before its apogee: the second impulse and its pitch
  // such that ECCEN = 0 to 1e-5 just after it. ECCEN has a kink at 0: targeted as itself, PGA
  // and TARGET zigzag round the circle for 50 iterations and end 7155 tolerances off. As ECOSTA
  // = 0 and ESINTA = 0 (each to 1e-5 / sqrt(2)), smooth, every method meets it in a few
  // iterations; the impulse is the closed form's |V_circ - V| at that point, sqrt(v_r^2 +
  // (sqrt(mu / r) - v_t)^2) on the transfer ellipse (p = 2 r1 r2 / (r1 + r2), e = (r2 - r1) /
  // (r1 + r2)), to 0.05 m/s: an eccentricity 1e-5 is a speed error of ~1e-5 v, 0.03 m/s.
  const input::Deck deck = read(orbit(4) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2425.73271, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TRUAN', VALUE = 175.0, DELV = 1400.0, ISPDV = 300.0, DVINCP = 2.0 $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 600.0 $END
$SEARCH MAXITR = 50, INDVR = 'DELV', 'DVINCP', INDPH = 3, 3, PERT = 0.01, 1.0E-4,
        DEPVR = 'ECCEN', DEPPH = 3, DEPVAL = 0.0, DEPTL = 1.0E-5 $END
)");
  const input::SearchDefinition d = input::search_definition(deck);
  ASSERT_EQ(d.constraints.size(), 2u);
  EXPECT_EQ(variable_info(d.constraints[0].variable).name, "ECOSTA");
  EXPECT_EQ(variable_info(d.constraints[1].variable).name, "ESINTA");
  const TrajectoryModel model(deck, d);
  const SearchResult r = search(model, GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_LE(r.iterations, 6u);
  const std::vector<double>& e = r.final_values.constraint_values;
  EXPECT_LE(std::hypot(e[0], e[1]), 1e-5);
  const double p = 2.0 * kR1 * kR2 / (kR1 + kR2), ecc = (kR2 - kR1) / (kR1 + kR2), nu = 175.0 * std::numbers::pi / 180.0;
  const double r3 = p / (1.0 + ecc * std::cos(nu)), v_r = std::sqrt(kMu / p) * ecc * std::sin(nu),
               v_t = std::sqrt(kMu / p) * (1.0 + ecc * std::cos(nu));
  EXPECT_NEAR(r.u[0], std::hypot(v_r, std::sqrt(kMu / r3) - v_t), 0.05);
}

INSTANTIATE_TEST_SUITE_P(TrajectorySearch, CircularTarget,
                         testing::Values(SearchMethod::target, SearchMethod::pga, SearchMethod::slsqp), method_name);

TEST(TrajectorySearch, TheLeastTransferToTheCircleAsEccenZeroIsHohmanns) {
  // examples/circular_orbit_search.deck: the two-impulse transfer above with the final circle
  // asked for as ALTITO = r2 - R_E and ECCEN = 0 (1e-6), not as the radius, flight-path angle
  // and speed. PGA converges to Hohmann's total as above (2e-3 m/s); with ECCEN's target at
  // 1E-300, where nothing splits it, it does not converge in the deck's 30 iterations.
  const input::Deck deck = read_example("circular_orbit_search.deck");
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model, SearchMethod::pga);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.final_values.cost, kDv1 + kDv2, 2e-3);
  EXPECT_NEAR(r.u[0], kDv1, 1e-3);
  EXPECT_NEAR(r.u[1], kDv2, 1e-3);
}

class AscentTargeting : public testing::TestWithParam<SearchMethod> {};

TEST_P(AscentTargeting, AVacuumAscentHitsItsApogeePerigeeAndInclination) {
  // examples/delta3_ascent.deck without its atmosphere, cut off after a stage-2 burn of VALUE
  // seconds: from the deck's own steering (a 545 x 185 km orbit at 27.5 deg) to 400 x 200 km at
  // 30 deg, varying the pitch-over rate, the stage-2 pitch rate, both yaws (the launch azimuth)
  // and the burn's duration: five variables, three constraints, each to its tolerance.
  std::string text = read_text("delta3_ascent.deck");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("ATMOS = 'EXPONENTIAL', RHO0 = 1.225, HSCALE = 7200.0,", "ATMOS = 'NONE',");
  replace("CRITR = 'ALTP', VALUE = 185000.0, ENGON(4)", "CRITR = 'TDURP', VALUE = 490.0, ENGON(4)");
  text.append(R"(
$SEARCH MAXITR = 30,
  INDVR = 'PITPC(2)', 'YAWPC', 'PITPC(2)', 'YAWPC', 'VALUE', INDPH = 2, 1, 5, 5, 6,
  PERT = 1.0E-5, 1.0E-4, 1.0E-6, 1.0E-4, 1.0E-3,
  DEPVR = 'ALTA', 'ALTP', 'INC', DEPPH = 6, 6, 6,
  DEPVAL = 400000.0, 200000.0, 30.0, DEPTL = 100.0, 100.0, 0.001 $END
)");
  const input::Deck deck = read(text);
  const TrajectoryModel model(deck, input::search_definition(deck));
  const SearchResult r = search(model, GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.final_values.constraint_values[0], 400000.0, 100.0);
  EXPECT_NEAR(r.final_values.constraint_values[1], 200000.0, 100.0);
  EXPECT_NEAR(r.final_values.constraint_values[2] * 180.0 / std::numbers::pi, 30.0, 0.001);
  std::printf("vacuum ascent targeted (%s): %zu iterations, %zu trajectories\n",
              testing::UnitTest::GetInstance()->current_test_info()->name(), r.iterations, r.evaluations);
}

INSTANTIATE_TEST_SUITE_P(TrajectorySearch, AscentTargeting,
                         testing::Values(SearchMethod::target, SearchMethod::pga, SearchMethod::slsqp), method_name);

TEST(TrajectorySearch, TheDeckGivesScalesSegmentsAndVaryingTargets) {
  // USCALE reaches the problem; INDSEG, DEPSEG, TGTVAR, JACFR and NRITR the search definition.
  const input::Deck deck = read(orbit(3) + R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2300.0, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 60.0 $END
$SEARCH INDVR = 'DELV', 'VALUE', INDPH = 2, 3, PERT = 0.01, 0.01, USCALE = 2.0, INDSEG = 1, 0,
        DEPVR = 'ALTA', DEPPH = 2, DEPVAL = 35786033.0, DEPTL = 1.0, DEPSEG = 1, TGTVAR = 1,
        JACFR = 0.25, NRITR = 7 $END
)");
  const input::SearchDefinition d = input::search_definition(deck);
  ASSERT_EQ(d.independents.size(), 2U);
  EXPECT_EQ(d.independents[0].scale_si, 2.0);
  EXPECT_FALSE(d.independents[1].scale_si);
  EXPECT_EQ(problem_spec(d).variables[0].scale, 2.0);
  EXPECT_EQ(d.independents[0].segment, 1U);
  EXPECT_EQ(d.independents[1].segment, 0U);
  EXPECT_EQ(d.constraints[0].segment, 1U);
  EXPECT_TRUE(d.constraints[0].target_varies);
  EXPECT_TRUE(d.decomposed());
  EXPECT_EQ(d.jacobian_reuse, 0.25);
  EXPECT_EQ(d.max_newton_iterations, 7U);
}

TEST(TrajectorySearch, DecompositionFindsHohmannsTransferThroughTheApoapsisTarget) {
  // examples/hohmann_decomposition.deck: the two-impulse problem partitioned as Appendix A does.
  // Segment 1: DELV of event 2 puts ALTA (just after it) on a target that is a master variable;
  // segment 2: DELV and DVINCP of event 3 give GAMMAI = 0 and VELI = sqrt(mu / r2); master: the
  // true anomaly VALUE of event 3 and the apoapsis target, with ALTITO = r2 - R_E there, for the
  // least VIDEAL. The answer is Hohmann's: the apoapsis target on r2 - R_E, the burn at 180 deg.
  // The segment constraints hold to their tolerances (VELI 0.01 m/s, GAMMAI 0.001 deg), so the
  // total may fall short of Hohmann's by up to about 0.01 m/s; the span is flat to second order,
  // asked to 0.01 deg; the apoapsis target to 200 m (ALTITO's tolerance, 100 m, at a flat 180 deg).
  const input::Deck deck = read_example("hohmann_decomposition.deck");
  const input::SearchDefinition d = input::search_definition(deck);
  ASSERT_TRUE(d.decomposed());
  const TrajectoryModel trajectories(deck, d);
  const DecomposedModel model(trajectories, problem_spec(d),
                              {.variable_segment = {1, 2, 2, 0},
                               .constraint_segment = {1, 2, 2, 0},
                               .target_varies = {true, false, false, false},
                               .jacobian_reuse = d.jacobian_reuse,
                               .max_newton_iterations = d.max_newton_iterations});
  SearchSettings settings;
  settings.max_iterations = d.max_iterations;
  const SearchResult r = solve_pga(model, model.master_spec(), settings);
  ASSERT_TRUE(r.converged) << r.reason;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  EXPECT_NEAR(r.final_values.cost, kDv1 + kDv2, 0.01);
  EXPECT_NEAR(r.u[0] * kDeg, 180.0, 0.01);
  EXPECT_NEAR(r.u[1], kR2 - kRe, 200.0);
  const std::vector<double> x = model.full_variables(r.final_values);
  EXPECT_NEAR(x[0], kDv1, 0.01);
  EXPECT_NEAR(x[1], kDv2, 0.01);
  std::printf("decomposed two-impulse transfer: dv %.5f m/s (Hohmann %.5f), span %.6f deg, %zu iterations, %zu "
              "trajectories\n", r.final_values.cost, kDv1 + kDv2, r.u[0] * kDeg, r.iterations, r.evaluations);
}

TEST(TrajectorySearch, TargetingFindsTheHohmannRendezvousWithTheTargetVehicle) {
  // examples/rendezvous_search.deck: the target on the 600 km circle of the vehicle's plane, placed
  // to meet the far side of a Hohmann transfer from 300 km. TARGET finds the two burns and the
  // half-orbit coast that bring the vehicle onto the target at rest in its orbital frame
  // (DRRAD = DRALG = 0 to 0.1 m, DVALG = 0 to 1e-4 m/s): Hohmann's, to the accuracy those
  // tolerances allow (0.1 m of offset is ~1e-4 m/s of impulse and ~1e-3 s of coast).
  constexpr double kMuHere = 3.986004418e14, kReHere = 6378137.0;
  const double r1 = kReHere + 300e3, r2 = kReHere + 600e3, a = 0.5 * (r1 + r2);
  const double dv1 = std::sqrt(kMuHere / r1) * (std::sqrt(2.0 * r2 / (r1 + r2)) - 1.0);
  const double dv2 = std::sqrt(kMuHere / r2) * (1.0 - std::sqrt(2.0 * r1 / (r1 + r2)));
  const double coast = std::numbers::pi * std::sqrt(a * a * a / kMuHere);
  const input::Deck deck = read_example("rendezvous_search.deck");
  const input::SearchDefinition d = input::search_definition(deck);
  const TrajectoryModel model(deck, d);
  const SearchResult r = search(model, SearchMethod::target);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], dv1, 1e-3);
  EXPECT_NEAR(r.u[1], coast, 0.01);
  EXPECT_NEAR(r.u[2], dv2, 1e-3);
  std::printf("rendezvous: dv1 %.6f (Hohmann %.6f) m/s, coast %.4f (%.4f) s, dv2 %.6f (%.6f) m/s\n", r.u[0], dv1,
              r.u[1], coast, r.u[2], dv2);
}

TEST(TrajectorySearch, ResumedAndParallelPerturbedTrajectoriesGiveTheSameJacobianWithFewerSteps) {
  // The sensitivities of the two-impulse problem at its start, by perturbed trajectories flown
  // from the start on one thread, flown on from the checkpoints (sim::resume_point) on one thread
  // and on two: the same Jacobian and cost gradient, bit for bit. DELV of event 2 resumes at
  // event 2 (t = 0) and VALUE of event 3 at event 2, its primary predecessor: nothing saved;
  // DELV and DVINCP of event 3 resume at event 3, after the transfer's 1900 steps: about half of
  // the perturbed trajectories' steps are saved.
  const input::Deck deck = two_impulse_transfer();
  const input::SearchDefinition d = input::search_definition(deck);
  const TrajectoryModel full(deck, d, PerturbedFlights::from_start), resumed(deck, d, PerturbedFlights::resumed);
  const ProblemSpec spec = problem_spec(d);
  const WeightedProblem full_problem(full, spec), resumed_problem(resumed, spec);
  const WeightedPoint at_full = full_problem.evaluate(full_problem.start());
  const WeightedPoint at_resumed = resumed_problem.evaluate(resumed_problem.start());
  const std::size_t nominal_steps = full_problem.work();
  const Sensitivities from_start = full_problem.sensitivities(at_full, DifferenceScheme::forward, 1);
  const Sensitivities serial = resumed_problem.sensitivities(at_resumed, DifferenceScheme::forward, 1);
  const std::size_t resumed_steps = resumed_problem.work() - nominal_steps;
  const Sensitivities parallel = resumed_problem.sensitivities(at_resumed, DifferenceScheme::forward, 2);
  ASSERT_FALSE(from_start.failure || serial.failure || parallel.failure);
  EXPECT_EQ(serial.jacobian, from_start.jacobian);
  EXPECT_EQ(serial.cost_gradient, from_start.cost_gradient);
  EXPECT_EQ(parallel.jacobian, from_start.jacobian);
  EXPECT_EQ(parallel.cost_gradient, from_start.cost_gradient);
  const std::size_t full_steps = full_problem.work() - nominal_steps;
  const double saved = 1.0 - static_cast<double>(resumed_steps) / static_cast<double>(full_steps);
  std::printf("perturbed trajectories: %zu steps from the start, %zu resumed: %.1f %% saved\n", full_steps,
              resumed_steps, 100.0 * saved);
  EXPECT_GT(saved, 0.45);
  EXPECT_LT(saved, 0.55);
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
