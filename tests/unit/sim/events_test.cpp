// Events through the engine: location to the criterion tolerance, simultaneous events, an event
// met when it starts being watched, pseudo-aborts, and the errors of a trajectory that cannot go on.
#include <gtest/gtest.h>

#include <cmath>
#include <stop_token>
#include <fmt/format.h>

#include "fly_deck.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

constexpr double kMu = 3.986004418e14;  // SPHERE preset
constexpr double kRadius = 6371007.1809;

// Radial fall from rest at r0 under mu/r^2 (the radial Kepler problem): the time to reach r is
// t = sqrt(r0^3 / (2 mu)) (sqrt(x (1 - x)) + acos(sqrt(x))), x = r / r0.
double fall_time(double r0, double r) {
  const double x = r / r0;
  return std::sqrt(r0 * r0 * r0 / (2.0 * kMu)) * (std::sqrt(x * (1.0 - x)) + std::acos(std::sqrt(x)));
}

TEST(EventLocation, FallingBodyReachesAnAltitudeAtTheClosedFormTime) {
  // From 100 km at rest (inertially: the SPHERE does not rotate) to 20 km, in vacuum. RK8 with
  // 1 s steps integrates the fall to ~1e-10 m; CRTOL = 1e-7 m at ~1250 m/s is 1e-10 s.
  const double h0 = 100e3, h1 = 20e3;
  const FlightResult result = fly_text(fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', XI = {:.17g}, YI = 0, ZI = 0, VXI = 0, VYI = 0, VZI = 0,
  INTEG = 'RK8', DT = 1.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'ALTITO', VALUE = {}, CRTOL = 1e-7 $END
)",
                                                   kRadius + h0, h1));
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 1, "TIME"), fall_time(kRadius + h0, kRadius + h1), 1e-9);
  EXPECT_NEAR(at_event(result, 1, "ALTITO"), h1, 1e-7);
}

constexpr const char* kCoast = R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 100000.0,
  VELI = 7800.0, GAMMAI = 0.0, AZVELI = 90.0, DT = 1.0, FESN = 9,
)";

TEST(EventLocation, SimultaneousEventsOccurInNumberOrder) {
  // Event 3 (roving, TIME = 5) becomes watched when event 2 occurs at TIME = 5: it is met at once,
  // so both happen at t = 5 s, 2 before 3, each starting its phase.
  const FlightResult result = fly_text(std::string(kCoast) + R"($END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 5.0 $END
$GENDAT EVENT = 3, EVTYPE = 'ROVING', CRITR = 'TIME', VALUE = 5.0 $END
$GENDAT EVENT = 9, CRITR = 'TIME', VALUE = 8.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 4u);
  EXPECT_EQ(result.events[1].number, 2.0);
  EXPECT_EQ(result.events[2].number, 3.0);
  EXPECT_DOUBLE_EQ(result.events[1].time_s, 5.0);
  EXPECT_DOUBLE_EQ(result.events[2].time_s, 5.0);
  EXPECT_DOUBLE_EQ(result.events[3].time_s, 8.0);
}

TEST(EventLocation, TwoEventsInOneStepAreTakenInTimeOrder) {
  // One 10 s step holds both roving events (watched from event 1): event 3 at TIME = 3 comes
  // first though its number is higher, then event 2 at TIME = 7, then the final event at 9.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 100000.0,
  VELI = 7800.0, DT = 10.0, FESN = 9,
$END
$GENDAT EVENT = 2, EVTYPE = 'ROVING', CRITR = 'TIME', VALUE = 7.0 $END
$GENDAT EVENT = 3, EVTYPE = 'ROVING', CRITR = 'TIME', VALUE = 3.0 $END
$GENDAT EVENT = 9, CRITR = 'TIME', VALUE = 9.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 4u);
  const double numbers[] = {1.0, 3.0, 2.0, 9.0}, times[] = {0.0, 3.0, 7.0, 9.0};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(result.events[k].number, numbers[k]);
    EXPECT_NEAR(result.events[k].time_s, times[k], 1e-9);
  }
}

TEST(EventLocation, AnEventAlreadyMetAtPhaseStartOccursAtOnce) {
  // Event 3's criterion TDURP = 0 holds the moment event 2 starts its phase: a zero-length phase.
  const FlightResult result = fly_text(std::string(kCoast) + R"($END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 2.5 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 0.0 $END
$GENDAT EVENT = 9, CRITR = 'TDURP', VALUE = 1.5 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 4u);
  EXPECT_NEAR(result.events[1].time_s, 2.5, 1e-9);
  EXPECT_NEAR(result.events[2].time_s, 2.5, 1e-9);
  EXPECT_NEAR(result.events[3].time_s, 4.0, 1e-9);
}

