// The Monte Carlo machinery (docs/montecarlo.md) on NESC check-case 6 (the sphere drop, 300 RK4
// steps) and examples/delta3_ascent.deck (the three-stage ascent to orbit), each with a $MONTE
// dispersing two inputs of event 1:
//   (case 6: ALTITO and WGTSG; the ascent: the launch site's latitude GCLAT and heading YAWPC)
//   BM_*Trajectory   the nominal trajectory alone, its flight settings made once (the baseline)
//   BM_*Sample       one sample: its draw, its deck with the dispersed inputs set, its flight
//                    settings, the flight, its outputs and its row (fly_sample + sample_row)
//   BM_*Machinery    the same without the flight: what Monte Carlo adds to each trajectory
//   BM_Case6Samples/threads  200 samples through run_samples on 1 and 2 threads (real time):
//                    samples per second, and the scaling

#include <benchmark/benchmark.h>

#include <fstream>
#include <mutex>
#include <sstream>
#include <string>

#include "case6_deck.hpp"
#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/montecarlo/runner.hpp"
#include "openpost/montecarlo/sample_flight.hpp"
#include "openpost/montecarlo/sampler.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/sim/flight.hpp"

namespace {

using namespace openpost;

// Case 6 with two inputs dispersed and its impact recorded.
std::string case6_monte() {
  return std::string(bench::kCase6Deck) +
         "$MONTE NSAMP = 200, DISVR = 'ALTITO', 'WGTSG', DISSIG = 100.0, 0.5, MCVR = 'ALTITO', 'VELR',\n"
         "  MCEV = 100.0, 100.0 $END\n";
}

std::string ascent_monte() {
  std::ifstream in(OPENPOST_EXAMPLES_DIR "/delta3_ascent.deck");
  std::stringstream text;
  text << in.rdbuf()
       << "$MONTE NSAMP = 200, DISVR = 'GCLAT', 'YAWPC', DISSIG = 0.001, 0.01, DISEV = 1.0, 1.0,\n"
          "  MCVR = 'ALTITO', 'VELI', MCEV = 7.0, 7.0 $END\n";
  return text.str();
}

input::Deck read(const std::string& text) {
  Diagnostics out;
  std::optional<input::Deck> deck = input::read_deck_text(text, "bench.deck", out);
  if (!deck) throw std::runtime_error("the benchmark deck does not read: " + format_diagnostic(out.items().front()));
  return std::move(*deck);
}

void trajectory(benchmark::State& state, const input::Deck& deck) {
  Diagnostics out;
  const sim::FlightSettings settings = *scenario::flight_settings(deck, out);
  for (auto _ : state) benchmark::DoNotOptimize(sim::fly(settings, nullptr));
}

void sample(benchmark::State& state, const input::Deck& deck) {
  const input::MonteDefinition m = input::monte_definition(deck);
  const montecarlo::Sampler sampler(m);
  std::size_t k = 0;
  for (auto _ : state) {
    const montecarlo::SampleInputs inputs = sampler.draw(k++ % m.sample_count());
    const montecarlo::SampleOutcome outcome = montecarlo::fly_sample(deck, m, inputs, {});
    benchmark::DoNotOptimize(montecarlo::sample_row(k, m, inputs.values_si, outcome, deck.units));
  }
}

void machinery(benchmark::State& state, const input::Deck& deck) {
  const input::MonteDefinition m = input::monte_definition(deck);
  const montecarlo::Sampler sampler(m);
  std::size_t k = 0;
  const montecarlo::SampleOutcome outcome{.status = montecarlo::SampleStatus::done, .reason = "final event",
                                          .outputs_si = std::vector<double>(m.outputs.size(), 1.0), .interrupted = false};
  for (auto _ : state) {
    const montecarlo::SampleInputs inputs = sampler.draw(k++ % m.sample_count());
    input::Deck copy = deck;
    for (std::size_t i = 0; i < m.dispersions.size(); ++i)
      input::set_input(copy, m.dispersions[i].phase, m.dispersions[i].input, m.dispersions[i].element, inputs.values_si[i]);
    Diagnostics out;
    benchmark::DoNotOptimize(scenario::flight_settings(copy, out));
    benchmark::DoNotOptimize(montecarlo::sample_row(k, m, inputs.values_si, outcome, deck.units));
  }
}

const input::Deck& case6() {
  static const input::Deck deck = read(case6_monte());
  return deck;
}
const input::Deck& ascent() {
  static const input::Deck deck = read(ascent_monte());
  return deck;
}

void BM_Case6Trajectory(benchmark::State& s) { trajectory(s, case6()); }
void BM_Case6Sample(benchmark::State& s) { sample(s, case6()); }
void BM_Case6Machinery(benchmark::State& s) { machinery(s, case6()); }
void BM_AscentTrajectory(benchmark::State& s) { trajectory(s, ascent()); }
void BM_AscentSample(benchmark::State& s) { sample(s, ascent()); }
void BM_AscentMachinery(benchmark::State& s) { machinery(s, ascent()); }

void BM_Case6Samples(benchmark::State& state) {
  const input::MonteDefinition m = input::monte_definition(case6());
  for (auto _ : state) {
    std::size_t rows = 0;
    montecarlo::RunOptions options;
    options.threads = static_cast<std::size_t>(state.range(0));
    options.on_sample = [&](const output::SampleRow&) { ++rows; };
    montecarlo::run_samples(case6(), m, options);
    benchmark::DoNotOptimize(rows);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.sample_count()));
}

BENCHMARK(BM_Case6Trajectory)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Case6Sample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Case6Machinery)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AscentTrajectory)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AscentSample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AscentMachinery)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Case6Samples)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
