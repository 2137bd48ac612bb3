// Initial conditions, the carry-over rule at events, launch hold-down and user integrals, through
// the engine.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "fly_deck.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(InitialConditions, OrbitalElementsComeBackAsTheEventOneOutputs) {
  // On the oblate WGS-84 Earth: the apsis altitudes are above the surface below the perigee, both
  // ways, so the round trip is exact to rounding (~1e-9 m on 7000 km, angles ~1e-15 rad).
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'NONE',
  ALTP = 300000.0, ALTA = 1500000.0, INC = 51.6, LAN = 120.0, ARGP = 35.0, TRUAN = 80.0,
  DT = 10.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 0, "ALTP"), 300000.0, 1e-6);
  EXPECT_NEAR(at_event(result, 0, "ALTA"), 1500000.0, 1e-6);
  EXPECT_NEAR(at_event(result, 0, "INC"), 51.6 * kDeg, 1e-12);
  EXPECT_NEAR(at_event(result, 0, "LAN"), 120.0 * kDeg, 1e-12);
  EXPECT_NEAR(at_event(result, 0, "ARGP"), 35.0 * kDeg, 1e-12);
  EXPECT_NEAR(at_event(result, 0, "TRUAN"), 80.0 * kDeg, 1e-12);
}

TEST(InitialConditions, EachLocalHorizontalOptionComesBackAsItsOutputs) {
  // Rotating oblate Earth with a 20 m/s wind from the west: the relative and atmosphere-relative
  // options, converted to the inertial state and back by the output definitions (Eq. VII-7).
  const std::string common = R"(
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976', WINDE = 'EAST20',
  GDLAT = 28.5, LONG = -80.6, ALTITO = 12000.0, DT = 1.0, FESN = 2,
)";
  const std::string tail = R"($END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
$TABLE NAME = 'EAST20', ARGS = 'ALTITO', X = 0.0, F = 20.0 $END
)";
  struct Option {
    const char* speed;
    const char* gamma;
    const char* azimuth;
  };
  for (const Option& o : {Option{"VELI", "GAMMAI", "AZVELI"}, Option{"VELR", "GAMMAR", "AZVELR"},
                          Option{"VELA", "GAMMAA", "AZVELA"}}) {
    const FlightResult result =
        fly_text("$GENDAT" + common + fmt::format("{} = 2500.0, {} = 12.5, {} = 135.0,\n", o.speed, o.gamma, o.azimuth) + tail);
    ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
    EXPECT_NEAR(at_event(result, 0, o.speed), 2500.0, 1e-9) << o.speed;
    EXPECT_NEAR(at_event(result, 0, o.gamma), 12.5 * kDeg, 1e-13) << o.gamma;
    EXPECT_NEAR(at_event(result, 0, o.azimuth), 135.0 * kDeg, 1e-13) << o.azimuth;
    EXPECT_NEAR(at_event(result, 0, "GDLAT"), 28.5 * kDeg, 1e-13);
    EXPECT_NEAR(at_event(result, 0, "LONG"), -80.6 * kDeg, 1e-13);
    EXPECT_NEAR(at_event(result, 0, "ALTITO"), 12000.0, 1e-8);
  }
}

TEST(InitialConditions, GeocentricLatitudeRadiusAndInertialLongitude) {
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'NONE', GCLAT = -33.0, LONGI = 200.0, GCRAD = 6500000.0,
  VXI = 0.0, VYI = 7000.0, VZI = 1000.0, DT = 1.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 0, "GCLAT"), -33.0 * kDeg, 1e-14);
  EXPECT_NEAR(at_event(result, 0, "LONGI"), 200.0 * kDeg, 1e-13);
  EXPECT_NEAR(at_event(result, 0, "GCRAD"), 6500000.0, 1e-8);
  EXPECT_EQ(at_event(result, 0, "VYI"), 7000.0);
}

TEST(Phases, InputsSwitchAtEventsByTheCarryOverRule) {
  // Event 2 sets ALPHA; event 3 sets nothing, so it keeps event 2's ALPHA and event 1's DT.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 1000.0, VELR = 0,
  ALPHA = 2.0, DT = 0.25, FESN = 4,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0, ALPHA = 5.0 $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 1.0 $END
$GENDAT EVENT = 4, CRITR = 'TDURP', VALUE = 1.0, ALPHA = 0.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 4u);
  EXPECT_NEAR(at_event(result, 0, "ALPHA"), 2.0 * kDeg, 1e-15);
  EXPECT_NEAR(at_event(result, 1, "ALPHA"), 5.0 * kDeg, 1e-15);
  EXPECT_NEAR(at_event(result, 2, "ALPHA"), 5.0 * kDeg, 1e-15);
  EXPECT_EQ(at_event(result, 3, "ALPHA"), 0.0);
  EXPECT_NEAR(at_event(result, 3, "TIME"), 3.0, 1e-9);
  EXPECT_EQ(result.steps, 12u);  // DT = 0.25 s carried through all three phases
}

