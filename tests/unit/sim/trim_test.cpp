// Static trim flown (manual Eqs. VI-18 to VI-26): a gimballed engine balancing an offset fixed
// engine while the c.g. moves with the weight, against the closed form; the failure when the
// gimbal limit is passed; a deck without trimming engines.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "fly_deck.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

// Free space (mu = 1e-20 m^3/s^2, no atmosphere). Engine 1 (2e5 N, fixed) thrusts along x_B from
// 2 m above the c.g. line: a nose-down moment T_M1P = T1 (0 - 2) = -4e5 N m (Eq. VI-20). Engine 2
// (1e6 N, trimming) is on that line at x = 40 m; the c.g. moves aft as the weight W falls,
// XCG = 20 - 1e-4 W (the table CG). Eq. VI-21 with Dz = 0: T_M2P = T2 (40 - XCG) sin i_p, so the
// trim is i_p = asin(4e5 / (1e6 (40 - XCG))). The flow is 1.2e6 / 300 = 4000 N/s.
std::string trimmed_deck(const std::string& extra = "ENGTRM(2) = .TRUE.,") {
  return R"($GENDAT
  PLANET = 'SPHERE', MU = 1.0E-20, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  XI = 1.0E7, YI = 0.0, ZI = 0.0, VXI = 0.0, VYI = 0.0, VZI = 0.0,
  INTEG = 'RK8', DT = 1.0,
  WGTSG = 1.0E5, WPROPI = 9.0E4, TVAC = 2.0E5, 1.0E6, ISPV = 300.0, 300.0,
  XENG = 30.0, 40.0, ZENG = 2.0, 0.0,
  TRIM = 'PITCH', XCGT = 'CG', YCG = 0.0, ZCG = 0.0,
  PRNT = 'TIME', 'TRIMIP', 'TMYB', 'TTMYB', )" +
         extra + R"(
  FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 20.0 $END
$TABLE NAME = 'CG', ARGS = 'WEIGHT', X = 0.0, 1.0E5, F = 20.0, 10.0 $END
)";
}

double trim_angle(double weight_N) { return std::asin(4.0e5 / (1.0e6 * (40.0 - (20.0 - 1.0e-4 * weight_N)))); }

TEST(Trim, GimbalFollowsTheMovingCentreOfGravity) {
  const FlightResult result = fly_text(trimmed_deck());
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  // W = 1e5 - 4000 t: 1e5 N at event 1, 2e4 N at t = 20 s (RK8 integrates the constant flow exactly).
  EXPECT_NEAR(at_event(result, 1, "WEIGHT"), 2.0e4, 1e-6);
  for (std::size_t k : {0u, 1u}) {
    const double weight = at_event(result, k, "WEIGHT");
    const double ip = trim_angle(weight);
    // The balance is converged to 1e-10 of the terms (4e5 N m each): 8e-5 N m, or ~4e-12 rad on
    // d(T_M2P)/d(i_p) ~ 2e7 N m; 1e-10 rad leaves room.
    EXPECT_NEAR(at_event(result, k, "TRIMIP"), ip, 1e-10) << k;
    EXPECT_NEAR(at_event(result, k, "XCG"), 20.0 - 1.0e-4 * weight, 1e-12) << k;
    EXPECT_DOUBLE_EQ(at_event(result, k, "TTMYB"), -4.0e5) << k;
    EXPECT_NEAR(at_event(result, k, "TMYB"), 4.0e5, 1e-4) << k;
    // The propulsion flies engine 2 at the trim angle (Eq. V-13), engine 1 along x_B.
    EXPECT_NEAR(at_event(result, k, "FTZB"), 1.0e6 * std::sin(ip), 1e-6) << k;
    EXPECT_NEAR(at_event(result, k, "FTXB"), 2.0e5 + 1.0e6 * std::cos(ip), 1e-6) << k;
  }
  // 0.76 deg at the start, 1.04 deg at 20 s: the c.g. has moved 8 m aft, closer to engine 2.
  EXPECT_GT(at_event(result, 1, "TRIMIP"), at_event(result, 0, "TRIMIP") + 0.2 * std::numbers::pi / 180.0);
}

