#include "openpost/optimize/slsqp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ray.hpp"

namespace openpost::optimize {
namespace {

// NLopt asks for the cost and each constraint set separately at the same point: one evaluation
// and one set of sensitivities per point serve them all.
class Callbacks {
 public:
  Callbacks(const WeightedProblem& problem, DifferenceScheme scheme, std::size_t threads,
            const IterationObserver& observer)
      : problem_(problem), scheme_(scheme), threads_(threads), observer_(observer) {}

  const WeightedPoint& point(const double* x, unsigned n, bool gradient) {
    if (!point_ || !std::equal(x, x + n, point_->w.begin())) {
      WeightedPoint next = problem_.evaluate(std::vector<double>(x, x + n));
      sensitivities_.reset();
      ++iterations_;
      if (observer_ && next.ok()) observer_(iteration_report(problem_, iterations_, point_ ? *point_ : next, next));
      point_ = std::move(next);
    }
    if (point_->raw.failure) fail(*point_->raw.failure);
    if (gradient && !sensitivities_) {
      sensitivities_ = problem_.sensitivities(*point_, scheme_, threads_);
      if (sensitivities_->failure) fail(*sensitivities_->failure);
    }
    return *point_;
  }
  [[nodiscard]] const Sensitivities& sensitivities() const { return *sensitivities_; }
  [[nodiscard]] const std::optional<std::string>& failure() const { return failure_; }
  [[nodiscard]] std::size_t iterations() const { return iterations_; }
  [[nodiscard]] const WeightedProblem& problem() const { return problem_; }

 private:
  [[noreturn]] void fail(const std::string& why) {
    failure_ = why;
    throw nlopt::forced_stop();
  }

  const WeightedProblem& problem_;
  DifferenceScheme scheme_;
  std::size_t threads_;
  const IterationObserver& observer_;
  std::optional<WeightedPoint> point_;
  std::optional<Sensitivities> sensitivities_;
  std::optional<std::string> failure_;
  std::size_t iterations_ = 0;
};

// The constraints of one kind, in NLopt's form f(w) <= 0 (inequalities: -g_j) or f(w) = 0.
struct ConstraintSet {
  Callbacks* callbacks;
  std::vector<std::size_t> indices;
  bool inequality;
};

double cost(unsigned n, const double* x, double* gradient, void* data) {
  auto& c = *static_cast<Callbacks*>(data);
  const WeightedPoint& p = c.point(x, n, gradient != nullptr);
  if (gradient)
    for (unsigned i = 0; i < n; ++i) gradient[i] = c.sensitivities().cost_gradient(i);
  return p.cost;
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* gradient, void* data) {
  auto& set = *static_cast<ConstraintSet*>(data);
  const WeightedPoint& p = set.callbacks->point(x, n, gradient != nullptr);
  const double sign = set.inequality ? -1.0 : 1.0;
  for (unsigned k = 0; k < m; ++k) {
    const std::size_t j = set.indices[k];
    result[k] = sign * p.constraints[j];
    if (gradient)
      for (unsigned i = 0; i < n; ++i)
        gradient[k * n + i] = sign * set.callbacks->sensitivities().jacobian(static_cast<Eigen::Index>(j), i);
  }
}

std::string result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::FTOL_REACHED: return "the cost changed less than its tolerance";
    case nlopt::XTOL_REACHED: return "the variables changed less than their tolerance";
    case nlopt::MAXEVAL_REACHED: return "MAXITR evaluations reached";
    case nlopt::STOPVAL_REACHED: return "the cost reached its stop value";
    case nlopt::MAXTIME_REACHED: return "the time limit was reached";
    default: return fmt::format("NLopt result {}", static_cast<int>(r));
  }
}

}  // namespace

SearchResult solve_slsqp(const Model& model, const ProblemSpec& spec, const SearchSettings& settings) {
  const WeightedProblem problem(model, spec, settings.stop);
  const Scaling& scaling = problem.scaling();
  const auto n = static_cast<unsigned>(problem.variable_count());
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  Callbacks callbacks(problem, settings.differences, settings.threads, settings.on_iteration);

  std::vector<double> lower(n), upper(n);
  for (unsigned i = 0; i < n; ++i) {
    lower[i] = scaling.scaled_lower(i);
    upper[i] = scaling.scaled_upper(i);
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(cost, &callbacks);
  ConstraintSet equalities{&callbacks, {}, false}, inequalities{&callbacks, {}, true};
  for (std::size_t j = 0; j < problem.constraint_count(); ++j)
    (spec.constraints[j].kind == ConstraintKind::equal ? equalities : inequalities).indices.push_back(j);
  // A hundredth of each tolerance (the weighted constraints are in tolerances).
  if (!equalities.indices.empty())
    opt.add_equality_mconstraint(constraints, &equalities, std::vector<double>(equalities.indices.size(), 1e-2));
  if (!inequalities.indices.empty())
    opt.add_inequality_mconstraint(constraints, &inequalities, std::vector<double>(inequalities.indices.size(), 1e-2));
  // Targeting only, P is 0 everywhere: the change of the variables ends the search instead.
  if (spec.cost)
    opt.set_ftol_abs(settings.cost_tolerance);
  else
    opt.set_xtol_abs(settings.variable_tolerance);
  opt.set_maxeval(static_cast<int>(settings.max_iterations));

  std::vector<double> w = problem.start();
  for (unsigned i = 0; i < n; ++i) w[i] = std::clamp(w[i], lower[i], upper[i]);
  SearchResult result;
  nlopt::result status = nlopt::FAILURE;
  try {
    double value = 0.0;
    status = opt.optimize(w, value);
    result.reason = result_text(status);
  } catch (const nlopt::forced_stop&) {
    result.reason = fmt::format("the model failed: {}", callbacks.failure().value_or("(no reason given)"));
  } catch (const std::exception& e) {
    result.reason = fmt::format("SLSQP stopped: {}", e.what());
  }
  // NLopt turns the callbacks' SearchInterrupted into a failure of its own.
  if (settings.stop.stop_requested()) throw SearchInterrupted();
  const WeightedPoint final_point = problem.evaluate(w);
  result.u = scaling.physical_variables(w);
  result.final_values = final_point.raw;
  result.iterations = callbacks.iterations();
  result.evaluations = problem.evaluations();
  result.work = problem.work();
  if (!final_point.ok()) {
    result.reason += fmt::format("; the model failed at the final point: {}", *final_point.raw.failure);
    return result;
  }
  result.weighted_cost = final_point.cost;
  result.constraint_error = scaling.constraint_error(final_point.constraints);
  bool all_met = true;
  for (std::size_t j = 0; j < problem.constraint_count(); ++j) all_met = all_met && scaling.met(j, final_point.constraints[j]);
  const bool stopped_well = status == nlopt::SUCCESS || status == nlopt::FTOL_REACHED || status == nlopt::XTOL_REACHED;
  result.converged = stopped_well && all_met;
  if (stopped_well && !all_met) result.reason += "; but a constraint is not met";
  return result;
}

}  // namespace openpost::optimize
