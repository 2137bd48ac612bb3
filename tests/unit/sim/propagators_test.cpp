// The propagators of manual Section VI flown through the engine (INTEG per phase): CVODE's
// variable-step Adams, Laplace's two-body f and g, Encke's method and the true-anomaly step,
// each against Shanks' RK8 at a short step (the reference) and against closed forms
// (docs/integrators.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <fmt/format.h>
#include <numbers>
#include <string>

#include "fly_deck.hpp"
#include "openpost/core/linear_algebra.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

constexpr double kMu = 3.986004418e14;  // WGS 84's, also the SPHERE preset's

Vec3 position(const FlightResult& r, std::size_t k) {
  return {at_event(r, k, "XI"), at_event(r, k, "YI"), at_event(r, k, "ZI")};
}
Vec3 velocity(const FlightResult& r, std::size_t k) {
  return {at_event(r, k, "VXI"), at_event(r, k, "VYI"), at_event(r, k, "VZI")};
}

// A 400 x 600 km orbit at 51.6 deg over WGS 84 with J2, for a day (event 2), with the
// integration inputs `integration`. Event 3 would be the first descent through 450 km after
// 80 000 s: a located event to compare.
std::string j2_day(const std::string& integration) {
  return fmt::format(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'NONE',
  ALTP = 400000.0, ALTA = 600000.0, INC = 51.6, LAN = 30.0, ARGP = 40.0, TRUAN = 0.0,
  {}
  PRNT = 'XI', 'YI', 'ZI', 'VXI', 'VYI', 'VZI', FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 80000.0 $END
$GENDAT EVENT = 3, CRITR = 'ALTITO', VALUE = 450000.0, CRDIR = 'DECREASING' $END
)",
                     integration);
}

struct Outcome {
  Vec3 r, v;
  double event_time_s;
  std::size_t steps;
};
Outcome fly_j2(const std::string& integration) {
  const FlightResult r = fly_text(j2_day(integration));
  EXPECT_EQ(r.end, FlightEnd::final_event) << integration << ": " << r.reason;
  return {position(r, 2), velocity(r, 2), r.events.at(2).time_s, r.steps};
}

TEST(Propagators, EveryMethodFliesTheJ2OrbitOfTheReference) {
  // The reference: Shanks' RK8 at 5 s (its error over the day, from 5 s to 2.5 s, is below 1 mm).
  const Outcome reference = fly_j2("INTEG = 'RK8', DT = 5.0,");
  struct Case {
    const char* inputs;
    double position_m;  // allowed distance from the reference when the event occurs
    double event_s;     // allowed event-time difference
  };
  // Each tolerance is a few times the measured difference (printed), far below what a wrong
  // J2 or a wrong restart would give (km). CVODE controls the local error only: at RELTOL 1e-12
  // its global drift over these 15 orbits is 0.41 m (ABSTOL 1e-6 on the metres).
  for (const Case& c : {
           Case{"INTEG = 'ADAMS', DT = 60.0, RELTOL = 1.0E-12, ABSTOL = 1.0E-6,", 2.0, 5e-4},  // 0.41 m, 1.1e-4 s
           Case{"INTEG = 'ENCKE', ENCKEM = 'RK4', DT = 30.0,", 0.3, 2e-5},  // measured 0.063 m, 5e-6 s
           Case{"INTEG = 'ENCKE', ENCKEM = 'RK8', DT = 60.0,", 1e-4, 1e-8},  // 5.3e-6 m, 9e-10 s
           Case{"INTEG = 'RK8', DTRUAN = 2.0,", 1e-4, 1e-8},                 // 1.7e-6 m, 1.9e-9 s
       }) {
    const Outcome o = fly_j2(c.inputs);
    const double dr = (o.r - reference.r).norm(), dtime = o.event_time_s - reference.event_time_s;
    std::printf("%-45s %6zu steps: %.3e m, event %.3e s from RK8 at 5 s\n", c.inputs, o.steps, dr, dtime);
    EXPECT_LT(dr, c.position_m) << c.inputs;
    EXPECT_NEAR(dtime, 0.0, c.event_s) << c.inputs;
  }
}

TEST(Propagators, EnckeIsFarMoreAccurateThanCowellAtTheSameStep) {
  // The weakly perturbed orbit (J2 ~ 1e-3 of the central term): Encke's RK4 integrates only the
  // deviation from the osculating conic, so at 60 s it is far closer to the reference than RK4
  // integrating the whole acceleration (the manual: about four times faster for equal accuracy).
  const Outcome reference = fly_j2("INTEG = 'RK8', DT = 5.0,");
  const Outcome cowell = fly_j2("INTEG = 'RK4', DT = 60.0,");
  const Outcome encke = fly_j2("INTEG = 'ENCKE', DT = 60.0,");
  const double cowell_error = (cowell.r - reference.r).norm(), encke_error = (encke.r - reference.r).norm();
  std::printf("at 60 s: RK4 %.3e m, Encke-RK4 %.3e m (%.0f times closer)\n", cowell_error, encke_error,
              cowell_error / encke_error);
  EXPECT_LT(encke_error * 100.0, cowell_error);
}