TEST(Phases, PrintTimesAreLandedOnWithoutSliverSteps) {
  // 1000 s at DT = 0.01 s printing every 100 s: t accumulates ~1e-9 s of rounding per print
  // interval, which must stretch the last step onto the print time rather than add a sliver.
  struct Count : TrajectoryObserver {
    std::size_t rows = 0;
    void row(const VariableValues&, std::optional<double>) override { ++rows; }
  } count;
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', ALTP = 500000.0, ALTA = 500000.0, INC = 30.0,
  DT = 0.01, PRNT = 'TIME', PRNC = 100.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1000.0 $END
)",
                                       &count);
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_EQ(result.steps, 100000u);
  EXPECT_EQ(count.rows, 11u);  // event 1, nine print times, event 2 at the tenth
}

TEST(HoldDown, VerticalTakeOffKeepsThePadPositionUntilRelease) {
  // Eq. VI-36: on the rotating Earth, under gravity, the vehicle stays on the pad for 60 s; then
  // event 2 releases it and it falls.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'NONE', GDLAT = 28.5, LONG = -80.6, ALTITO = 10.0, VELR = 0.0,
  HOLDDN = 'VERTICAL', INTEG = 'RK8', DT = 1.0, FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 60.0, HOLDDN = 'NONE' $END
$GENDAT EVENT = 3, CRITR = 'TDURP', VALUE = 1.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  // The rigid rotation is integrated by RK8 with 1 s steps (omega dt = 7e-5): exact to rounding.
  EXPECT_NEAR(at_event(result, 1, "GDLAT"), 28.5 * kDeg, 1e-13);
  EXPECT_NEAR(at_event(result, 1, "LONG"), -80.6 * kDeg, 1e-13);
  EXPECT_NEAR(at_event(result, 1, "ALTITO"), 10.0, 1e-6);
  EXPECT_NEAR(at_event(result, 1, "VELR"), 0.0, 1e-9);
  // Released, it falls about g t^2 / 2 = 4.9 m in 1 s.
  EXPECT_NEAR(at_event(result, 2, "ALTITO"), 10.0 - 4.9, 0.1);
}

TEST(HoldDown, HorizontalTakeOffKeepsTheRadius) {
  // Eqs. VI-37, VI-38 on the non-rotating sphere: 200 m/s eastward along the equator, no thrust or
  // drag: the altitude stays 0 while the vehicle runs 200 * 60 m along the ground.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 0.0,
  VELR = 200.0, GAMMAR = 0.0, AZVELR = 90.0, HOLDDN = 'HORIZONTAL', INTEG = 'RK8', DT = 1.0, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 60.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 1, "ALTITO"), 0.0, 1e-6);
  EXPECT_NEAR(at_event(result, 1, "VELR"), 200.0, 1e-9);
  EXPECT_NEAR(at_event(result, 1, "LONG"), 200.0 * 60.0 / 6371007.1809, 1e-13);
}

TEST(UserIntegrals, FlightAndPhaseSpans) {
  // INTG1 = integral of TIME over the flight = T^2/2; INTG2 = integral of TDURP over each phase,
  // shown at the event that ends the phase and restarted after it. RK4 integrates these
  // polynomials exactly.
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 500000.0,
  VELI = 7600.0, DT = 0.5, FESN = 3, INTGV = 'TIME', 'TDURP', INTGSP = 'FLIGHT', 'PHASE',
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 4.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 10.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_NEAR(at_event(result, 1, "INTG1"), 8.0, 1e-12);
  EXPECT_NEAR(at_event(result, 1, "INTG2"), 8.0, 1e-12);  // the first phase, 0 to 4 s
  EXPECT_NEAR(at_event(result, 2, "INTG1"), 50.0, 1e-12);
  EXPECT_NEAR(at_event(result, 2, "INTG2"), 18.0, 1e-12);
}