TEST(EventLocation, SecondaryEventIsCancelledByTheNextPrimary) {
  // Secondary event 3 (ALTITO = 0) would need a fall that never comes before primary event 5.
  const FlightResult result = fly_text(std::string(kCoast) + R"($END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
$GENDAT EVENT = 3, EVTYPE = 'SECONDARY', CRITR = 'ALTITO', VALUE = 0.0 $END
$GENDAT EVENT = 5, CRITR = 'TIME', VALUE = 3.0 $END
$GENDAT EVENT = 9, CRITR = 'TIME', VALUE = 4.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 4u);
  EXPECT_EQ(result.events[2].number, 5.0);
}

TEST(EventLocation, RepeatingEventOccursOncePerValue) {
  const FlightResult result = fly_text(std::string(kCoast) + R"($END
$GENDAT EVENT = 2, EVTYPE = 'REPEATING', CRITR = 'TIME', VALUE = 1.0, REPINC = 1.5, REPNUM = 3 $END
$GENDAT EVENT = 9, CRITR = 'TIME', VALUE = 6.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 5u);
  for (std::size_t k = 1; k <= 3; ++k) {
    EXPECT_EQ(result.events[k].number, 2.0);
    EXPECT_NEAR(result.events[k].time_s, 1.0 + 1.5 * static_cast<double>(k - 1), 1e-9);
  }
}

TEST(EventLocation, CrossingDirectionIsHonoured) {
  // GAMMAI of a suborbital arc passes 0 going down only: an INCREASING event never occurs, and
  // the problem ends on MAXTIM instead.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 0.0,
  VELI = 1000.0, GAMMAI = 60.0, AZVELI = 90.0, DT = 1.0, FESN = 2, MAXTIM = 200.0,
$END
$GENDAT EVENT = 2, CRITR = 'GAMMAI', VALUE = 0.0, CRDIR = 'INCREASING' $END
)");
  EXPECT_EQ(result.end, FlightEnd::aborted);
  EXPECT_NE(result.reason.find("MAXTIM"), std::string::npos) << result.reason;
  EXPECT_NEAR(result.final_values[*find_variable("TIME")], 200.0, 1e-9);
}

TEST(EventLocation, ADirectedEventWaitsForItsCrossingEvenIfMetAtTheStart) {
  // A roving impact event (ALTITO = 0, decreasing) is met on the launch pad at t = 0, but with a
  // direction it waits for the way down; the undirected TDURP = 0 event 2 occurs at once.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 0.0,
  VELR = 100.0, GAMMAR = 90.0, DT = 0.5, FESN = 9,
$END
$GENDAT EVENT = 2, CRITR = 'TDURP', VALUE = 0.0 $END
$GENDAT EVENT = 9, EVTYPE = 'ROVING', CRITR = 'ALTITO', VALUE = 0.0, CRDIR = 'DECREASING' $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 3u);
  EXPECT_EQ(result.events[1].time_s, 0.0);
  // Up and back down at 100 m/s under ~9.8 m/s^2: about 20.4 s.
  EXPECT_NEAR(result.events[2].time_s, 2.0 * 100.0 / 9.82, 0.1);
}

TEST(PseudoAbort, AltminStopsTheTrajectoryWhereItIsReached) {
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 0.0,
  VELR = 300.0, GAMMAR = 45.0, AZVELR = 90.0, DT = 0.5, FESN = 2, ALTMIN = 100.0,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1000.0 $END
)");
  EXPECT_EQ(result.end, FlightEnd::aborted);
  EXPECT_NE(result.reason.find("ALTMIN"), std::string::npos) << result.reason;
  EXPECT_NEAR(result.final_values[*find_variable("ALTITO")], 100.0, 1e-4);
  EXPECT_GT(result.final_values[*find_variable("TIME")], 10.0);  // on the way down, not up
}

TEST(FlightFailure, AnEventNeverReachedStopsWithTheStepLimitNamingThePhase) {
  // Nothing but a criterion that never happens and no abort: the step limit names the phase.
  FlightOptions options;
  options.max_steps_per_phase = 1000;
  const FlightResult result = test::fly_deck(test::read_test_deck(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 400000.0,
  VELI = 7668.6, DT = 10.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'ALTITO', VALUE = -1.0E12 $END
)"),
                                  nullptr, options);
  EXPECT_EQ(result.end, FlightEnd::failed);
  ASSERT_TRUE(result.failure.has_value());
  EXPECT_EQ(result.failure->id, "SIM_TOO_MANY_STEPS");
  EXPECT_NE(result.reason.find("phase of event 1"), std::string::npos) << result.reason;
}

