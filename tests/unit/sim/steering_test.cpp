// Steering decks flown (docs/steering.md): each law reproduces its commanded angle history, the
// constant terms carry across events, rate steering matches the equivalent angular steering, and
// the deck problems are refused with their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "fly_deck.hpp"
#include "openpost/input/deck_reader.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

constexpr double kDeg = std::numbers::pi / 180.0;

// A vacuum coast over a spherical, rotating Earth (the attitude does not act on it): the laws'
// angles are compared with their formulas. Events located on TIME land on it to rounding, so
// angles agree to ~1e-13 rad (the RK4 state error never enters: the angles read TIME, or the
// velocity whose value at the event is itself read back).
const std::string kCoast = R"(
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  GDLAT = 28.5, LONG = -80.6, ALTITO = 100000.0, VELR = 2000.0, GAMMAR = 10.0, AZVELR = 90.0,
  WGTSG = 1000.0, DT = 0.5,
)";

TEST(AngularSteering, PitchPolynomialInTimeFromTheLaunchFrame) {
  // PITI = 90 - 1.5 t + 0.01 t^2 deg; at t = 10: 90 - 15 + 1 = 76 deg; roll and yaw stay 0.
  const FlightResult result = fly_text("$GENDAT" + kCoast + R"(
  STEER = 'INERTIAL', PITPC = 90.0, -1.5, 0.01, PITPCV = 'TIME', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 0, "PITI"), 90.0 * kDeg, 1e-15);
  EXPECT_NEAR(at_event(result, 1, "PITI"), 76.0 * kDeg, 1e-13);
  EXPECT_NEAR(at_event(result, 1, "ROLI"), 0.0, 1e-13);
  EXPECT_NEAR(at_event(result, 1, "YAWI"), 0.0, 1e-13);
}

TEST(AngularSteering, AlphaPolynomialInVelocityInTheDecksUnits) {
  // ENGLISH deck: ALPPC(2) is deg per ft/s, so ALPHA = 2 + 0.001 VELI[ft/s] deg whatever the SI
  // value of VELI (the coefficient is converted once, at set-up).
  const FlightResult result = fly_text(R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 300000.0, VELR = 6000.0, WGTSG = 1000.0, DT = 0.5,
  ALPPC = 2.0, 0.001, ALPPCV = 'VELI', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 20.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  for (std::size_t k = 0; k < 2; ++k) {
    const double veli_ft_s = at_event(result, k, "VELI") / 0.3048;
    EXPECT_NEAR(at_event(result, k, "ALPHA"), (2.0 + 0.001 * veli_ft_s) * kDeg, 1e-14);
  }
}

TEST(AngularSteering, RelativePitchByTableYawByPolynomialRollHeld) {
  // Separate channels on the relative Euler angles: pitch from a table of TIME (linear, 10 -> 30
  // deg over 0..20 s: 25 deg at 15 s), yaw = 45 + 2 t deg, roll 5 deg.
  const FlightResult result = fly_text("$GENDAT" + kCoast + R"(
  STEER = 'RELATIVE', PITLAW = 'TABLE', PITTAB = 'PITCH', YAWPC = 45.0, 2.0, ROLPC = 5.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 15.0 $END
$TABLE NAME = 'PITCH', ARGS = 'TIME', X = 0.0, 20.0, F = 10.0, 30.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 1, "PITR"), 25.0 * kDeg, 1e-13);
  EXPECT_NEAR(at_event(result, 1, "YAWR"), 75.0 * kDeg, 1e-13);
  EXPECT_NEAR(at_event(result, 1, "ROLR"), 5.0 * kDeg, 1e-15);
}

TEST(AngularSteering, PiecewiseLinearReachesItsValueAtTheLaterEvent) {
  // Pitch from 80 deg at event 1 to 20 deg when event 3 (ALTITO = 103 km, on the climb) occurs,
  // linear in ALTITO; event 2 at t = 1 s is in between and changes nothing. Event 3 is located to
  // its criterion tolerance, 1e-6 m: 2e-8 deg on the slope of 0.02 deg/m, so 1e-9 rad.
  const FlightResult result = fly_text("$GENDAT" + kCoast + R"(
  STEER = 'INERTIAL', PITLAW = 'LINEAR', PITPC = 80.0, PITPLE = 3, PITPLV = 20.0, FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
$GENDAT EVENT = 3, CRITR = 'ALTITO', VALUE = 103000.0, CRTOL = 1.0E-6 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const double h0 = at_event(result, 0, "ALTITO");
  EXPECT_NEAR(at_event(result, 0, "PITI"), 80.0 * kDeg, 1e-15);
  EXPECT_NEAR(at_event(result, 2, "PITI"), 20.0 * kDeg, 1e-9);
  const double h1 = at_event(result, 1, "ALTITO");
  EXPECT_NEAR(at_event(result, 1, "PITI"), (80.0 + (20.0 - 80.0) / (103000.0 - h0) * (h1 - h0)) * kDeg, 1e-13);
}

TEST(AngularSteering, ConstantTermCarriedKeepsTheAttitudeContinuous) {
  // Pitch 90 - 1 t deg (TIME) to event 2 at 10 s; event 2 sets only the slope, -0.5 deg/s: the
  // constant term is carried, so PITI continues from 80 deg and reaches 75 deg at 20 s. Bank, a
  // channel nobody sets, stays 0.
  const FlightResult result = fly_text("$GENDAT" + kCoast + R"(
  STEER = 'INERTIAL', PITPC = 90.0, -1.0, PITPCV = 'TIME', FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0, PITPC(2) = -0.5 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 20.0 $END
)", nullptr);
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 1, "PITI"), 80.0 * kDeg, 1e-13);
  EXPECT_NEAR(at_event(result, 2, "PITI"), 75.0 * kDeg, 1e-13);
}

