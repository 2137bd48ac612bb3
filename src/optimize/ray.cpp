#include "ray.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <utility>

#include "openpost/optimize/line_search.hpp"

namespace openpost::optimize {

Eigen::VectorXd as_vector(std::span<const double> x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

RayStep minimize_along_ray(const WeightedProblem& problem, const WeightedPoint& from, const Eigen::VectorXd& direction,
                           const PointFunction& f, double value_at_0, double slope_at_0, double first_step,
                           double max_step, LineSearchKind kind) {
  const Scaling& scaling = problem.scaling();
  std::vector<std::pair<double, WeightedPoint>> points;
  RayStep step;
  const LineFunction along = [&](double gamma) -> std::optional<double> {
    std::vector<double> w = from.w;
    for (std::size_t i = 0; i < w.size(); ++i)
      w[i] = std::clamp(w[i] + gamma * direction(static_cast<Eigen::Index>(i)), scaling.scaled_lower(i),
                        scaling.scaled_upper(i));
    WeightedPoint p = problem.evaluate(w);
    if (!p.ok()) {
      ++step.failures;
      step.failure = p.raw.failure;
      return std::nullopt;
    }
    const std::optional<double> value = f(p);
    if (value) points.emplace_back(gamma, std::move(p));
    return value;
  };
  const LineSearchResult best =
      kind == LineSearchKind::fits ? minimize_along_line(along, value_at_0, slope_at_0, first_step, max_step)
                                   : bracket_minimum_along_line(along, value_at_0, slope_at_0, first_step, max_step);
  if (best.step <= 0.0) return step;
  const auto it = std::ranges::find(points, best.step, &std::pair<double, WeightedPoint>::first);
  step.point = std::move(it->second);
  step.length = (as_vector(step.point->w) - as_vector(from.w)).norm();
  return step;
}

bool all_met(const Scaling& scaling, std::span<const double> constraints) {
  for (std::size_t j = 0; j < constraints.size(); ++j)
    if (!scaling.met(j, constraints[j])) return false;
  return true;
}

StartPoint evaluate_start(const WeightedProblem& problem) {
  const Scaling& scaling = problem.scaling();
  std::vector<double> start = problem.start();
  for (std::size_t i = 0; i < start.size(); ++i)
    start[i] = std::clamp(start[i], scaling.scaled_lower(i), scaling.scaled_upper(i));
  StartPoint s{.point = problem.evaluate(start), .failed = std::nullopt};
  if (!s.point.ok())
    s.failed = result_at(problem, s.point, false, fmt::format("the starting point failed: {}", *s.point.raw.failure), 0);
  return s;
}

SearchResult result_at(const WeightedProblem& problem, const WeightedPoint& point, bool converged, std::string reason,
                       std::size_t iterations) {
  SearchResult r;
  r.converged = converged;
  r.reason = std::move(reason);
  r.u = problem.scaling().physical_variables(point.w);
  r.final_values = point.raw;
  // A failed point's cost is not known; its constraint error neither unless every constraint's is.
  const bool every_constraint = point.constraints.size() == problem.constraint_count();
  r.weighted_cost = point.ok() ? point.cost : std::numeric_limits<double>::quiet_NaN();
  r.constraint_error = every_constraint ? problem.scaling().constraint_error(point.constraints)
                                        : std::numeric_limits<double>::quiet_NaN();
  r.iterations = iterations;
  r.evaluations = problem.evaluations();
  r.work = problem.work();
  return r;
}

IterationReport iteration_report(const WeightedProblem& problem, std::size_t iteration, const WeightedPoint& previous,
                                 const WeightedPoint& point) {
  return IterationReport{.iteration = iteration,
                         .cost = point.raw.cost,
                         .weighted_cost = point.cost,
                         .constraint_error = problem.scaling().constraint_error(point.constraints),
                         .step = (as_vector(point.w) - as_vector(previous.w)).norm(),
                         .optimization_step = 0.0,
                         .correction_step = 0.0,
                         .active_constraints = 0,
                         .evaluations = problem.evaluations(),
                         .u = problem.scaling().physical_variables(point.w)};
}

}  // namespace openpost::optimize