TEST(Propagators, EveryMethodFliesADragDecayingLowOrbit) {
  // A 100 kg sphere-like satellite (C_D 2.2 on 1 m^2) from a 200 km circle over WGS 84 with J2
  // and the 1976 atmosphere, for 20 000 s: drag takes some 10 km of altitude. Encke's deviation
  // now carries the drag too; Adams steps through the changing air. Each against RK8 at 5 s.
  const auto decay = [](const std::string& integration) {
    return fly_text(fmt::format(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  ALTP = 200000.0, ALTA = 200000.0, INC = 28.5, TRUAN = 0.0,
  WGTSG = 980.665, AERO = 'LIFTDRAG', SREF = 1.0, CDT = 'CD',
  {}
  PRNT = 'XI', 'YI', 'ZI', 'VXI', 'VYI', 'VZI', 'ALTITO', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 20000.0 $END
$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 40.0, F = 2.2, 2.2 $END
)",
                                integration));
  };
  const FlightResult reference = decay("INTEG = 'RK8', DT = 5.0,");
  ASSERT_EQ(reference.end, FlightEnd::final_event) << reference.reason;
  const double lost_m = at_event(reference, 0, "ALTITO") - at_event(reference, 1, "ALTITO");
  std::printf("drag decay: %.0f m of altitude lost in 20 000 s\n", lost_m);
  EXPECT_GT(lost_m, 1000.0);
  struct Case {
    const char* inputs;
    double position_m;  // a few times the measured distance from the reference (printed)
  };
  // Measured 0.047 m, 6.7e-5 m and 2.5e-4 m.
  for (const Case& c : {Case{"INTEG = 'ADAMS', DT = 30.0, RELTOL = 1.0E-12, ABSTOL = 1.0E-6,", 0.2},
                        Case{"INTEG = 'ENCKE', ENCKEM = 'RK8', DT = 30.0,", 1e-3},
                        Case{"INTEG = 'ENCKE', DT = 10.0,", 2e-3}}) {
    const FlightResult r = decay(c.inputs);
    ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
    const double dr = (position(r, 1) - position(reference, 1)).norm();
    std::printf("%-45s %6zu evaluations: %.3e m from RK8 at 5 s\n", c.inputs, r.derivative_evaluations, dr);
    EXPECT_LT(dr, c.position_m) << c.inputs;
  }
}

TEST(Propagators, AdamsConvergesToTheReferenceAsItsToleranceFalls) {
  const Outcome reference = fly_j2("INTEG = 'RK8', DT = 5.0,");
  double previous = std::numeric_limits<double>::infinity();
  for (const double tolerance : {1e-6, 1e-8, 1e-10, 1e-12}) {
    const Outcome o = fly_j2(fmt::format("INTEG = 'ADAMS', DT = 60.0, RELTOL = {:g}, ABSTOL = 1.0E-9,", tolerance));
    const double error = (o.r - reference.r).norm();
    std::printf("ADAMS RELTOL %g: %.3e m\n", tolerance, error);
    EXPECT_LT(error, previous * 1.01) << tolerance;
    previous = error;
  }
  EXPECT_LT(previous, 0.5);  // measured 0.135 m at RELTOL 1e-12, ABSTOL 1e-9
}

TEST(Propagators, LaplaceIsExactForTwoBodyMotion) {
  // A hyperbolic flyby (v_inf 10.9 km/s, perigee 6400 km up) and an ellipse flown for 100 periods by f and g: energy
  // and angular momentum stay at their start values but for rounding; the flyby matches RK8 at a
  // short step.
  const std::string flyby = R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  XI = 15000000.0, YI = -60000000.0, ZI = 0.0, VXI = 0.0, VYI = 11500.0, VZI = 500.0,
  {}
  PRNT = 'XI', 'YI', 'ZI', 'VXI', 'VYI', 'VZI', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10000.0 $END
)";
  const FlightResult laplace = fly_text(fmt::format(fmt::runtime(flyby), "INTEG = 'LAPLACE', DT = 600.0,"));
  const FlightResult rk8 = fly_text(fmt::format(fmt::runtime(flyby), "INTEG = 'RK8', DT = 2.0,"));
  ASSERT_EQ(laplace.end, FlightEnd::final_event) << laplace.reason;
  ASSERT_EQ(rk8.end, FlightEnd::final_event) << rk8.reason;
  const auto energy = [](const Vec3& r, const Vec3& v) { return 0.5 * v.squaredNorm() - kMu / r.norm(); };
  EXPECT_GT(energy(position(laplace, 0), velocity(laplace, 0)), 0.0);  // hyperbolic
  EXPECT_LT((position(laplace, 1) - position(rk8, 1)).norm(), 1e-3);
  EXPECT_NEAR(energy(position(laplace, 1), velocity(laplace, 1)) / energy(position(laplace, 0), velocity(laplace, 0)),
              1.0, 1e-13);

  const double a = 6371007.1809 + 0.5 * (500e3 + 2500e3);
  const double period = 2.0 * std::numbers::pi * std::sqrt(a * a * a / kMu);
  const FlightResult ellipse = fly_text(fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 500000.0, ALTA = 2500000.0, INC = 30.0, TRUAN = 0.0, INTEG = 'LAPLACE', DT = 977.0,
  PRNT = 'XI', 'YI', 'ZI', 'VXI', 'VYI', 'VZI', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = {:.17g} $END
)",
                                                    100.0 * period));
  ASSERT_EQ(ellipse.end, FlightEnd::final_event) << ellipse.reason;
  const Vec3 r0 = position(ellipse, 0), v0 = velocity(ellipse, 0), r1 = position(ellipse, 1), v1 = velocity(ellipse, 1);
  EXPECT_NEAR(energy(r1, v1) / energy(r0, v0), 1.0, 1e-13);
  EXPECT_NEAR(r1.cross(v1).norm() / r0.cross(v0).norm(), 1.0, 1e-13);
  EXPECT_LT((r1 - r0).norm(), 1e-3);  // back at perigee after 100 periods
}

