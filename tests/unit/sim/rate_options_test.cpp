// Rate steering options 2 to 9 flown (Eqs. V-46 to V-61, docs/steering.md): the angle rates
// integrated through the body rates and the quaternion give the attitude of the equivalent
// angular steering (the angles as polynomials in time: their rates integrated in closed form).
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "fly_deck.hpp"
#include "openpost/input/deck_reader.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr auto kAngles = {"ALPHA", "BETA", "BNKANG", "ROLI", "YAWI", "PITI", "YAWR", "PITR", "ROLR"};

// A coast over a rotating spherical Earth with no atmosphere (the airspeed is the planet-relative
// velocity, which gravity and the planet's rotation turn), RK4 at 0.1 s.
const std::string kCoast = R"(
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  GDLAT = 28.5, LONG = -80.6, ALTITO = 100000.0, VELR = 2000.0, GAMMAR = 10.0, AZVELR = 90.0,
  WGTSG = 1000.0, DT = 0.1,
)";

// A lifting entry: C_L = 0.02 per deg of alpha, C_D = 0.3, so the acceleration that turns the
// velocity frame depends on the attitude itself.
const std::string kEntry = R"(
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'EXPONENTIAL', RHO0 = 1.225, HSCALE = 7200.0,
  GCLAT = 10.0, LONG = 0.0, ALTITO = 60000.0, VELA = 5000.0, GAMMAA = -2.0, AZVELA = 45.0,
  WGTSG = 9806.65, SREF = 1.0, AERO = 'LIFTDRAG', CLT = 'CL', CDT = 'CD', DT = 0.1,
)";
const std::string kEntryTables = R"(
$TABLE NAME = 'CL', ARGS = 'ALPHA', X = -40.0, 40.0, F = -0.8, 0.8 $END
$TABLE NAME = 'CD', ARGS = 'ALPHA', X = -40.0, 40.0, F = 0.3, 0.3 $END
)";

// Event 1 holds `first` (angular steering) for 1 s; event 2 starts `second`; event 3 at 31 s.
std::string two_phases(const std::string& start, std::string_view first, std::string_view second,
                       const std::string& tables = "") {
  return "$GENDAT" + start + std::string(first) + ", FESN = 3,\n$END\n$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0, " +
         std::string(second) + " $END\n$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 31.0 $END\n" + tables;
}

// The attitude of both flights at the three events, and the angles' closed forms. RK4 integrates
// the quaternion at 0.1 s with body rates of ~0.05 rad/s (local error ~ (omega h)^5 / 120 ~ 1e-15
// per step): over 300 steps the angles agree to a few 1e-12 rad (2.6e-12 observed); 1e-10.
void expect_same_attitude(const FlightResult& rates, const FlightResult& angles) {
  ASSERT_EQ(rates.end, FlightEnd::final_event) << rates.reason;
  ASSERT_EQ(angles.end, FlightEnd::final_event) << angles.reason;
  for (std::size_t k = 0; k < 3; ++k)
    for (const char* name : kAngles)
      EXPECT_NEAR(at_event(rates, k, name), at_event(angles, k, name), 1e-10) << name << " at event " << k;
}

TEST(RateOptions, AerodynamicAngleRatesFlyTheAnglePolynomialsInACoast) {
  // Option 2: alpha_dot = 0.5, beta_dot = -0.1, bank_dot = 2 deg/s from (5, 1, 10) deg.
  const std::string first = "ALPHA = 5.0, BETA = 1.0, BNKANG = 10.0";
  const FlightResult rates =
      fly_text(two_phases(kCoast, first, "STEER = 'RATES', RATOPT = 2, ALPDPC = 0.5, BETDPC = -0.1, BNKDPC = 2.0"));
  const FlightResult angles = fly_text(two_phases(kCoast, first, "ALPPC(2) = 0.5, BETPC(2) = -0.1, BNKPC(2) = 2.0"));
  expect_same_attitude(rates, angles);
  EXPECT_NEAR(at_event(rates, 2, "ALPHA"), 20.0 * kDeg, 1e-10);  // 5 + 0.5 x 30
  EXPECT_NEAR(at_event(rates, 2, "BNKANG"), 70.0 * kDeg, 1e-10);
}