TEST(AngularSteering, ConstantAnglesCarryFromAnotherSet) {
  // Aerodynamic steering to event 2 (ALPHA 5 deg), then inertial steering whose angles are not
  // input: they carry the attitude at the event, so the body axes do not jump (every Euler
  // angle and the angle of attack agree at the event, 1e-12 rad: extraction round-trips).
  const FlightResult result = fly_text("$GENDAT" + kCoast + R"(
  ALPHA = 5.0, BNKANG = 30.0, FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0, STEER = 'INERTIAL' $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 20.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  // The event-2 row is the new phase's: its inertial angles held constant; ALPHA follows.
  EXPECT_NEAR(at_event(result, 1, "ALPHA"), 5.0 * kDeg, 1e-12);
  EXPECT_NEAR(at_event(result, 1, "BNKANG"), 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(at_event(result, 2, "PITI"), at_event(result, 1, "PITI"), 1e-15);
  EXPECT_NEAR(at_event(result, 2, "ROLI"), at_event(result, 1, "ROLI"), 1e-15);
}

// Every print row of a flight.
class Rows final : public TrajectoryObserver {
 public:
  void row(const VariableValues& values, std::optional<double>) override { rows.push_back(values); }
  std::vector<VariableValues> rows;
};

// The attitude angles a phase does not steer are computed where the derivative reads them, or
// else with the auxiliary outputs from [IB] (docs/simulation.md): both give the same rows, and an
// event on such an angle is located on it. Here with ALPHA = BETA = BNKANG = 0 and no wind x_B
// lies along the relative velocity, so PITR is the relative flight-path angle GAMMAR.
TEST(AttitudeOutputs, UnsteeredAnglesAreTheSameWhereverTheyAreComputed) {
  const std::string events = R"(
$GENDAT EVENT = 2, CRITR = 'PITR', VALUE = 5.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 3.0 $END
)";
  const std::string lazy = "$GENDAT" + kCoast + "PRNC = 1.0, FESN = 3, $END" + events;
  // An integrand of each unsteered angle makes the derivative compute them all.
  const std::string eager = "$GENDAT" + kCoast + "PRNC = 1.0, FESN = 3, INTGV = 'PITR', 'ROLI', 'ALPTOT', $END" + events;
  Rows lazy_rows, eager_rows;
  const FlightResult a = fly_text(lazy, &lazy_rows);
  const FlightResult b = fly_text(eager, &eager_rows);
  ASSERT_EQ(a.end, FlightEnd::final_event) << a.reason;
  ASSERT_EQ(b.end, FlightEnd::final_event) << b.reason;
  ASSERT_EQ(lazy_rows.rows.size(), eager_rows.rows.size());
  ASSERT_GT(lazy_rows.rows.size(), 10u);
  // The same trajectory (the integrals do not act on it); the angles to rounding, as the two
  // paths form the velocity frame from the same velocity in different orders.
  for (std::size_t k = 0; k < lazy_rows.rows.size(); ++k) {
    EXPECT_EQ(lazy_rows.rows[k][*find_variable("TIME")], eager_rows.rows[k][*find_variable("TIME")]) << "row " << k;
    for (std::string_view name : {"PITR", "YAWR", "ROLR", "PITI", "YAWI", "ROLI", "ALPTOT"})
      EXPECT_NEAR(lazy_rows.rows[k][*find_variable(name)], eager_rows.rows[k][*find_variable(name)], 1e-14)
          << name << " row " << k;
  }
  // The event on PITR: found at the same time both ways, where PITR = GAMMAR = 5 deg (to the
  // location tolerance on the criterion and the rounding of the extraction).
  EXPECT_NEAR(a.events.at(1).time_s, b.events.at(1).time_s, 1e-9);
  EXPECT_NEAR(at_event(a, 1, "GAMMAR"), 5.0 * kDeg, 1e-9);
  EXPECT_NEAR(at_event(a, 1, "PITR"), at_event(a, 1, "GAMMAR"), 1e-12);
  EXPECT_NEAR(at_event(a, 1, "ALPTOT"), 0.0, 1e-12);
}

TEST(RateSteering, ConstantPitchRateFliesTheLinearPitchPolynomial) {
  // Body rate omega_y = -1 deg/s from PITI = 80 deg (roll = yaw = 0): the body turns about its
  // y axis, which is the L frame's y axis, so PITI = 80 - t deg exactly; RK4 on the quaternion
  // (local error ~ (omega h)^5 / 120 ~ 4e-13 per step of 0.5 s) keeps it to 1e-10 over 30 s.
  const std::string tail = R"(
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 13.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 30.0 $END
)";
  const FlightResult rates =
      fly_text("$GENDAT" + kCoast + "STEER = 'RATES', PITPC = 80.0, WYPC = -1.0, FESN = 3,\n$END" + tail);
  const FlightResult angles =
      fly_text("$GENDAT" + kCoast + "STEER = 'INERTIAL', PITPC = 80.0, -1.0, PITPCV = 'TIME', FESN = 3,\n$END" + tail);
  ASSERT_EQ(rates.end, FlightEnd::final_event) << rates.reason;
  ASSERT_EQ(angles.end, FlightEnd::final_event) << angles.reason;
  for (std::size_t k = 0; k < 3; ++k)
    for (const char* name : {"ROLI", "YAWI", "PITI", "ALPHA", "BETA", "BNKANG", "YAWR", "PITR", "ROLR"})
      EXPECT_NEAR(at_event(rates, k, name), at_event(angles, k, name), 1e-10) << name << " at event " << k;
  EXPECT_NEAR(at_event(rates, 2, "PITI"), 50.0 * kDeg, 1e-10);
  EXPECT_NEAR(at_event(rates, 2, "PITBD"), -1.0 * kDeg, 1e-16);
}

