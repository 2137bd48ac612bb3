// Generalized acceleration steering flown (Eqs. V-66 to V-68, docs/steering.md): a lifting vehicle
// holding AZB = -1 g by its angle of attack, a rocket holding ASM = 3 g by its throttle, checked
// on every printed row, and the failures and deck errors with their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "fly_deck.hpp"
#include "openpost/core/constants.hpp"
#include "openpost/input/deck_reader.hpp"

namespace openpost::sim {
namespace {

using test::fly_text;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTolerance = 1e-6;  // GATOL's default, 1e-6 of the deck unit (m/s^2)

struct Rows : TrajectoryObserver {
  std::vector<VariableValues> rows;
  void row(const VariableValues& v, std::optional<double>) override { rows.push_back(v); }
};

double at(const VariableValues& v, std::string_view name) { return v[*find_variable(name)]; }

// A glider at 40 km, 3000 m/s, horizontal, in an exponential atmosphere; C_L = 0.05 per deg of
// alpha, C_D = 0.2. Lift of 1 g (alpha ~ 8.6 deg at the start) exceeds gravity less the
// centrifugal term, so it climbs and slows and alpha must grow. `more` adds inputs to event 1.
std::string glider(std::string_view more) {
  return std::string(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'EXPONENTIAL', RHO0 = 1.225, HSCALE = 7200.0,
  GCLAT = 0.0, LONG = 0.0, ALTITO = 40000.0, VELA = 3000.0, GAMMAA = 0.0, AZVELA = 90.0,
  WGTSG = 9806.65, SREF = 1.0, AERO = 'LIFTDRAG', CLT = 'CL', CDT = 'CD', ALPHA = 5.0,
  GASTR = .TRUE., GACTL = 'ALPHA', GAVAR = 'AZB', GAVAL = -9.80665,
  DT = 0.5, PRNC = 1.0, PRNT = 'TIME', FESN = 2,
)") + std::string(more) + R"(
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 60.0 $END
$TABLE NAME = 'CL', ARGS = 'ALPHA', X = -10.0, 30.0, F = -0.5, 1.5 $END
$TABLE NAME = 'CD', ARGS = 'ALPHA', X = -10.0, 30.0, F = 0.2, 0.2 $END
)";
}

// The angle of attack that gives AZB = -(q S / m)(C_L cos a + C_D sin a) = -g0 at dynamic
// pressure q, by bisection on [0, 30] deg (the left side grows with a there).
double alpha_for_one_g(double q_Pa) {
  const auto azb = [&](double a) { return -(q_Pa / 1000.0) * (0.05 * (a / kDeg) * std::cos(a) + 0.2 * std::sin(a)); };
  double lo = 0.0, hi = 30.0 * kDeg;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (azb(mid) > -kStandardGravity_m_s2 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(AccelerationSteering, AlphaHoldsTheNormalAccelerationAtOneGOnEveryRow) {
  Rows rows;
  const FlightResult result = fly_text(glider(""), &rows);
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_GE(rows.rows.size(), 61u);
  for (const VariableValues& v : rows.rows) {
    const double t = at(v, "TIME");
    // The equation holds to its tolerance, and GAERR1 is the residual over the tolerance.
    ASSERT_NEAR(at(v, "AZB"), -kStandardGravity_m_s2, kTolerance) << "t = " << t;
    EXPECT_NEAR(at(v, "GAERR1"), (at(v, "AZB") + kStandardGravity_m_s2) / kTolerance, 1e-6) << "t = " << t;
    // The angle is the root of the force equation at the printed dynamic pressure: the residual
    // 1e-6 m/s^2 over dAZB/dalpha (~ q S / m x 2.9 per rad >= 30 m/s^2 per rad) is < 1e-7 rad.
    EXPECT_NEAR(at(v, "ALPHA"), alpha_for_one_g(at(v, "DYNP")), 1e-7) << "t = " << t;
  }
  // Not a trivial hold: the vehicle climbs into thinner air and alpha grows by degrees.
  EXPECT_GT(at(rows.rows.back(), "ALPHA") - at(rows.rows.front(), "ALPHA"), 1.0 * kDeg);
  EXPECT_NEAR(at(rows.rows.front(), "ALPHA"), 8.6 * kDeg, 0.3 * kDeg);
}

TEST(AccelerationSteering, TheThrottleHoldsTheSensedAccelerationAtThreeGOnAnAscent) {
  // A vertical ascent in vacuum (body x along the launch vertical: inertial Euler angles 0): the
  // sensed acceleration is the thrust's, eta T_vac / m = 3 g0, so dm/dt = -eta T_vac / (g0 Isp) =
  // -3 m / Isp and m = m0 exp(-3 t / Isp); then eta = 3 g0 m / T_vac = 0.6 exp(-t / 100 s).
  // The equation's tolerance 1e-6 m/s^2 is 3.4e-8 of the flow, so the mass may drift by
  // (t / 100 s) x 3.4e-8 relative, < 2.1e-8 over 60 s; eta = ASM m / T_vac then errs by at most
  // 2e-8 + 1e-8. RK4 at 1 s on an exponential of 100 s adds ~1e-12 relative.
  Rows rows;
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 0.0, VELR = 0.0,
  WGTSG = 1.0E5, WPROPI = 5.0E4, TVAC = 5.0E5, ISPV = 300.0,
  STEER = 'INERTIAL', ROLPC = 0.0, YAWPC = 0.0, PITPC = 0.0,
  GASTR = .TRUE., GACTL = 'ETA', GAVAR = 'ASM', GAVAL = 29.41995,
  DT = 1.0, PRNC = 1.0, PRNT = 'TIME', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 60.0 $END
)", &rows);
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_GE(rows.rows.size(), 61u);
  for (const VariableValues& v : rows.rows) {
    const double t = at(v, "TIME");
    ASSERT_NEAR(at(v, "ASM"), 3.0 * kStandardGravity_m_s2, kTolerance) << "t = " << t;
    EXPECT_NEAR(at(v, "ETA"), 0.6 * std::exp(-t / 100.0), 3e-8) << "t = " << t;
    const double mass_kg = 1.0E5 / kStandardGravity_m_s2 * std::exp(-t / 100.0);
    EXPECT_NEAR(at(v, "MASS"), mass_kg, 2.1e-8 * mass_kg) << "t = " << t;
  }
  EXPECT_GT(at(rows.rows.back(), "ALTITO"), 30000.0);  // an ascent: ~ (3 - 1) g t^2 / 2 = 35 km
}

input::Deck read_unchecked(const std::string& text) {
  Diagnostics diagnostics;
  std::optional<input::Deck> deck = input::read_deck_text(text, "test.deck", diagnostics);
  if (!deck) throw std::runtime_error("the test deck does not read");
  return std::move(*deck);
}

FlightResult fly_unchecked(const std::string& text) { return test::fly_deck(read_unchecked(text), nullptr); }

// The deck error that `openpost check` finds (nothing is flown); the text of an empty
// diagnostic when there is none, which the callers' expectations then report.
Diagnostic refused(const std::string& text) {
  return test::deck_error(read_unchecked(text)).value_or(Diagnostic{});
}

TEST(AccelerationSteeringErrors, AnAngleBoundThatStopsTheHoldEndsTheFlightWithTheEquationAndControls) {
  // Alpha grows from 8.6 deg as the glider climbs; bounded at 10 deg, the hold fails in flight.
  const FlightResult result = fly_unchecked(glider("GAMAX = 10.0,"));
  ASSERT_EQ(result.end, FlightEnd::failed);
  ASSERT_TRUE(result.failure.has_value());
  EXPECT_EQ(result.failure->id, "SIM_STEP_FAILED");
  const std::string& reason = result.reason;
  EXPECT_NE(reason.find("the trajectory stopped in the phase of event 1 at t = "), std::string::npos) << reason;
  EXPECT_NE(reason.find("cannot meet its equations within the controls' bounds (GAMIN, GAMAX): AZB = "),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find("(target -9.80665 m/s^2, residual "), std::string::npos) << reason;
  EXPECT_NE(reason.find("controls ALPHA = 10 deg; ALPHA is held at its bound"), std::string::npos) << reason;
  EXPECT_GT(result.final_values[variable_id("TIME")], 1.0);
}

TEST(AccelerationSteeringErrors, ControlsAndEquationsMustPair) {
  const Diagnostic problem = refused(glider("GACTL(2) = 'BNKANG',"));
  EXPECT_EQ(problem.severity, Severity::error);
  EXPECT_EQ(problem.loc.line, 5u);  // at GACTL, where the group set it (line 5 of the deck)
  EXPECT_NE(problem.message.find("generalized acceleration steering (GASTR) in the phase of event 1 has 2 controls "
                               "(GACTL) and 1 equations (GAVAR)"),
            std::string::npos)
      << problem.message;
}

TEST(AccelerationSteeringErrors, AControlOutsideThePhasesAngleSetIsRefused) {
  const Diagnostic problem = refused(glider("GACTL = 'PITI',"));
  EXPECT_EQ(problem.severity, Severity::error);
  EXPECT_NE(problem.message.find("GACTL(1) = 'PITI' in the phase of event 1 is not a control of generalized "
                               "acceleration steering: the controls are the phase's steering angles, ALPHA, BETA "
                               "and BNKANG (STEER), and the throttle ETA"),
            std::string::npos)
      << problem.message;
}

TEST(AccelerationSteeringErrors, TheThrottleNeedsAnEngine) {
  const Diagnostic problem = refused(glider("GACTL = 'ETA',"));
  EXPECT_EQ(problem.severity, Severity::error);
  EXPECT_NE(problem.message.find("GACTL(1) = 'ETA' in the phase of event 1 is not a control of generalized "
                               "acceleration steering: the throttle ETA needs an engine that is on"),
            std::string::npos)
      << problem.message;
}

TEST(AccelerationSteeringErrors, AnEquationOnAnIntegralIsRefused) {
  // The manual's example of what the option cannot do: hold the altitude (an integral).
  const Diagnostic problem = refused(glider("GAVAR = 'ALTITO', GAVAL = 40000.0,"));
  EXPECT_EQ(problem.severity, Severity::error);
  EXPECT_NE(problem.message.find("GAVAR(1) = 'ALTITO' in the phase of event 1 is not computed from the forces"),
            std::string::npos)
      << problem.message;
}

}  // namespace
}  // namespace openpost::sim