TEST(RateOptions, AerodynamicAngleRatesFlyTheAnglePolynomialsInALiftingEntry) {
  // The velocity frame turns with the lift the attitude itself makes (Eqs. V-56 to V-61).
  const std::string first = "ALPHA = 10.0, BETA = 0.0, BNKANG = 0.0";
  const FlightResult rates = fly_text(
      two_phases(kEntry, first, "STEER = 'RATES', RATOPT = 2, ALPDPC = 0.2, BNKDPC = 1.5, 0.02", kEntryTables));
  const FlightResult angles =
      fly_text(two_phases(kEntry, first, "ALPPC(2) = 0.2, BNKPC(2) = 1.5, 0.01", kEntryTables));
  expect_same_attitude(rates, angles);
  // bank = 1.5 t + 0.01 t^2 deg after the event: 54 deg at 30 s; the trajectory itself agrees.
  EXPECT_NEAR(at_event(rates, 2, "BNKANG"), 54.0 * kDeg, 1e-10);
  EXPECT_NEAR(at_event(rates, 2, "ALTITO"), at_event(angles, 2, "ALTITO"), 1e-4);
}

TEST(RateOptions, RelativeEulerAngleRatesFlyTheAnglePolynomials) {
  // Option 9: yaw_dot = 1, pitch_dot = -0.5 + 0.02 t, roll_dot = 3 deg/s from (60, 30, 10) deg.
  const std::string first = "STEER = 'RELATIVE', YAWPC = 60.0, PITPC = 30.0, ROLPC = 10.0";
  const FlightResult rates = fly_text(
      two_phases(kCoast, first, "STEER = 'RATES', RATOPT = 9, YAWDPC = 1.0, PITDPC = -0.5, 0.02, ROLDPC = 3.0"));
  const FlightResult angles =
      fly_text(two_phases(kCoast, first, "YAWPC(2) = 1.0, PITPC(2) = -0.5, 0.01, ROLPC(2) = 3.0"));
  expect_same_attitude(rates, angles);
  EXPECT_NEAR(at_event(rates, 2, "PITR"), (30.0 - 15.0 + 9.0) * kDeg, 1e-10);
}

TEST(RateOptions, AMixedOptionFliesTheAngleRatesItGives) {
  // Option 8 (bank_dot, omega_y, beta_dot) with omega_y = 0: alpha follows from the kinematics
  // (Eq. V-53); bank and sideslip follow their polynomials, and the pitch rate is the one given.
  const std::string first = "ALPHA = 5.0, BETA = 1.0, BNKANG = 10.0";
  const FlightResult rates =
      fly_text(two_phases(kCoast, first, "STEER = 'RATES', RATOPT = 8, BNKDPC = 2.0, BETDPC = -0.1, WYPC = 0.0"));
  ASSERT_EQ(rates.end, FlightEnd::final_event) << rates.reason;
  EXPECT_NEAR(at_event(rates, 2, "BNKANG"), 70.0 * kDeg, 1e-10);
  EXPECT_NEAR(at_event(rates, 2, "BETA"), -2.0 * kDeg, 1e-10);
  EXPECT_NEAR(at_event(rates, 2, "PITBD"), 0.0, 1e-15);
}

TEST(RateOptions, ARateTheOptionDoesNotTakeIsRefused) {
  Diagnostics diagnostics;
  const std::optional<input::Deck> deck = input::read_deck_text(
      two_phases(kCoast, "ALPHA = 5.0", "STEER = 'RATES', RATOPT = 2, ALPDPC = 0.5, WXPC = 1.0"), "test.deck",
      diagnostics);
  ASSERT_TRUE(deck.has_value());
  // A deck error of `openpost check` (nothing is flown), at WXPC itself.
  const std::optional<Diagnostic> problem = test::deck_error(*deck);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->id, "SIM_STEERING_INPUT_UNUSED");
  EXPECT_NE(problem->message.find("WXPC is set in the group of event 2, but rate steering option 2 (RATOPT) does not take it"),
            std::string::npos)
      << problem->message;
  EXPECT_EQ(problem->loc.line, deck->phases[1].own_inputs.find(input::input_id("WXPC"))->loc.line);
  EXPECT_EQ(problem->loc.column, deck->phases[1].own_inputs.find(input::input_id("WXPC"))->loc.column);
}

}  // namespace
}  // namespace openpost::sim
