// A deck turned into flight settings (scenario/flight_settings.hpp): the same settings built in C++
// fly identically; every phase an order of the events can start is built and checked; the phase
// graph follows POST's event logic; the steering's start does not ask a table at an attitude
// nobody flies (issue 18).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hand_built_model.hpp"
#include "openpost/dynamics/initial_state.hpp"
#include "openpost/dynamics/state_layout.hpp"
#include "openpost/events/criterion_tolerance.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/planet/presets.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/sim/flight.hpp"

namespace openpost::scenario {
namespace {

input::Deck read(const std::string& text) {
  Diagnostics problems;
  std::optional<input::Deck> deck = input::read_deck_text(text, "test.deck", problems);
  for (const Diagnostic& d : problems.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!deck) throw std::runtime_error("the test deck does not read");
  return std::move(*deck);
}

sim::FlightSettings settings_of(const input::Deck& deck) {
  Diagnostics problems;
  std::optional<sim::FlightSettings> settings = flight_settings(deck, problems);
  for (const Diagnostic& d : problems.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!settings) throw std::runtime_error("the test deck has a deck error");
  return std::move(*settings);
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// NESC case 6 in METRIC units (tests/decks/good/nesc_case6_metric.deck, with CD of MACH): a
// 143.117 N sphere dropped from 9144 m over the rotating WGS-84 Earth until t = 30 s.
constexpr const char* kCase6 = R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'US1976',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 9144.0, VELR = 0.0,
  WGTSG = 143.11730021225046, SREF = 0.018241465452480003,
  AERO = 'LIFTDRAG', CDT = 'CD_SPHERE',
  PRNT = 'TIME','ALTITO','GDLAT','LONG','VELR','DYNP','MACH', PRNC = 0.1,
  FESN = 100,
$END
$GENDAT  EVENT = 100, CRITR = 'TIME', VALUE = 30.0  $END
$TABLE   NAME = 'CD_SPHERE', ARGS = 'MACH', X = 0.0, 10.0, F = 0.1, 0.1  $END
)";

// The same flight from the physics domains' settings alone: no deck text is read.
sim::FlightSettings case6_by_hand() {
  const planet::PlanetConstants wgs84 = *planet::planet_preset("WGS84");
  dynamics::FlightModel model =
      test::coasting_model(wgs84, planet::ZonalGravitySettings{.max_degree = 2}, atmosphere::Us1976Settings{});
  model.aerodynamics = test::drag_only(test::constant_table("CD_SPHERE", "MACH", 0.1), 0.018241465452480003);

  sim::PhaseSettings phase{.event_number = 1.0,
                           .model = std::move(model),
                           .integrator = sim::IntegratorKind::rk4,
                           .step_s = 1.0,
                           .true_anomaly_step_rad = std::nullopt,
                           .adams_tolerances = {},
                           .print_variables = {},
                           .print_interval_s = 0.1,
                           .max_time_s = std::nullopt,
                           .max_altitude_m = std::nullopt,
                           .min_altitude_m = std::nullopt,
                           .integrals_restarted = {},
                           .steering_start = {}};
  for (const char* name : {"TIME", "ALTITO", "GDLAT", "LONG", "VELR", "DYNP", "MACH"})
    phase.print_variables.push_back(*find_variable(name));

  sim::FlightSettings flight;
  dynamics::PlanetRelativePosition site;  // geodetic latitude and longitude 0, altitude 9144 m
  site.height_m = 9144.0;
  const Vec3 r_I = dynamics::initial_position_I(site, phase.model.spheroid, wgs84.rotation_rate_rad_s, 0.0);
  dynamics::LocalHorizontalVelocity at_rest;  // VELR = 0
  at_rest.reference = dynamics::LocalHorizontalVelocity::Reference::planet_relative;
  const Vec3 v_I = dynamics::initial_velocity_I(at_rest, r_I, wgs84.rotation_rate_rad_s, Vec3::Zero());
  flight.initial_state.assign(dynamics::state_size(0), 0.0);
  dynamics::set_vector(flight.initial_state, dynamics::kPositionIndex, r_I);
  dynamics::set_vector(flight.initial_state, dynamics::kVelocityIndex, v_I);
  flight.initial_state[dynamics::kMassIndex] = 143.11730021225046 / kStandardGravity_m_s2;
  flight.initial_state[dynamics::kQuaternionIndex] = 1.0;

  events::EventSpec start;
  start.number = 1.0;
  events::EventSpec at_30s;
  at_30s.number = 100.0;
  at_30s.criterion = variable_id("TIME");
  at_30s.values = {30.0};
  at_30s.tolerance = events::default_criterion_tolerance(at_30s.criterion);
  flight.events.push_back(sim::EventSettings{.spec = start, .impulse = std::nullopt});
  flight.events.push_back(sim::EventSettings{.spec = at_30s, .impulse = std::nullopt});
  flight.final_event_number = 100.0;
  flight.range_reference.event_number = 1.0;
  flight.phases.push_back(phase);
  phase.event_number = 100.0;
  flight.phases.push_back(phase);
  flight.set_transition(sim::PhaseTransition{.from = 0, .event = 1, .to = 1, .mass = {}});
  return flight;
}

TEST(FlightSettings, TheSameSettingsBuiltInCppFlyAsTheDeckDoes) {
  const sim::FlightSettings from_deck = settings_of(read(kCase6));
  const sim::FlightSettings by_hand = case6_by_hand();
  EXPECT_TRUE(by_hand.same_structure(from_deck));
  ASSERT_EQ(by_hand.initial_state, from_deck.initial_state);  // bit for bit
  const sim::FlightResult deck = sim::fly(from_deck, nullptr);
  const sim::FlightResult hand = sim::fly(by_hand, nullptr);
  ASSERT_EQ(deck.end, sim::FlightEnd::final_event) << deck.reason;
  ASSERT_EQ(hand.end, sim::FlightEnd::final_event) << hand.reason;
  EXPECT_EQ(hand.steps, deck.steps);
  EXPECT_EQ(hand.reason, deck.reason);
  // Every variable the equations of motion compute, bit for bit (the auxiliary outputs depend
  // on what the deck names, which the hand-built phases do not ask for).
  for (const char* name : {"TIME", "XI", "YI", "ZI", "VXI", "VYI", "VZI", "ALTITO", "GDLAT", "LONG", "VELR", "DYNP",
                           "MACH", "DRAG", "MASS"})
    EXPECT_EQ(hand.final_values[*find_variable(name)], deck.final_values[*find_variable(name)]) << name;
}

// The settings can be changed in C++ before flying, as a dispersion of C_D will: the drag table
// doubled in every phase flies, bit for bit, the deck whose table is doubled.
TEST(FlightSettings, ChangedInCppTheyFlyAsTheChangedDeck) {
  sim::FlightSettings flight = settings_of(read(kCase6));
  Diagnostics problems;
  const math::TableSpec cd = test::constant_table("CD_SPHERE", "MACH", 0.2);
  for (sim::PhaseSettings& phase : flight.phases)
    phase.model.aerodynamics.drag_or_axial =
        test::built(vehicle::make_coefficient_sum("CDT", std::span<const math::TableSpec>(&cd, 1), problems), problems);
  std::string doubled = kCase6;
  const std::string values = "F = 0.1, 0.1";
  doubled.replace(doubled.find(values), values.size(), "F = 0.2, 0.2");
  const sim::FlightResult changed = sim::fly(flight, nullptr);
  const sim::FlightResult deck = sim::fly(settings_of(read(doubled)), nullptr);
  ASSERT_EQ(changed.end, sim::FlightEnd::final_event) << changed.reason;
  for (const char* name : {"ALTITO", "VELR", "DRAG", "CD"})
    EXPECT_EQ(changed.final_values[*find_variable(name)], deck.final_values[*find_variable(name)]) << name;
  // and it is another flight: the nominal sphere is faster at 30 s (263 against 241 m/s)
  EXPECT_GT(sim::fly(settings_of(read(kCase6)), nullptr).final_values[variable_id("VELR")],
            changed.final_values[variable_id("VELR")] + 10.0);
}

// A roving event (monitored from event 1 until it occurs) may occur before or after primary event
// 3: the phases in force are 1; 2 over 1; 3 over 1; 3 over (2 over 1); 2 over (3 over 1); and 4
// over each phase it can end, of which 4 over (3 over (2 over 1)) and 4 over (2 over (3 over 1))
// hold the same inputs (RK8 from event 3, DT = 5 s from event 2): one phase. Deck order alone
// would build four.
TEST(FlightSettings, ARovingEventStartsAPhaseOverEachPhaseItCanInterrupt) {
  const sim::FlightSettings flight = settings_of(read(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 400000.0, ALTA = 400000.0, INC = 30.0, DT = 10.0, FESN = 4,
$END
$GENDAT EVENT = 2, EVTYPE = 'ROVING', CRITR = 'TIME', VALUE = 150.0, DT = 5.0 $END
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 100.0, INTEG = 'RK8' $END
$GENDAT EVENT = 4, CRITR = 'TIME', VALUE = 300.0 $END
)"));
  // Phase 0 is event 1's; the roving event's phase over 1 and over 3 differ in their method.
  const sim::PhaseTransition* rove_first = flight.transition(0, 1);
  ASSERT_NE(rove_first, nullptr);
  const sim::PhaseTransition* primary_first = flight.transition(0, 2);
  ASSERT_NE(primary_first, nullptr);
  const sim::PhaseTransition* rove_after = flight.transition(primary_first->to, 1);
  ASSERT_NE(rove_after, nullptr);
  EXPECT_EQ(flight.phases[rove_first->to].integrator, sim::IntegratorKind::rk4);
  EXPECT_EQ(flight.phases[rove_after->to].integrator, sim::IntegratorKind::rk8);
  EXPECT_EQ(flight.phases[rove_after->to].step_s, 5.0);
  EXPECT_EQ(flight.phases[primary_first->to].step_s, 10.0);
  EXPECT_NE(flight.transition(rove_first->to, 2), nullptr);   // event 3 after the roving event
  EXPECT_EQ(flight.transition(rove_after->to, 2), nullptr);   // event 3 cannot occur twice
  EXPECT_EQ(flight.phases.size(), 7u);  // 1; 2/1; 3/1; 3/(2/1); 2/(3/1); 4/(3/1); 4/(3/(2/1)) = 4/(2/(3/1))
  // And it flies: the roving event occurs at 150 s, after event 3, in the RK8 phase.
  const sim::FlightResult flown = sim::fly(flight, nullptr);
  ASSERT_EQ(flown.end, sim::FlightEnd::final_event) << flown.reason;
  ASSERT_EQ(flown.events.size(), 4u);
  EXPECT_EQ(flown.events[1].number, 3.0);
  EXPECT_EQ(flown.events[2].number, 2.0);
}

// Issue 18: the Shuttle benchmark with OUTSIDE = 'ERROR' on its drag table. At each phase start
// the steering was once evaluated with the carried constant still 0, asking C_D at an angle of
// attack of -6.3 deg (outside [0, 40] deg): the flight stopped at t = 250 s. The attitude is now
// held at the event's while the laws' arguments are computed, and the nominal trajectory flies
// to its final event.
TEST(FlightSettings, TheShuttleWithTablesUnderErrorFliesToItsFinalEvent) {
  std::string text = file_text(std::filesystem::path(OPENPOST_EXAMPLES_DIR) / "shuttle_crossrange_search.deck");
  const std::string table = "$TABLE NAME = 'CD_ALPHA',";
  const std::size_t at = text.find(table);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + table.size(), " OUTSIDE = 'ERROR',");
  const sim::FlightResult flown = sim::fly(settings_of(read(text)), nullptr);
  ASSERT_EQ(flown.end, sim::FlightEnd::final_event) << flown.reason;
  EXPECT_GT(flown.events.back().time_s, 1900.0);  // the terminal area interface, ~2000 s
}

}  // namespace
}  // namespace openpost::scenario
