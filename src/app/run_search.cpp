#include "run_search.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <vector>

#include "openpost/core/units.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/slsqp.hpp"
#include "openpost/optimize/trajectory_model.hpp"
#include "openpost/output/atomic_file.hpp"
#include "openpost/output/iterations_csv.hpp"
#include "run_trajectory.hpp"

namespace openpost::app {
namespace {

// The search block of summary.json: the method, the outcome, the cost, every constraint and
// independent variable at the final point.
output::SearchRecord search_record(const input::SearchDefinition& definition, const optimize::SearchResult& result) {
  output::SearchRecord record;
  record.method = definition.method;
  record.converged = result.converged;
  record.iterations = static_cast<int>(result.iterations);
  record.trajectories = static_cast<int>(result.evaluations);
  if (definition.cost) record.cost_si = std::pair{definition.cost->variable, result.final_values.cost};
  for (std::size_t j = 0; j < definition.constraints.size(); ++j) {
    const input::SearchDependent& c = definition.constraints[j];
    const double value = j < result.final_values.constraint_values.size() ? result.final_values.constraint_values[j] : 0.0;
    record.constraints.push_back({.variable = c.variable, .event = c.event, .value_si = value, .target_si = c.target_si,
                                  .type = c.type});
  }
  for (std::size_t i = 0; i < definition.independents.size(); ++i) {
    const input::SearchIndependent& v = definition.independents[i];
    record.independents.push_back({.input = v.name, .event = v.event, .value_si = result.u.at(i), .dimension = v.dimension});
  }
  return record;
}

// The iteration line of standard output: iteration, weighted cost, constraint error in
// tolerances, step, trajectories so far, and the independent variables in the deck's units.
std::string iteration_line(const optimize::IterationReport& r, const input::SearchDefinition& definition, UnitSystem units) {
  std::string line = fmt::format("{:>5} {:>16.9g} {:>12.4g} {:>10.3g} {:>6}", r.iteration, r.weighted_cost,
                                 r.constraint_error, r.step, r.evaluations);
  for (std::size_t i = 0; i < r.u.size(); ++i)
    line += fmt::format(" {:>16.9g}", from_si(r.u[i], definition.independents[i].dimension, units));
  return line;
}

}  // namespace

int run_search(const input::Deck& deck, const std::filesystem::path& out_dir) {
  const input::SearchDefinition definition = input::search_definition(deck);
  if (definition.method != "SLSQP") {
    const int status = run_trajectory(deck, out_dir);
    if (status != 0) return status;
    fmt::print(stderr,
               "openpost run: SRCHM = '{}' is not yet available in this version (only 'SLSQP' is): the nominal "
               "trajectory was flown, nothing was targeted or optimized.\n",
               definition.method);
    return 3;
  }
  const optimize::TrajectoryModel model(deck, definition);
  const optimize::ProblemSpec spec = optimize::problem_spec(definition);

  std::string header = fmt::format("{:>5} {:>16} {:>12} {:>10} {:>6}", "iter", "cost", "c_error", "step", "traj");
  for (const input::SearchIndependent& v : definition.independents) header += fmt::format(" {:>16}", v.name);
  fmt::print("search: SLSQP, {} variable(s), {} constraint(s){}\n{}\n", spec.variables.size(), spec.constraints.size(),
             spec.cost ? fmt::format(", {} {}", spec.sense == optimize::Sense::maximize ? "maximize" : "minimize", *spec.cost)
                       : std::string(", targeting"),
             header);
  std::vector<output::IterationRecord> iterations;
  optimize::SlsqpSettings settings;
  settings.max_iterations = definition.max_iterations;
  settings.on_iteration = [&](const optimize::IterationReport& r) {
    fmt::print("{}\n", iteration_line(r, definition, deck.units));
    iterations.push_back({.iteration = static_cast<int>(r.iteration), .cost = r.weighted_cost,
                          .constraint_error = r.constraint_error, .step = r.step,
                          .trajectories = static_cast<int>(r.evaluations)});
  };
  const optimize::SearchResult result = optimize::solve_slsqp(model, spec, settings);
  fmt::print("search {}: {} ({} iterations, {} trajectories); constraint error {:.4g} tolerances\n",
             result.converged ? "converged" : "did not converge", result.reason, result.iterations, result.evaluations,
             result.constraint_error);
  std::filesystem::create_directories(out_dir);
  output::write_file_atomically(out_dir / "iterations.csv", output::iterations_csv(iterations));
  return run_trajectory(model.deck_at(result.u), out_dir, search_record(definition, result));
}

}  // namespace openpost::app
