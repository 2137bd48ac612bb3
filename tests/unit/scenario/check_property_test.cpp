// The property of issue 18 over every deck the project has (the corpus of tests/decks and the
// examples): when `openpost check` accepts a deck (it reads, and its flight settings form), its
// flight never stops with a deck-class message: only the run-time failures of the catalog
// (numerical, an event never reached, a table out of range under OUTSIDE = 'ERROR', a mass change
// the state makes impossible) may end it.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "openpost/input/deck_reader.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/sim/flight.hpp"

namespace openpost::scenario {
namespace {

// What the flight itself may report: these depend on the state flown, not on the deck alone.
constexpr std::array<std::string_view, 7> kRunTimeFailures{
    "SIM_STEP_FAILED",        // a step that failed: a table under ERROR, an integrator, a mass change
    "SIM_TOO_MANY_STEPS",     // an event never reached
    "SIM_NO_EVENT_LEFT",      // the secondary events that could end the phase were cancelled
    "SIM_ABORT_NOT_LOCATED",  // a pseudo-abort the locator could not pin down
    "SIM_PHASE_NOT_BUILT",    // a piecewise-linear law whose later event's criterion is met already
    "SIM_STATE_NOT_PHYSICAL",       // a step that left every physical bound
    "SIM_TOO_MANY_EVENTS_AT_ONCE",  // a cascade of events met at one instant
};

std::vector<std::filesystem::path> every_deck() {
  std::vector<std::filesystem::path> decks;
  for (const char* root : {OPENPOST_TEST_DECKS_DIR, OPENPOST_EXAMPLES_DIR})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().extension() == ".deck") decks.push_back(entry.path());
  std::ranges::sort(decks);
  return decks;
}

TEST(CheckProperty, ADeckThatChecksNeverStopsItsFlightWithADeckError) {
  const std::vector<std::filesystem::path> decks = every_deck();
  ASSERT_GT(decks.size(), 100u);  // the corpus and the examples are there
  std::size_t checked = 0, flown = 0;
  for (const std::filesystem::path& path : decks) {
    SCOPED_TRACE(path.string());
    Diagnostics problems;
    const std::optional<input::Deck> deck = input::read_deck(path.string(), problems);
    if (!deck) continue;
    const std::optional<sim::FlightSettings> settings = flight_settings(*deck, problems);
    if (!settings || problems.has_errors()) continue;
    ++checked;
    sim::FlightOptions options;
    options.max_steps_per_phase = 2'000'000;  // bounded: a deck whose event is never reached stops
    const sim::FlightResult result = sim::fly(*settings, nullptr, options);
    ++flown;
    if (result.end != sim::FlightEnd::failed) continue;
    ASSERT_TRUE(result.failure.has_value());
    EXPECT_NE(std::ranges::find(kRunTimeFailures, result.failure->id), kRunTimeFailures.end())
        << result.failure->id << ": " << result.reason;
  }
  RecordProperty("decks", static_cast<int>(decks.size()));
  RecordProperty("checked_and_flown", static_cast<int>(flown));
  EXPECT_GT(checked, 20u);
}

}  // namespace
}  // namespace openpost::scenario