// Issue 24: a print interval far below what was meant wrote trajectory.csv without end. The rows
// a flight gives its observer are bounded (FlightOptions::max_rows, 10 million by default): here
// 50 rows, a print every 0.1 s and the events, stop the flight at 4.9 s, in the phase of event 2.
TEST(FlightFailure, TheRowsOfARunAreBoundedNamingThePhaseAndTime) {
  struct Count final : TrajectoryObserver {
    std::size_t rows = 0;
    void row(const VariableValues&, std::optional<double>) override { ++rows; }
  } count;
  FlightOptions options;
  options.max_rows = 50;
  const FlightResult result = test::fly_deck(test::read_test_deck(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 400000.0,
  VELI = 7668.6, DT = 1.0, PRNC = 0.1, FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 100.0 $END
)"),
                                             &count, options);
  ASSERT_EQ(result.end, FlightEnd::failed);
  ASSERT_TRUE(result.failure.has_value());
  EXPECT_EQ(result.failure->id, "SIM_TOO_MANY_ROWS");
  EXPECT_NE(result.reason.find("in the phase of event 2 at t = 4.9 s after 50 rows"), std::string::npos)
      << result.reason;
  EXPECT_EQ(count.rows, 51u);  // the 50, and the failed trajectory's last state
}

TEST(FlightFailure, ManyShortPhasesStopAtTheStepLimitOfTheWholeFlight) {
  // A repeating event starts a phase every second, two steps each: far within the phase limit.
  FlightOptions options;
  options.max_steps = 100;
  const FlightResult result = test::fly_deck(test::read_test_deck(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 400000.0,
  VELI = 7668.6, DT = 0.5, FESN = 3,
$END
$GENDAT EVENT = 2, EVTYPE = 'REPEATING', CRITR = 'TIME', VALUE = 1.0, REPINC = 1.0, REPNUM = 1000 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 2000.0 $END
)"),
                                  nullptr, options);
  EXPECT_EQ(result.end, FlightEnd::failed);
  ASSERT_TRUE(result.failure.has_value());
  EXPECT_EQ(result.failure->id, "SIM_TOO_MANY_STEPS_IN_FLIGHT");
  EXPECT_EQ(result.steps, 100u);
  EXPECT_GE(result.events.size(), 40u);  // event 1 and each occurrence of event 2
  EXPECT_NE(result.reason.find("phase of event 2"), std::string::npos) << result.reason;
}

TEST(FlightFailure, ATableOutsideItsRangeUnderErrorNamesPhaseTimeAndTable) {
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'US1976', GDLAT = 0, LONG = 0, ALTITO = 1000.0,
  VELR = 0.0, WGTSG = 1000.0, SREF = 1.0, AERO = 'LIFTDRAG', CDT = 'CD', DT = 0.5, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 100.0 $END
$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 0.05, F = 1.0, 1.0, OUTSIDE = 'ERROR' $END
)");
  ASSERT_EQ(result.end, FlightEnd::failed);
  ASSERT_TRUE(result.failure.has_value());
  EXPECT_EQ(result.failure->id, "SIM_STEP_FAILED");
  EXPECT_NE(result.reason.find("event 1"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("CD"), std::string::npos) << result.reason;
}

// Issue 24: a repeating event with REPINC = 0 occurs REPNUM times at one instant; 20 000 of them
// once recursed until the stack overflowed. The cascade is a loop now, capped at 10 000
// occurrences at one instant with a clear error (10 001 here); 50 of them simply occur.
TEST(FlightFailure, ACascadeOfEventsAtOneInstantIsCappedNotACrash) {
  const auto deck = [](int repetitions) {
    return fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 1000.0,
  VELR = 0.0, DT = 0.5, FESN = 3,
$END
$GENDAT EVENT = 2, EVTYPE = 'REPEATING', CRITR = 'TIME', VALUE = 1.0, REPINC = 0.0, REPNUM = {} $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 5.0 $END
)",
                       repetitions);
  };
  const FlightResult capped = fly_text(deck(10001));
  ASSERT_EQ(capped.end, FlightEnd::failed);
  ASSERT_TRUE(capped.failure.has_value());
  EXPECT_EQ(capped.failure->id, "SIM_TOO_MANY_EVENTS_AT_ONCE");
  const FlightResult fifty = fly_text(deck(50));
  ASSERT_EQ(fifty.end, FlightEnd::final_event) << fifty.reason;
  EXPECT_EQ(fifty.events.size(), 52u);  // event 1, 50 occurrences of event 2 at t = 1 s, event 3
}