// A station's elevation (Eq. VII-17) is computed after the attitude and the forces, at the end of
// the derivative: a user integral may take it (its integrand is read last), and it integrates like
// any other variable. A vacuum coast over a sphere, eastward at 100 km from beside the station
// 0.5 deg South-West of it: the elevation falls smoothly from 51 to 7 deg in 150 s.
TEST(UserIntegrals, ATrackingVariableIsIntegratedAsThePrintedRowsGiveIt) {
  struct Elevations : TrajectoryObserver {
    std::vector<double> time, elevation;
    void row(const VariableValues& v, std::optional<double>) override {
      time.push_back(v[variable_id("TIME")]);
      elevation.push_back(v[variable_id("TKELV1")]);
    }
  } rows;
  const FlightResult result = fly_text(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE', GDLAT = 0, LONG = 0, ALTITO = 100000.0,
  VELR = 2000.0, GAMMAR = 10.0, AZVELR = 90.0, DT = 0.1, PRNC = 0.1, FESN = 2,
  TKLAT = -0.5, TKLON = -0.5, INTGV = 'TKELV1',
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 150.0 $END
)",
                                       &rows);
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(rows.time.size(), 1501u);  // event 1, 1499 print times, event 2 at the last
  EXPECT_GT(rows.elevation.front(), 50.0 * kDeg);
  EXPECT_LT(rows.elevation.back(), 10.0 * kDeg);
  // Composite Simpson over the printed rows (uniform 0.1 s): the elevation falls from 51 to 7 deg
  // (0.8 rad) on a time scale tau ~ 50 s, so Simpson's error (T/180) h^4 max|el^(4)| with el^(4) ~
  // 0.8 rad / tau^4 is ~ 1e-11 rad s, ~2e-13 of the integral (69 rad s); RK4's error in INTG1 at the
  // same step is of the same order. Measured 8.5e-14; 1e-10 allows both, while a wrong integrand
  // (another station, degrees for radians, the elevation at the start held) is off by far more.
  const std::size_t n = rows.time.size() - 1;
  ASSERT_EQ(n % 2, 0u);
  double simpson = rows.elevation[0] + rows.elevation[n];
  for (std::size_t i = 1; i < n; ++i) simpson += (i % 2 ? 4.0 : 2.0) * rows.elevation[i];
  simpson *= (rows.time[n] - rows.time[0]) / static_cast<double>(n) / 3.0;
  const double integral = at_event(result, 1, "INTG1");
  RecordProperty("simpson_relative_difference", fmt::format("{:.3g}", std::abs(integral - simpson) / simpson));
  EXPECT_NEAR(integral, simpson, 1e-10 * simpson);
  EXPECT_EQ(at_event(result, 0, "INTG1"), 0.0);
}

// The same variables may not be read by a model of the derivative: an aerodynamic table whose
// argument is the Sun's cone angle, a station's elevation or the velocity margin (from ISPV)
// would need the forces it determines (SIM_MODEL_READS_LATE_OUTPUT, with the hint that INTGV may
// take it). Nothing is flown.
TEST(UserIntegrals, AnAerodynamicTableOfATrackingOrSunVariableIsADeckError) {
  for (const std::string variable : {"SCONE", "TKELV1", "DVMAR"}) {
    SCOPED_TRACE(variable);
    const std::optional<Diagnostic> problem = test::deck_error(test::read_test_deck(fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'US1976', GDLAT = 0, LONG = 0, ALTITO = 1000.0,
  VELR = 0.0, WGTSG = 1000.0, SREF = 1.0, AERO = 'LIFTDRAG', CDT = 'CD', DT = 0.5, FESN = 2,
  TKLAT = 0.1, TKLON = 0.1,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END
$TABLE NAME = 'CD', ARGS = '{}', X = -90.0, 180.0, F = 1.0, 1.0 $END
)",
                                                                                                  variable)));
    ASSERT_TRUE(problem.has_value());
    EXPECT_EQ(problem->id, "SIM_MODEL_READS_LATE_OUTPUT");
    // The variable, the phase and the way out (the text's wording is the catalog's, not tested).
    EXPECT_NE(problem->message.find(variable + " cannot be read"), std::string::npos) << problem->message;
    EXPECT_NE(problem->message.find("phase of event 1"), std::string::npos) << problem->message;
    EXPECT_NE(problem->message.find("(INTGV) may take it"), std::string::npos) << problem->message;
  }
}

}  // namespace
}  // namespace openpost::sim

namespace openpost::sim::test {
namespace {

// `openpost check` finds the same before anything is flown (scenario/flight_settings.hpp): every
// phase the deck can start is set up; a table carried through three phases is one problem, at the
// first; a drag table of a force is SIM_TABLE_READS_FORCES; a clean deck has none.
TEST(PhaseModelCheck, AModelReadingALaterOutputIsADeckErrorReportedOnce) {
  const auto checked = [](std::string_view argument) {
    Diagnostics problems;
    (void)scenario::flight_settings(read_test_deck(fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'US1976', GDLAT = 0, LONG = 0, ALTITO = 1000.0,
  VELR = 0.0, WGTSG = 1000.0, SREF = 1.0, AERO = 'LIFTDRAG', CDT = 'CD', DT = 0.5, FESN = 3,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 5.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 10.0 $END
$TABLE NAME = 'CD', ARGS = '{}', X = -1.0e9, 1.0e9, F = 1.0, 1.0 $END
)",
                                                           argument)),
                                    problems);
    return problems;
  };
  const Diagnostics late = checked("DVMAR");
  ASSERT_EQ(late.items().size(), 1u);
  EXPECT_EQ(late.items()[0].id, "SIM_MODEL_READS_LATE_OUTPUT");
  EXPECT_NE(late.items()[0].message.find("phase of event 1"), std::string::npos) << late.items()[0].message;
  EXPECT_EQ(late.items()[0].loc.line, 7u);  // the table's $TABLE group
  const Diagnostics force = checked("ASM");
  ASSERT_EQ(force.items().size(), 1u);
  EXPECT_EQ(force.items()[0].id, "SIM_TABLE_READS_FORCES");
  EXPECT_TRUE(checked("MACH").items().empty());
}

}  // namespace
}  // namespace openpost::sim::test
