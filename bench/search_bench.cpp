// The search on examples/hohmann_transfer_search.deck (four variables, three constraints; PGA
// converges in 8 iterations, 71 trajectories):
//   BM_HohmannSearch/<method>/<threads>  the whole search, as openpost run does it (no output)
//   BM_HohmannSensitivities/<resumed>/<threads>  one set of sensitivities at the start: four
//       perturbed trajectories, flown from the start (0) or from the checkpoints (1)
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

input::Deck hohmann() {
  std::ifstream in(std::string(OPENPOST_EXAMPLES_DIR) + "/hohmann_transfer_search.deck");
  std::stringstream text;
  text << in.rdbuf();
  Diagnostics out;
  std::optional<input::Deck> deck = input::read_deck_text(text.str(), "hohmann_transfer_search.deck", out);
  if (!deck) throw std::runtime_error("examples/hohmann_transfer_search.deck does not read");
  return std::move(*deck);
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

void BM_HohmannSensitivities(benchmark::State& state) {
  const input::Deck deck = hohmann();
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
BENCHMARK(BM_HohmannSensitivities)->ArgNames({"resumed", "threads"})->Args({0, 1})->Args({1, 1})->Args({0, 2})
    ->Args({1, 2})->Unit(benchmark::kMillisecond);

}  // namespace