// A table's range is reported in the deck's units of its argument (issue 18: it was in radians):
// an angle of attack of 20 deg against breakpoints from 0 to 10 deg.
TEST(FlightFailure, ATableOutOfRangeSpeaksTheDecksUnits) {
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'US1976', GDLAT = 0, LONG = 0, ALTITO = 1000.0,
  VELR = 50.0, WGTSG = 1000.0, SREF = 1.0, AERO = 'LIFTDRAG', CDT = 'CD', ALPHA = 20.0, DT = 0.5, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END
$TABLE NAME = 'CD', ARGS = 'ALPHA', X = 0.0, 10.0, F = 1.0, 1.0, OUTSIDE = 'ERROR' $END
)");
  ASSERT_EQ(result.end, FlightEnd::failed);
  EXPECT_NE(result.reason.find("argument ALPHA = 20 deg is outside the table's range [0, 10] deg"), std::string::npos)
      << result.reason;
}

// Under OUTSIDE = 'CLAMP' the flight counts what each table clamped (issue 18): a drag table of
// Mach up to 0.05 asked at Mach 0.3 and more clamps at every evaluation of the derivative (one
// C_D each), plus the few evaluations of the phase's start, its events and its end (at most 4 a
// phase here: two phases, each started, the first ended by event 2, the flight's end). A table the
// flight stays inside (CL, at alpha = 0) is not listed.
TEST(FlightClamps, EachClampedTableIsCountedAcrossPhases) {
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'US1976', GDLAT = 0, LONG = 0, ALTITO = 5000.0,
  VELR = 100.0, GAMMAR = -10.0, WGTSG = 1000.0, SREF = 1.0, AERO = 'LIFTDRAG', CDT = 'CD', CLT = 'CL',
  DT = 0.5, FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 5.0, DT = 0.25 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 10.0 $END
$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 0.05, F = 1.0, 1.0 $END
$TABLE NAME = 'CL', ARGS = 'ALPHA', X = -10.0, 10.0, F = 0.0, 0.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.clamp_counts.size(), 1u);
  EXPECT_EQ(result.clamp_counts[0].table, "CD");
  EXPECT_GE(result.clamp_counts[0].count, result.derivative_evaluations);
  EXPECT_LE(result.clamp_counts[0].count, result.derivative_evaluations + 8);
  EXPECT_EQ(result.steps, 10u + 20u);  // RK4: 10 steps of 0.5 s, 20 of 0.25 s
}

}  // namespace
}  // namespace openpost::sim

namespace openpost::sim {
namespace {

// A row counter that requests the flight's stop at its tenth row (as SIGINT does from the watcher
// thread of `openpost run`).
class StopAtTenthRow final : public TrajectoryObserver {
 public:
  void row(const VariableValues& values, std::optional<double> /*event*/) override {
    last_time_s = values[*find_variable("TIME")];
    if (++rows == 10) stop.request_stop();
  }
  std::stop_source stop;
  int rows = 0;
  double last_time_s = -1.0;
};

TEST(Interruption, AStopRequestEndsTheFlightBeforeItsNextStepWithARowThere) {
  // PRNC = DT = 1 s: a row each step; the stop comes with the row at t = 9 s (event 1's row is
  // the first), the flight ends before the next step, with a last row at t = 9 s.
  const input::Deck deck = test::read_test_deck(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 100000.0,
  VELI = 1000.0, GAMMAI = 0.0, AZVELI = 90.0, DT = 1.0, PRNC = 1.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 100.0 $END
)");
  StopAtTenthRow rows;
  FlightOptions options;
  options.stop = rows.stop.get_token();
  const FlightResult result = test::fly_deck(deck, &rows, options);
  EXPECT_EQ(result.end, FlightEnd::interrupted);
  EXPECT_EQ(result.reason, "interrupted at t = 9 s in the phase of event 1");
  EXPECT_EQ(rows.rows, 11);
  EXPECT_EQ(rows.last_time_s, 9.0);
  EXPECT_EQ(result.steps, 9u);
}

}  // namespace
}  // namespace openpost::sim