TEST(Trim, PassingTheGimbalLimitStopsTheFlightWithPhaseAndTime) {
  // TRIMLP = 0.9 deg is reached when 40 - XCG = 4e5 / (1e6 sin 0.9 deg), W = 54,700 N, t = 11.3 s:
  // the step from t = 11 s fails.
  const FlightResult result = fly_text(trimmed_deck("ENGTRM(2) = .TRUE., TRIMLP = 0.9,"));
  ASSERT_EQ(result.end, FlightEnd::failed);
  ASSERT_TRUE(result.failure.has_value());
  EXPECT_EQ(result.failure->id, "SIM_STEP_FAILED");
  EXPECT_NE(result.failure->message.find("phase of event 1 at t = 11 s"), std::string::npos) << result.failure->message;
  EXPECT_NE(result.failure->message.find("static trim in pitch failed"), std::string::npos) << result.failure->message;
  EXPECT_NE(result.failure->message.find("(TRIMLP/TRIMLY = 0.9 deg)"), std::string::npos) << result.failure->message;
}

TEST(Trim, FlapTrimSetsTheDeflectionTheForceTablesRead) {
  // Level flight at 10 km, alpha = 0, no engines. CL = 0.3 + 0.005 DELFP and CM = 0.04 - 0.005 DELFP
  // (DELFP in deg; linear tables), CD = 0.1; the c.g. 0.4 m aft of and 0.1 m above the reference,
  // LREF = 3 m. Eq. VI-19 at alpha = 0 (C_N = C_L, C_A = C_D), divided by q S:
  //   3 (0.04 - 0.005 d) + 0.4 (0.3 + 0.005 d) - 0.1 * 0.1 = 0  ->  d = 0.23 / 0.013 deg,
  // whatever q is.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'US1976',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 10000.0, VELR = 250.0, GAMMAR = 0.0, AZVELR = 90.0,
  WGTSG = 1.0E5, AERO = 'LIFTDRAG', SREF = 20.0, LREF = 3.0, ALPHA = 0.0,
  CDT = 'CD', CLT = 'CL', CMT = 'CM',
  TRIM = 'PITCH', TRIMOD = 'FLAPS', XCG = 10.4, ZCG = 0.2, XREF = 10.0, ZREF = 0.1,
  DT = 0.5, FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 5.0 $END
$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, F = 0.1 $END
$TABLE NAME = 'CL', ARGS = 'DELFP', X = -20.0, 20.0, F = 0.2, 0.4 $END
$TABLE NAME = 'CM', ARGS = 'DELFP', X = -20.0, 20.0, F = 0.14, -0.06 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double deflection_rad = 0.23 / 0.013 * std::numbers::pi / 180.0;
  for (std::size_t k : {0u, 1u}) {
    // Converged to 1e-10 of the terms (~0.31 q S): ~4e-11 rad on the slope 0.745 q S per rad.
    EXPECT_NEAR(at_event(result, k, "DELFP"), deflection_rad, 1e-9) << k;
    EXPECT_NEAR(at_event(result, k, "CL"), 0.3 + 0.005 * 0.23 / 0.013, 1e-9) << k;
    EXPECT_NEAR(at_event(result, k, "CM"), 0.04 - 0.005 * 0.23 / 0.013, 1e-9) << k;
    EXPECT_EQ(at_event(result, k, "DELFY"), 0.0) << k;
    EXPECT_EQ(at_event(result, k, "TRIMIP"), 0.0) << k;
    EXPECT_GT(at_event(result, k, "DYNP"), 1.0e3) << k;
  }
}

TEST(Trim, ADeckWithoutTrimmingEnginesIsADeckError) {
  const std::optional<Diagnostic> problem = test::deck_error(test::read_test_deck(trimmed_deck("")));
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->id, "TRIM_NO_TRIMMING_ENGINE");
}

}  // namespace
}  // namespace openpost::sim
