#pragma once
// A step of a search method along a direction (internal to src/optimize): the model's points on
// the ray w + gamma s, projected onto the bounds (a variable that reaches its bound stays there
// for the rest of the ray), evaluated at the steps the one-dimensional
// minimization (line_search.hpp) asks for, and the lowest of them returned, so that the point
// chosen is not evaluated twice. Shared by PGA, TARGET and the penalty methods.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/weighted_problem.hpp"

namespace openpost::optimize {

// The function minimized along the ray, of an evaluated point; nothing where the point is refused
// (handled like a failed evaluation: the step is cut).
using PointFunction = std::function<std::optional<double>(const WeightedPoint&)>;

struct RayStep {
  std::optional<WeightedPoint> point;  // none: no step lowered the function
  double length = 0.0;                 // |w_new - w|
  std::size_t failures = 0;            // trial points whose model evaluation failed
  std::optional<std::string> failure;  // the last such failure
};

// The one-dimensional minimization a ray uses (line_search.hpp): POST's sequence of fits (PGA,
// TARGET), or the bracketing search (the penalty methods).
enum class LineSearchKind { fits, bracketing };

// From `from` along `direction`, the first trial at `first_step`, no step beyond `max_step`.
[[nodiscard]] RayStep minimize_along_ray(const WeightedProblem& problem, const WeightedPoint& from,
                                         const Eigen::VectorXd& direction, const PointFunction& f, double value_at_0,
                                         double slope_at_0, double first_step, double max_step,
                                         LineSearchKind kind = LineSearchKind::fits);

// Whether every constraint is met at the weighted constraints g.
[[nodiscard]] bool all_met(const Scaling& scaling, std::span<const double> constraints);

// A search's first point: the scaled start held within the bounds, evaluated; or, when that
// evaluation fails, the result that ends the search and says why.
struct StartPoint {
  WeightedPoint point;
  std::optional<SearchResult> failed;
};
[[nodiscard]] StartPoint evaluate_start(const WeightedProblem& problem);

// The search's result at an evaluated point.
[[nodiscard]] SearchResult result_at(const WeightedProblem& problem, const WeightedPoint& point, bool converged,
                                     std::string reason, std::size_t iterations);

// The report of an iteration that ended at `point` having come from `previous`.
[[nodiscard]] IterationReport iteration_report(const WeightedProblem& problem, std::size_t iteration,
                                               const WeightedPoint& previous, const WeightedPoint& point);

[[nodiscard]] Eigen::VectorXd as_vector(std::span<const double> x);

}  // namespace openpost::optimize
