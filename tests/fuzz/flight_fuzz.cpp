// libFuzzer target for `openpost run` without its outputs: a deck that passes the check
// (check_deck.hpp) is flown, its nominal trajectory only when it has a $SEARCH, with few steps
// to a phase and in all so that every input ends quickly. The flight must end without a crash,
// with a reason, and with the cause its end says it has.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "check_deck.hpp"
#include "openpost/sim/flight.hpp"

namespace {

// A phase, or the whole flight, that takes more steps stops (SIM_TOO_MANY_STEPS, an event never
// reached; SIM_TOO_MANY_STEPS_IN_FLIGHT, a repeating event's many phases): a few seconds at most
// under the fuzzer's instrumentation (an 8th-order Runge-Kutta step takes 0.1 to 0.3 ms there),
// within the -timeout of tests/fuzz/CMakeLists.txt.
constexpr std::size_t kMaxStepsPerPhase = 5'000;
constexpr std::size_t kMaxSteps = 10'000;

// Receives the rows as `openpost run` does (it writes them), so that the print times are flown:
// each is at a time.
class Rows final : public openpost::sim::TrajectoryObserver {
 public:
  void row(const openpost::VariableValues& values, std::optional<double>) override {
    if (!std::isfinite(values[openpost::variable_id("TIME")])) __builtin_trap();
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using openpost::sim::FlightEnd;
  const std::optional<openpost::fuzz::CheckedDeck> checked = openpost::fuzz::check_deck(data, size);
  if (!checked) return 0;
  openpost::sim::FlightOptions options;
  options.max_steps_per_phase = kMaxStepsPerPhase;
  options.max_steps = kMaxSteps;
  Rows rows;
  const openpost::sim::FlightResult result = openpost::sim::fly(checked->flight, &rows, options);
  if (result.reason.empty()) __builtin_trap();
  const bool consistent = (result.end == FlightEnd::failed) == result.failure.has_value() &&
                          (result.end == FlightEnd::aborted) == result.abort.has_value();
  if (!consistent) __builtin_trap();
  if (result.end == FlightEnd::final_event &&
      (result.events.empty() || result.events.back().number != checked->flight.final_event_number))
    __builtin_trap();
  return 0;
}
