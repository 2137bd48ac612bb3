// Mass properties, propulsion and velocity losses through the engine (manual Eqs. V-1 to V-13,
// VII-28 to VII-30), against closed forms: the rocket equation, exact weight bookkeeping at
// staging, Eq. V-6 at sea level, and the identity of the velocity-loss budget.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fly_deck.hpp"
#include "openpost/core/constants.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

// A vehicle far from a planet of negligible gravity (mu = 1e-20 m^3/s^2: g ~ 1e-34 m/s^2), at
// rest, with no atmosphere: thrust alone accelerates it.
const std::string kFreeSpace = R"(
  PLANET = 'SPHERE', MU = 1.0E-20, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  XI = 1.0E7, YI = 0.0, ZI = 0.0, VXI = 0.0, VYI = 0.0, VZI = 0.0,
  INTEG = 'RK8', DT = 1.0,
)";

TEST(Propulsion, VacuumBurnGivesTheRocketEquation) {
  // 2000 N at Isp 300 s for 100 s: W_dot = 2000/300 N/s; dV = Isp g0 ln(m0/mf). RK8 at 1 s
  // integrates ln(m0/(m0 - mdot t)) to ~1e-14 relative; 1e-9 leaves room for rounding only.
  const FlightResult result = fly_text("$GENDAT" + kFreeSpace + R"(
  WGTSG = 10000.0, WPROPI = 5000.0, TVAC = 2000.0, ISPV = 300.0, FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 100.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double consumed_N = 2000.0 / 300.0 * 100.0;
  const double dv = 300.0 * kStandardGravity_m_s2 * std::log(10000.0 / (10000.0 - consumed_N));
  EXPECT_NEAR(at_event(result, 1, "VELI"), dv, 1e-9 * dv);
  EXPECT_NEAR(at_event(result, 1, "WELCON"), consumed_N, 1e-9);
  EXPECT_NEAR(at_event(result, 1, "WPROP"), 5000.0 - consumed_N, 1e-9);
  EXPECT_NEAR(at_event(result, 1, "WEIGHT"), 10000.0 - consumed_N, 1e-9);
  EXPECT_NEAR(at_event(result, 1, "WDOT"), -2000.0 / 300.0, 1e-12);
  // The ideal velocity is the whole change here; the thrust is along the velocity: no losses.
  EXPECT_NEAR(at_event(result, 1, "VIDEAL"), dv, 1e-9 * dv);
  EXPECT_NEAR(at_event(result, 1, "TVLR"), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(at_event(result, 1, "ISP"), 300.0);
  // Eq. VII-29 with the propellant left: g0 Isp ln(W / (W - W_PR)).
  const double weight = 10000.0 - consumed_N;
  EXPECT_NEAR(at_event(result, 1, "DVMAR"),
              kStandardGravity_m_s2 * 300.0 * std::log(weight / (weight - (5000.0 - consumed_N))), 1e-6);
}

TEST(Propulsion, ScaledThrustAndIspFlyTheRocketEquationOfTheScaledEngine) {
  // The burn above with THRSCL = 1.1 and ISPSCL = 1.25: 2200 N at Isp 375 s, so the weight flow
  // is 2200/375 N/s (1.1/1.25 of the nominal); event 2 sets THRSCL = 1 again for 10 s more.
  const FlightResult result = fly_text("$GENDAT" + kFreeSpace + R"(
  WGTSG = 10000.0, WPROPI = 5000.0, TVAC = 2000.0, ISPV = 300.0, THRSCL = 1.1, ISPSCL = 1.25, FESN = 3 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 100.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 110.0, THRSCL = 1.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double flow = 1.1 * 2000.0 / (1.25 * 300.0);
  const double dv = 375.0 * kStandardGravity_m_s2 * std::log(10000.0 / (10000.0 - 100.0 * flow));
  EXPECT_DOUBLE_EQ(at_event(result, 1, "THRUST"), 2200.0);
  EXPECT_NEAR(at_event(result, 1, "WDOT"), -flow, 1e-12);
  EXPECT_DOUBLE_EQ(at_event(result, 1, "ISP"), 375.0);
  EXPECT_NEAR(at_event(result, 1, "VELI"), dv, 1e-9 * dv);
  EXPECT_NEAR(at_event(result, 1, "WELCON"), 100.0 * flow, 1e-9);
  EXPECT_DOUBLE_EQ(at_event(result, 2, "THRUST"), 2000.0);
  EXPECT_DOUBLE_EQ(at_event(result, 2, "ISP"), 375.0);  // ISPSCL carried
}

TEST(Propulsion, StagingDropsExactlyTheJettisonWeights) {
  // Event 2 drops WJETT; event 3 is burnout (WPROP = 0), where the engine stops, the propellant
  // left is jettisoned and the structure from a mass fraction lambda = 0.8 (Eq. V-5:
  // W_P (1/lambda - 1) = 1250 N); event 4 loads a new stage (Eq. V-1).
  const FlightResult result = fly_text("$GENDAT" + kFreeSpace + R"(
  WGTSG = 10000.0, WPROPI = 5000.0, TVAC = 2000.0, ISPV = 300.0, FESN = 4 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0, WJETT = 500.0 $END
$GENDAT EVENT = 3, CRITR = 'WPROP', VALUE = 0.0, ENGON = .FALSE., JETPRP = 'NOW', MFRACT = 'LAMBDA' $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 10.0, WGTSG = 3000.0, WPROPI = 1000.0, ENGON = .TRUE. $END
$TABLE NAME = 'LAMBDA', ARGS = 'TIME', X = 0.0, F = 0.8 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double flow = 2000.0 / 300.0;
  EXPECT_NEAR(at_event(result, 1, "WEIGHT"), 10000.0 - 10.0 * flow - 500.0, 1e-9);
  EXPECT_DOUBLE_EQ(at_event(result, 1, "WJETTM"), 500.0);
  EXPECT_NEAR(at_event(result, 1, "WELCON"), 10.0 * flow, 1e-9);
  // Burnout at W_PR = 0: t = 5000 / flow = 750 s (to the event tolerance on WPROP).
  EXPECT_NEAR(result.events[2].time_s, 750.0, 1e-3);
  // Whatever propellant the located event leaves is jettisoned with it, so the weight after is
  // exact: 10000 - 500 (event 2) - 5000 (burnt or jettisoned) - 1250 (structure).
  EXPECT_NEAR(at_event(result, 2, "WEIGHT"), 3250.0, 1e-8);
  EXPECT_NEAR(at_event(result, 2, "WPROP"), 0.0, 1e-8);
  EXPECT_EQ(at_event(result, 2, "THRUST"), 0.0);
  EXPECT_DOUBLE_EQ(at_event(result, 3, "WEIGHT"), 3000.0);
  EXPECT_DOUBLE_EQ(at_event(result, 3, "WPROP"), 1000.0);
  EXPECT_EQ(at_event(result, 3, "WELCON"), 0.0);
  EXPECT_DOUBLE_EQ(at_event(result, 3, "THRUST"), 2000.0);
}

TEST(Propulsion, SeaLevelThrustIsVacuumThrustLessBackPressure) {
  // On the pad (vertical hold-down) at the 1976 standard's sea level, p = 101325 Pa (to the
  // ~1e-9 m the geodetic height of the pad position comes back with).
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976', HOLDDN = 'VERTICAL',
  GDLAT = 28.5, LONG = -80.6, ALTITO = 0.0, VELR = 0.0,
  WGTSG = 2.0E6, WPROPI = 1.5E6, TVAC = 1.0E6, 1.5E6, ISPV = 300.0, 310.0, AE = 0.8, 1.1, FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 0, "PRES"), 101325.0, 1e-6);
  EXPECT_NEAR(at_event(result, 0, "THRUST"), 2.5e6 - (0.8 + 1.1) * at_event(result, 0, "PRES"), 1e-8);
  EXPECT_DOUBLE_EQ(at_event(result, 0, "TVAC"), 2.5e6);
  EXPECT_NEAR(at_event(result, 0, "WDOT"), -(1.0e6 / 300.0 + 1.5e6 / 310.0), 1e-9);
  EXPECT_NEAR(at_event(result, 0, "ISPV"), 2.5e6 / (1.0e6 / 300.0 + 1.5e6 / 310.0), 1e-9);
}

TEST(Propulsion, LossBudgetAddsUpToTheSpeedChange) {
  // Eq. VII-28 with every loss present: J2 gravity, the 1976 atmosphere with drag and lift at
  // alpha = 5 deg (thrust off the velocity), back-pressure. The inertial budget is an identity
  // of the integrals, so it holds to the integration error (RK8 at 0.1 s: ~1e-10 of dV).
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  GDLAT = 28.5, LONG = -80.6, ALTITO = 100.0, VELR = 100.0, GAMMAR = 80.0, AZVELR = 90.0,
  WGTSG = 2.0E6, WPROPI = 1.5E6, TVAC = 3.0E6, ISPV = 300.0, AE = 1.0,
  AERO = 'LIFTDRAG', SREF = 20.0, CDT = 'CD', CLT = 'CL', ALPHA = 5.0,
  INTEG = 'RK8', DT = 0.1, FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 60.0 $END
$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, 2.0, F = 0.3, 0.5, 0.4 $END
$TABLE NAME = 'CL', ARGS = 'MACH', X = 0.0, F = 0.1 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double dv = at_event(result, 1, "VELI") - at_event(result, 0, "VELI");
  EXPECT_GT(dv, 300.0);
  EXPECT_NEAR(at_event(result, 1, "DVLOSS"), dv, 1e-6 * dv);
  for (const char* loss : {"TVLR", "DLR", "GLR", "ATLR"}) EXPECT_GT(at_event(result, 1, loss), 1.0) << loss;
}

TEST(Propulsion, JetThrustFollowsTheCorrectedTables) {
  // Eq. V-11 at 11 km, Mach 0.8: T = (p / 101325) T/delta(M).
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  GDLAT = 45.0, LONG = 10.0, ALTITO = 11000.0, VELA = 236.0, AZVELA = 90.0,
  WGTSG = 1.0E5, ENGMOD = 'JET', TJT = 'TJ', WDJT = 'WJ', FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
$TABLE NAME = 'TJ', ARGS = 'MACH', X = 0.0, 1.0, F = 50000.0, 40000.0 $END
$TABLE NAME = 'WJ', ARGS = 'MACH', X = 0.0, 1.0, F = 8.0, 10.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double mach = at_event(result, 0, "MACH");
  const double delta = at_event(result, 0, "PRES") / 101325.0;
  const double theta = at_event(result, 0, "TEMP") / 288.15;
  EXPECT_NEAR(at_event(result, 0, "THRUST"), delta * (50000.0 - 10000.0 * mach), 1e-9);
  EXPECT_NEAR(at_event(result, 0, "WDOT"), -delta * std::sqrt(theta) * (8.0 + 2.0 * mach), 1e-12);
}

TEST(Propulsion, AnIncompleteEngineIsADeckErrorAtItsData) {
  // Engine 1 has a vacuum thrust but neither Isp nor flow table: the deck reader refuses it,
  // placed at the engine's data (line 6 of the deck: WGTSG and TVAC), before anything is flown.
  Diagnostics d;
  EXPECT_FALSE(input::read_deck_text("$GENDAT" + kFreeSpace + R"(
  WGTSG = 10000.0, TVAC = 2000.0, FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
)", "engine.deck", d).has_value());
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_EQ(d.items()[0].id, "PROPULSION_ENGINE_DATA_MISSING");
  EXPECT_EQ(d.items()[0].loc.line, 6u);
  EXPECT_NE(d.items()[0].message.find("engine 1 (rocket) is on but has no vacuum specific impulse"), std::string::npos)
      << d.items()[0].message;
}

}  // namespace
}  // namespace openpost::sim

namespace openpost::sim {
namespace {

TEST(Impulse, HohmannTransferReachesTheOuterCircle) {
  // Benchmark data README, section 5 (closed form): mu = 398600.4418 km^3/s^2, r1 = 6678.137 km,
  // r2 = 42164.17 km: dv1 = 2.425733 km/s, dv2 = 1.466824 km/s, time of flight 5.27506 h. The
  // published dv are rounded to 0.5 mm/s, which moves the semimajor axis of the transfer by
  // da = (2 a^2 V / mu) dv ~ 15 m and the final orbit's by less: 30 m, e < 1e-6, TOF to 0.5 s.
  const FlightResult result = test::fly_text(R"($GENDAT
  PLANET = 'SPHERE', RE = 6378137.0, RP = 6378137.0, MU = 3.986004418E14, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 300000.0, ALTA = 300000.0, INC = 28.5, TRUAN = 0.0,
  WGTSG = 10000.0, INTEG = 'RK8', DT = 10.0, FESN = 4 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 0.0, DELV = 2425.733, ISPDV = 300.0 $END
$GENDAT EVENT = 3, CRITR = 'TRUAN', VALUE = 180.0, DELV = 1466.824, ISPDV = 300.0 $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 3600.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(result.events[2].time_s, 5.27506 * 3600.0, 0.5);
  EXPECT_NEAR(test::at_event(result, 3, "SEMJAX"), 42164170.0, 30.0);
  EXPECT_LT(test::at_event(result, 3, "ECCEN"), 1e-6);
  // Eq. VI-16 for each burn: W_p = W (1 - exp(-dV / (g0 Isp))).
  const double c = 300.0 * kStandardGravity_m_s2;
  const double w1 = 10000.0 * std::exp(-2425.733 / c);
  EXPECT_NEAR(test::at_event(result, 1, "WPIMP"), 10000.0 - w1, 1e-9);
  EXPECT_NEAR(test::at_event(result, 2, "WEIGHT"), w1 * std::exp(-1466.824 / c), 1e-9);
  // The budget still adds up across impulses: VIDEAL holds both, the coast's gravity loss the rest.
  EXPECT_NEAR(test::at_event(result, 3, "VIDEAL"), 2425.733 + 1466.824, 1e-9);
  const double dv = test::at_event(result, 3, "VELI") - test::at_event(result, 0, "VELI");
  EXPECT_NEAR(test::at_event(result, 3, "DVLOSS"), dv, 1e-6 * std::abs(dv));
}

TEST(Impulse, PropellantGivenGivesTheRocketEquationVelocity) {
  // Eq. VI-15: dV = g0 Isp ln(W / (W - W_p)) = 300 g0 ln(10000 / 8000), along the velocity.
  const FlightResult result = test::fly_text(R"($GENDAT
  PLANET = 'SPHERE', MU = 1.0E-20, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  XI = 1.0E7, YI = 0.0, ZI = 0.0, VXI = 0.0, VYI = 0.0, VZI = 100.0, INTEG = 'RK8', DT = 1.0,
  WGTSG = 10000.0, FESN = 2 $END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0, WPDELV = 2000.0, ISPDV = 300.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double dv = 300.0 * kStandardGravity_m_s2 * std::log(10000.0 / 8000.0);
  EXPECT_NEAR(test::at_event(result, 1, "DVIMP"), dv, 1e-9);
  EXPECT_NEAR(test::at_event(result, 1, "VELI"), 100.0 + dv, 1e-9);
  EXPECT_NEAR(test::at_event(result, 1, "WEIGHT"), 8000.0, 1e-9);
}

}  // namespace
}  // namespace openpost::sim
