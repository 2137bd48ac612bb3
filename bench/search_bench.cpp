// The search on examples/hohmann_transfer_search.deck (four variables, three constraints; PGA
// converges in 8 iterations, 71 trajectories):
//   BM_HohmannSearch/<method>/<threads>  the whole search, as openpost run does it (no output)
//   BM_HohmannSensitivities/<resumed>/<threads>  one set of sensitivities at the start: four
//       perturbed trajectories, flown from the start (0) or from the checkpoints (1)
// and on examples/delta3_gto_search.deck (thirteen variables, five constraints; the target:
// the ascent optimization converges in under one second):
//   BM_Delta3Search/<threads>  the whole PGA search
//   BM_Delta3Sensitivities/<resumed>/<threads>  one set of sensitivities at the start: thirteen
//       perturbed ascents, the measure of the parallel speed-up
// Counters: trajectories flown and integration steps per search or sensitivity.

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/search.hpp"
#include "openpost/optimize/trajectory_model.hpp"
#include "openpost/optimize/weighted_problem.hpp"

namespace {

using namespace openpost;

input::Deck example(const std::string& name) {
  std::ifstream in(std::string(OPENPOST_EXAMPLES_DIR) + "/" + name);
  std::stringstream text;
  text << in.rdbuf();
  Diagnostics out;
  std::optional<input::Deck> deck = input::read_deck_text(text.str(), name, out);
  if (!deck) throw std::runtime_error("examples/" + name + " does not read");
  return std::move(*deck);
}

input::Deck hohmann() { return example("hohmann_transfer_search.deck"); }

// One set of sensitivities at the deck's start, flown from the start or resumed, on `threads`.
void sensitivities_at_start(benchmark::State& state, const input::Deck& deck) {
  const input::SearchDefinition d = input::search_definition(deck);
  const optimize::TrajectoryModel model(
      deck, d, state.range(0) != 0 ? optimize::PerturbedFlights::resumed : optimize::PerturbedFlights::from_start);
  const optimize::WeightedProblem problem(model, optimize::problem_spec(d));
  const optimize::WeightedPoint start = problem.evaluate(problem.start());
  const std::size_t before = problem.work();
  std::size_t runs = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        problem.sensitivities(start, optimize::DifferenceScheme::forward, static_cast<std::size_t>(state.range(1))));
    ++runs;
  }
  state.counters["steps"] = static_cast<double>(problem.work() - before) / static_cast<double>(runs);
}

void BM_HohmannSearch(benchmark::State& state) {
  const input::Deck deck = hohmann();
  const input::SearchDefinition d = input::search_definition(deck);
  const auto method = state.range(0) == 0 ? optimize::SearchMethod::pga : optimize::SearchMethod::slsqp;
  optimize::SearchSettings settings;
  settings.max_iterations = method == optimize::SearchMethod::pga ? d.max_iterations : 100;
  settings.cost_tolerance = method == optimize::SearchMethod::pga ? d.cost_tolerance : 1e-10;
  settings.variable_tolerance = method == optimize::SearchMethod::pga ? d.variable_tolerance : 1e-8;
  settings.threads = static_cast<std::size_t>(state.range(1));
  optimize::SearchResult r;
  for (auto _ : state) {
    const optimize::TrajectoryModel model(deck, d);
    r = optimize::solve(method, model, optimize::problem_spec(d), settings);
    benchmark::DoNotOptimize(r);
  }
  if (!r.converged) state.SkipWithError(r.reason.c_str());
  state.counters["trajectories"] = static_cast<double>(r.evaluations);
  state.counters["steps"] = static_cast<double>(r.work);
}
BENCHMARK(BM_HohmannSearch)->ArgNames({"slsqp", "threads"})->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})
    ->Unit(benchmark::kMillisecond);

void BM_HohmannSensitivities(benchmark::State& state) { sensitivities_at_start(state, hohmann()); }
BENCHMARK(BM_HohmannSensitivities)->ArgNames({"resumed", "threads"})->Args({0, 1})->Args({1, 1})->Args({0, 2})
    ->Args({1, 2})->Unit(benchmark::kMillisecond);

void BM_Delta3Search(benchmark::State& state) {
  const input::Deck deck = example("delta3_gto_search.deck");
  const input::SearchDefinition d = input::search_definition(deck);
  optimize::SearchSettings settings;
  settings.max_iterations = d.max_iterations;
  settings.cost_tolerance = d.cost_tolerance;
  settings.variable_tolerance = d.variable_tolerance;
  settings.optimization_step = d.optimization_step;
  settings.threads = static_cast<std::size_t>(state.range(0));
  optimize::SearchResult r;
  for (auto _ : state) {
    const optimize::TrajectoryModel model(deck, d);
    r = optimize::solve(optimize::SearchMethod::pga, model, optimize::problem_spec(d), settings);
    benchmark::DoNotOptimize(r);
  }
  if (!r.converged) state.SkipWithError(r.reason.c_str());
  state.counters["trajectories"] = static_cast<double>(r.evaluations);
  state.counters["steps"] = static_cast<double>(r.work);
}
BENCHMARK(BM_Delta3Search)->ArgNames({"threads"})->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Delta3Sensitivities(benchmark::State& state) { sensitivities_at_start(state, example("delta3_gto_search.deck")); }
BENCHMARK(BM_Delta3Sensitivities)->ArgNames({"resumed", "threads"})->Args({0, 1})->Args({1, 1})->Args({0, 2})
    ->Args({1, 2})->Unit(benchmark::kMillisecond);

}  // namespace
