// Work and precision of each propagator (INTEG) on two problems, the issue's table
// (docs/integrators.md): one day of a 400 x 600 km orbit at 51.6 deg over WGS 84 with J2, and
// the three-stage ascent example to orbit insertion. Each run reports its derivative evaluations
// ("evals"), its steps and its distance from a reference ("error_m"): RK8 at 2 s for the orbit,
// RK8 at 0.125 s for the ascent, flown once per process.
//
//   BM_J2Day/<method>     the orbit, by RK4 (60 s), RK8 (60 s), ADAMS (1e-9, 1e-12), ENCKE (RK4 and
//                         RK8, 60 s), RK8 with DTRUAN = 2 deg
//   BM_Ascent/<method>    the ascent, by RK4 (1 s), RK8 (1 s), ADAMS (1e-8, 1e-10)

#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/sim/flight.hpp"

namespace {

using namespace openpost;

// The deck's flight settings: the phases are built once, outside the timed flights.
sim::FlightSettings read(const std::string& text) {
  Diagnostics out;
  std::optional<input::Deck> deck = input::read_deck_text(text, "propagators.deck", out);
  if (!deck) throw std::runtime_error("the benchmark deck does not read");
  std::optional<sim::FlightSettings> settings = scenario::flight_settings(*deck, out);
  if (!settings) throw std::runtime_error("the benchmark deck has a deck error");
  return std::move(*settings);
}

std::string j2_day(const std::string& integration) {
  return R"($GENDAT
  PLANET = 'WGS84', GRAV = 'J2', ATMOS = 'NONE',
  ALTP = 400000.0, ALTA = 600000.0, INC = 51.6, LAN = 30.0, ARGP = 40.0, TRUAN = 0.0,
  )" + integration + R"(
  FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 86400.0 $END
)";
}

// The ascent example to orbit insertion (its event 6), with `integration` replacing its RK4 step.
std::string ascent(const std::string& integration) {
  std::ifstream in(OPENPOST_EXAMPLES_DIR "/delta3_ascent.deck");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("FESN = 7", "FESN = 6");
  replace("INTEG = 'RK4', DT = 1.0,", integration);
  return text;
}

Vec3 final_position(const sim::FlightResult& r) {
  const VariableValues& v = r.final_values;
  return {v[variable_id("XI")], v[variable_id("YI")], v[variable_id("ZI")]};
}

const Vec3& reference(const std::string& text) {
  static std::map<std::string, Vec3> cache;
  auto [it, inserted] = cache.try_emplace(text);
  if (inserted) it->second = final_position(sim::fly(read(text), nullptr));
  return it->second;
}

void run(benchmark::State& state, const std::string& text, const Vec3& reference_position) {
  const sim::FlightSettings settings = read(text);
  sim::FlightResult result;
  for (auto _ : state) {
    result = sim::fly(settings, nullptr);
    benchmark::DoNotOptimize(result.steps);
  }
  if (result.end != sim::FlightEnd::final_event) return state.SkipWithError(result.reason.c_str());
  state.counters["evals"] = static_cast<double>(result.derivative_evaluations);
  state.counters["steps"] = static_cast<double>(result.steps);
  state.counters["error_m"] = (final_position(result) - reference_position).norm();
}

void j2(benchmark::State& state, const std::string& integration) {
  run(state, j2_day(integration), reference(j2_day("INTEG = 'RK8', DT = 2.0,")));
}
void launch(benchmark::State& state, const std::string& integration) {
  run(state, ascent(integration), reference(ascent("INTEG = 'RK8', DT = 0.125,")));
}

BENCHMARK_CAPTURE(j2, RK4_60s, "INTEG = 'RK4', DT = 60.0,")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(j2, RK8_60s, "INTEG = 'RK8', DT = 60.0,")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(j2, ADAMS_1e-9, "INTEG = 'ADAMS', DT = 60.0, RELTOL = 1.0E-9, ABSTOL = 1.0E-6,")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(j2, ADAMS_1e-12, "INTEG = 'ADAMS', DT = 60.0, RELTOL = 1.0E-12, ABSTOL = 1.0E-9,")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(j2, ENCKE_RK4_60s, "INTEG = 'ENCKE', DT = 60.0,")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(j2, ENCKE_RK8_60s, "INTEG = 'ENCKE', ENCKEM = 'RK8', DT = 60.0,")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(j2, RK8_DTRUAN_2deg, "INTEG = 'RK8', DTRUAN = 2.0,")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(launch, RK4_1s, "INTEG = 'RK4', DT = 1.0,")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(launch, RK8_1s, "INTEG = 'RK8', DT = 1.0,")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(launch, ADAMS_1e-8, "INTEG = 'ADAMS', DT = 1.0, RELTOL = 1.0E-8, ABSTOL = 1.0E-6,")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(launch, ADAMS_1e-10, "INTEG = 'ADAMS', DT = 1.0, RELTOL = 1.0E-10, ABSTOL = 1.0E-8,")
    ->Unit(benchmark::kMillisecond);

}  // namespace