TEST(Propagators, LaplaceRefusesAPhaseThatIsNotACoastAsADeckError) {
  const input::Deck deck = test::read_test_deck(j2_day("INTEG = 'LAPLACE', DT = 60.0,"));
  const std::optional<Diagnostic> problem = test::deck_error(deck);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->id, "SIM_LAPLACE_NOT_COASTING");
  // At INTEG, the input that asks for the two-body propagator.
  EXPECT_EQ(problem->loc.line, deck.phases[0].inputs.find(input::input_id("INTEG"))->loc.line);
}

TEST(Propagators, TheTrueAnomalyStepTakesEqualAnglesOfTheConic) {
  // Eq. VI-35 on an eccentric two-body orbit: DTRUAN = 10 deg makes 36 steps per period whatever
  // the speed along it (and a 37th of the rounding left before the event at the period), and one
  // period still closes the orbit (RK8 on steps of 10 deg).
  const double a = 6371007.1809 + 0.5 * (500e3 + 5000e3);
  const double period = 2.0 * std::numbers::pi * std::sqrt(a * a * a / kMu);
  const FlightResult r = fly_text(fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 500000.0, ALTA = 5000000.0, INC = 30.0, TRUAN = 0.0, INTEG = 'RK8', DTRUAN = 10.0,
  PRNT = 'XI', 'YI', 'ZI', 'VXI', 'VYI', 'VZI', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = {:.17g} $END
)",
                                              period));
  ASSERT_EQ(r.end, FlightEnd::final_event) << r.reason;
  EXPECT_GE(r.steps, 36U);
  EXPECT_LE(r.steps, 37U);
  EXPECT_LT((position(r, 1) - position(r, 0)).norm(), 1.0);
}

TEST(Propagators, AdamsFliesNescCaseSixAsRk4Does) {
  // NESC check case 6 (examples/nesc_case6_sphere_drop.deck, RK4 at 0.1 s; docs/validation.md)
  // flown by Adams: the drop through the atmosphere ends where RK4's does.
  const auto fly_case6 = [](const std::string& integration) {
    return fly_text(fmt::format(R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 30000.0, VELR = 0.0,
  WGTSG = 32.174049, SREF = 0.1963495, AERO = 'LIFTDRAG', CDT = 'CD_SPHERE',
  {}
  PRNT = 'ALTITO', 'VELR', 'XI', 'YI', 'ZI', FESN = 100,
$END
$GENDAT EVENT = 100, CRITR = 'TIME', VALUE = 30.0 $END
$TABLE NAME = 'CD_SPHERE', ARGS = 'MACH', X = 0.0, 10.0, F = 0.1, 0.1 $END
)",
                                integration));
  };
  const FlightResult rk4 = fly_case6("INTEG = 'RK4', DT = 0.01,");
  const FlightResult adams = fly_case6("INTEG = 'ADAMS', DT = 0.1, RELTOL = 1.0E-12, ABSTOL = 1.0E-9,");
  ASSERT_EQ(rk4.end, FlightEnd::final_event) << rk4.reason;
  ASSERT_EQ(adams.end, FlightEnd::final_event) << adams.reason;
  // RK4 at 0.01 s is within 1e-8 ft of its 0.005 s result here; Adams at 1e-12 agrees to 1e-6 ft.
  EXPECT_NEAR(at_event(adams, 1, "ALTITO"), at_event(rk4, 1, "ALTITO"), 1e-5);
  EXPECT_NEAR(at_event(adams, 1, "VELR"), at_event(rk4, 1, "VELR"), 1e-6);
}

}  // namespace
}  // namespace openpost::sim
