// A flight resumed from a checkpoint (flight.hpp: FlightCheckpoint, resume, resume_point) is the
// flight from the start, bit for bit: with the same deck from every checkpoint of the Delta III
// ascent example, and with a deck changed at an event from the checkpoint resume_point picks, for
// an input of the event's phase (a pitch rate) and for its criterion (the time of an event).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "fly_deck.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/input/search_definition.hpp"

namespace openpost::sim {
namespace {

input::Deck ascent() {
  std::ifstream in(std::filesystem::path(OPENPOST_EXAMPLES_DIR) / "delta3_ascent.deck");
  std::stringstream text;
  text << in.rdbuf();
  return test::read_test_deck(text.str());
}

// Every variable, bit for bit (NaN, the value of a variable a phase does not compute, included).
void expect_identical(const VariableValues& a, const VariableValues& b, const std::string& where) {
  for (std::size_t k = 0; k < kVariableCount; ++k) {
    const auto id = static_cast<VariableId>(k);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a[id]), std::bit_cast<std::uint64_t>(b[id]))
        << where << ": " << variable_info(id).name << " " << a[id] << " vs " << b[id];
  }
}

void expect_same_flight(const FlightResult& resumed, const FlightResult& full, const std::string& where) {
  ASSERT_EQ(resumed.end, full.end) << where << ": " << resumed.reason;
  EXPECT_EQ(resumed.reason, full.reason) << where;
  ASSERT_EQ(resumed.events.size(), full.events.size()) << where;
  for (std::size_t k = 0; k < full.events.size(); ++k) {
    EXPECT_EQ(resumed.events[k].number, full.events[k].number) << where;
    EXPECT_EQ(resumed.events[k].time_s, full.events[k].time_s) << where;
  }
  expect_identical(resumed.final_values, full.final_values, where);
  EXPECT_EQ(resumed.steps + resumed.trial_steps, full.steps + full.trial_steps) << where;
}

TEST(FlightCheckpoint, ResumingWithTheSameDeckIsTheSameFlight) {
  const input::Deck deck = ascent();
  std::vector<FlightCheckpoint> checkpoints;
  FlightOptions options;
  options.checkpoints = &checkpoints;
  const FlightResult full = test::fly_deck(deck, nullptr, options);
  ASSERT_EQ(full.end, FlightEnd::final_event) << full.reason;
  ASSERT_EQ(checkpoints.size(), full.events.size() - 1);  // one per occurrence after event 1
  for (const FlightCheckpoint& c : checkpoints)
    expect_same_flight(resume(c, test::settings_of(deck), nullptr), full, "from event " + std::to_string(c.event_numbers().front()));
}

// The ascent with element `element` of input `input` of event `event` set to `value` (SI).
input::Deck changed(double event, input::InputId input, std::size_t element, double value) {
  input::Deck deck = ascent();
  const std::size_t phase = static_cast<std::size_t>(deck.find_phase(event) - deck.phases.data());
  input::set_input(deck, phase, input, element, value);
  return deck;
}

TEST(FlightCheckpoint, AnInputOfAnEventsPhaseActsFromItsOccurrence) {
  // The second stage's pitch rate, PITPC(2) of event 5 (-0.01 deg/s), made -0.012 deg/s.
  const input::Deck nominal = ascent();
  std::vector<FlightCheckpoint> checkpoints;
  FlightOptions options;
  options.checkpoints = &checkpoints;
  static_cast<void>(test::fly_deck(nominal, nullptr, options));
  const input::Deck deck = changed(5.0, input::input_id("PITPC"), 2, -0.012 * std::numbers::pi / 180.0);
  const FlightCheckpoint* from = scenario::resume_point(checkpoints, nominal, 5.0, input::input_id("PITPC"));
  ASSERT_NE(from, nullptr);
  EXPECT_EQ(from->event_numbers(), std::vector<double>{5.0});
  const FlightResult full = test::fly_deck(deck, nullptr);
  expect_same_flight(resume(*from, test::settings_of(deck), nullptr), full, "PITPC(2) of event 5");
  EXPECT_GT(from->steps(), (full.steps + full.trial_steps) / 10);  // 261 s of the 1344 s not flown again
}

TEST(FlightCheckpoint, ACriterionActsFromTheOccurrenceOfThePrimaryEventBefore) {
  // The time of event 3 (the boosters' drop, TIME = 75.2 s) made 74.5 s: event 3 is watched from
  // event 2's occurrence (t = 10 s), so the flight resumes there.
  const input::Deck nominal = ascent();
  std::vector<FlightCheckpoint> checkpoints;
  FlightOptions options;
  options.checkpoints = &checkpoints;
  static_cast<void>(test::fly_deck(nominal, nullptr, options));
  const input::Deck deck = changed(3.0, input::input_id("VALUE"), 1, 74.5);
  const FlightCheckpoint* from = scenario::resume_point(checkpoints, nominal, 3.0, input::input_id("VALUE"));
  ASSERT_NE(from, nullptr);
  EXPECT_EQ(from->event_numbers(), std::vector<double>{2.0});
  expect_same_flight(resume(*from, test::settings_of(deck), nullptr), test::fly_deck(deck, nullptr), "VALUE of event 3");
}

TEST(FlightCheckpoint, TheInputsOfEventOneHaveNoCheckpoint) {
  const input::Deck nominal = ascent();
  std::vector<FlightCheckpoint> checkpoints;
  FlightOptions options;
  options.checkpoints = &checkpoints;
  static_cast<void>(test::fly_deck(nominal, nullptr, options));
  EXPECT_EQ(scenario::resume_point(checkpoints, nominal, 1.0, input::input_id("WGTSG")), nullptr);
  EXPECT_EQ(scenario::resume_point(checkpoints, nominal, 2.0, input::input_id("VALUE")), nullptr);  // watched from event 1
}

}  // namespace
}  // namespace openpost::sim
