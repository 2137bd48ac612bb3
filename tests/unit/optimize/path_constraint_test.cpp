// Path constraints (docs/optimize.md, section 17): an inequality on a peak variable holds along
// the whole flight, for every method; the integrated-violation form (a user variable
// max(0, g)^2 integrated by INTGV) serves the penalty methods. The problem has a closed form: the
// fastest vertical launch from the surface of the point-mass sphere whose apex stays at or below
// h_max = 400 km, v0 = sqrt(2 mu (1/R - 1/(R + h_max))).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/search.hpp"
#include "openpost/optimize/trajectory_model.hpp"
#include "openpost/planet/presets.hpp"

namespace openpost::optimize {
namespace {

constexpr double kMu = planet::kSphere.mu_m3_s2;  // the deck's PLANET = 'SPHERE'
constexpr double kRadius = planet::kSphere.equatorial_radius_m;
constexpr double kApexLimit = 400000.0;
const double kBestSpeed = std::sqrt(2.0 * kMu * (1.0 / kRadius - 1.0 / (kRadius + kApexLimit)));  // 2718.8 m/s

// The launch at VELR (the variable), flown to its fall back to the surface, maximizing VELR
// subject to `constraint`.
std::string launch_deck(std::string_view method, std::string_view vardefs, std::string_view integrands,
                        std::string_view constraint) {
  return fmt::format(R"({}
$GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  GCLAT = 0.0, LONG = 0.0, ALTITO = 0.0, VELR = 2000.0, GAMMAR = 90.0, AZVELR = 0.0,
  WGTSG = 9806.65, INTEG = 'RK8', DT = 10.0, {} FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'ALTITO', VALUE = 0.0, CRDIR = 'DECREASING' $END
$SEARCH SRCHM = '{}', MAXITR = 200, OPT = 'MAX', OPTVAR = 'VELR', OPTPH = 1, WOPT = 1.0E-3,
  INDVR = 'VELR', INDPH = 1, PERT = 1.0E-3, UMIN = 1000.0, UMAX = 4000.0, {} $END
)",
                     vardefs, integrands, method, constraint);
}

SearchResult search(const std::string& text, std::string_view method) {
  Diagnostics out;
  std::optional<input::Deck> deck = input::read_deck_text(text, "path.deck", out);
  for (const Diagnostic& d : out.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!deck) throw std::runtime_error("the test deck does not read");
  const input::SearchDefinition definition = input::search_definition(*deck);
  const TrajectoryModel model(*deck, definition);
  SearchSettings settings;
  settings.max_iterations = definition.max_iterations;
  const SearchResult r = solve(*search_method(method), model, problem_spec(definition), settings);
  std::printf("%s: %s; %zu iterations, %zu trajectories, v0 = %.6f m/s (closed form %.6f)\n",
              std::string(method).c_str(), r.reason.c_str(), r.iterations, r.evaluations, r.u[0], kBestSpeed);
  return r;
}

// MAX(ALTITO) <= 400 km at the final event: the apex, located inside its 10 s step. Tolerance:
// DEPTL = 1 m on the apex is dh/dv0 = v0 / g ~ 300 s away from the closed form, 1 m / 300 s =
// 3.3e-3 m/s; 0.01 m/s leaves room for the methods' own stopping tests.
TEST(PathConstraint, PeakInequalityForEveryMethodThatTakesInequalities) {
  for (std::string_view method : {"PGA", "SLSQP"}) {
    const SearchResult r = search(
        launch_deck(method, "", "", "DEPVR = 'MAX(ALTITO)', DEPPH = 2, DEPVAL = 400000.0, IDEPVR = -1, DEPTL = 1.0"),
        method);
    ASSERT_TRUE(r.converged) << method << ": " << r.reason;
    EXPECT_NEAR(r.u[0], kBestSpeed, 0.01) << method;
    EXPECT_LE(r.final_values.constraint_values[0], kApexLimit + 1.0) << method;
  }
}

// The integrated violation: QV = max(0, h - 400 km)^2, its integral INTG1 <= 0 within DEPTL =
// 1 m^2 s. An overshoot dh spends 2 sqrt(2 dh / g) above the limit and gives an integral of
// (16/15) dh^2 sqrt(2 dh / g): 1 m^2 s at dh = 1.3 m, 0.005 m/s of launch speed, the tolerance.
// The penalty is W INTG1^2, smooth through the limit: P2's minimum, where the cost's slope meets the
// penalty's, overshoots by a little, the constraint met and the answer the closed form's; the
// method converges there (docs/optimize.md, sections 6 and 17). Before, its line search stalled
// without reaching P2's stationarity, and it said so.
TEST(PathConstraint, IntegratedViolationForAPenaltyMethod) {
  const SearchResult r = search(launch_deck("STEEPEST", "$VARDEF NAME = 'QV', EXPR = 'max(0, ALTITO - 400000)^2' $END",
                                            "INTGV = 'QV',",
                                            "DEPVR = 'INTG1', DEPPH = 2, DEPVAL = 0.0, IDEPVR = -1, DEPTL = 1.0"),
                                "STEEPEST");
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], kBestSpeed, 0.005);
  EXPECT_LE(r.final_values.constraint_values[0], 1.0);
}

}  // namespace
}  // namespace openpost::optimize