TEST(RateSteering, StartsFromTheCurrentAttitudeWhenNoAnglesAreGiven) {
  // Relative Euler steering to event 2 (pitch 30, yaw 60, roll 10 deg), then rate steering with
  // zero rates and no initial angles: the body stays inertially fixed from the attitude at the
  // event, so the inertial Euler angles hold their event-2 values (quaternion round trip, 1e-12).
  const FlightResult result = fly_text("$GENDAT" + kCoast + R"(
  STEER = 'RELATIVE', PITPC = 30.0, YAWPC = 60.0, ROLPC = 10.0, FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0, STEER = 'RATES' $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 40.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 1, "PITR"), 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(at_event(result, 1, "YAWR"), 60.0 * kDeg, 1e-12);
  EXPECT_NEAR(at_event(result, 1, "ROLR"), 10.0 * kDeg, 1e-12);
  for (const char* name : {"ROLI", "YAWI", "PITI"})
    EXPECT_NEAR(at_event(result, 2, name), at_event(result, 1, name), 1e-12) << name;
}

// The deck error that `openpost check` finds in `text` (nothing is flown).
Diagnostic refused(const std::string& text) {
  Diagnostics diagnostics;
  std::optional<input::Deck> deck = input::read_deck_text(text, "test.deck", diagnostics);
  if (!deck) throw std::runtime_error("the test deck does not read");
  return test::deck_error(*deck).value_or(Diagnostic{});
}

TEST(SteeringErrors, ACoefficientForATableChannelIsRefused) {
  const Diagnostic problem = refused("$GENDAT" + kCoast + R"(
  STEER = 'INERTIAL', PITLAW = 'TABLE', PITTAB = 'PITCH', PITPC(2) = 1.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
$TABLE NAME = 'PITCH', ARGS = 'TIME', X = 0.0, 20.0, F = 10.0, 30.0 $END
)");
  EXPECT_EQ(problem.id, "SIM_STEERING_INPUT_UNUSED");
  EXPECT_NE(problem.message.find("PITPC(2) is set in the group of event 1, but the pitch angle channel's law is TABLE"),
            std::string::npos)
      << problem.message;
}

TEST(SteeringErrors, AnArgumentComputedAfterTheAttitudeIsRefused) {
  const Diagnostic problem = refused("$GENDAT" + kCoast + R"(
  ALPPC = 0.0, 1.0, ALPPCV = 'AZB', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
)");
  EXPECT_EQ(problem.id, "SIM_STEERING_READS_LATE_VARIABLE");
  EXPECT_NE(problem.message.find("steering input ALPPCV takes AZB, which is computed after the attitude (phase of event 1)"),
            std::string::npos)
      << problem.message;
}

TEST(SteeringErrors, ATableThatDoesNotExistIsADeckError) {
  Diagnostics diagnostics;
  const std::optional<input::Deck> deck = input::read_deck_text("$GENDAT" + kCoast + R"(
  STEER = 'INERTIAL', PITLAW = 'TABLE', PITTAB = 'PICTH', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
$TABLE NAME = 'PITCH', ARGS = 'TIME', X = 0.0, 20.0, F = 10.0, 30.0 $END
)", "test.deck", diagnostics);
  EXPECT_FALSE(deck.has_value());
  ASSERT_FALSE(diagnostics.items().empty());
  EXPECT_NE(format_diagnostic(diagnostics.items().front()).find("PICTH"), std::string::npos);
  EXPECT_NE(format_diagnostic(diagnostics.items().front()).find("did you mean 'PITCH'?"), std::string::npos);
}

}  // namespace
}  // namespace openpost::sim
