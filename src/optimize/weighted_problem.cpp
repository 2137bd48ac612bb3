#include "openpost/optimize/weighted_problem.hpp"

#include <fmt/format.h>
#include <omp.h>

#include "openpost/core/thread_team.hpp"

#include <cstdint>
#include <exception>
#include <limits>
#include <utility>

namespace openpost::optimize {

WeightedProblem::WeightedProblem(const Model& model, const ProblemSpec& spec, std::stop_token stop,
                                 FailureObserver on_failure)
    : model_(model), scaling_(spec), stop_(std::move(stop)), on_failure_(std::move(on_failure)) {}

std::vector<double> WeightedProblem::start() const {
  std::vector<double> u;
  for (const IndependentVariable& v : scaling_.spec().variables) u.push_back(v.start);
  return scaling_.scaled_variables(u);
}

WeightedPoint WeightedProblem::evaluate(std::span<const double> w) const {
  WeightedPoint p = weighed(w, model_.evaluate(scaling_.physical_variables(w)));
  if (!p.ok()) report_failure(p, std::nullopt);
  return p;
}

WeightedPoint WeightedProblem::evaluate_near(std::span<const double> w, std::size_t changed,
                                             const WeightedPoint& base) const {
  return weighed(w, model_.evaluate_near(scaling_.physical_variables(w), changed, base.raw));
}

WeightedPoint WeightedProblem::weighed(std::span<const double> w, Evaluation raw) const {
  WeightedPoint p;
  p.w.assign(w.begin(), w.end());
  evaluations_ += raw.evaluations;
  work_ += raw.work;
  if (stop_.stop_requested()) throw SearchInterrupted();
  p.raw = std::move(raw);
  // A failed evaluation may give the values it reached (NaN for the others), or none; a good one
  // must give them all.
  if (p.raw.constraint_values.size() != constraint_count()) {
    if (!p.raw.failure)
      p.raw.failure = fmt::format("the model gave {} constraint values for {} constraints",
                                  p.raw.constraint_values.size(), constraint_count());
    p.cost = std::numeric_limits<double>::quiet_NaN();
    return p;
  }
  p.cost = scaling_.scaled_cost(p.raw.cost);
  for (std::size_t j = 0; j < constraint_count(); ++j)
    p.constraints.push_back(scaling_.scaled_constraint(j, p.raw.constraint_values[j]));
  return p;
}

Sensitivities WeightedProblem::sensitivities(const WeightedPoint& at, DifferenceScheme scheme,
                                             std::size_t threads) const {
  if (const std::optional<ModelDerivatives> own =
          model_.derivatives(scaling_.physical_variables(at.w), at.raw, scheme, threads)) {
    evaluations_ += own->evaluations;
    work_ += own->work;
    if (stop_.stop_requested()) throw SearchInterrupted();
    return weighed(*own);
  }
  return differenced(at, scheme, threads);
}

Sensitivities WeightedProblem::weighed(const ModelDerivatives& raw) const {
  Sensitivities s;
  if (!raw.failure.empty()) {
    s.failure = raw.failure;
    return s;
  }
  const auto n = static_cast<Eigen::Index>(variable_count()), m = static_cast<Eigen::Index>(constraint_count());
  if (raw.cost_gradient.size() != n || raw.jacobian.rows() != m || raw.jacobian.cols() != n) {
    s.failure = fmt::format("the model gave {}x{} derivatives for {} constraints and {} variables",
                            raw.jacobian.rows(), raw.jacobian.cols(), m, n);
    return s;
  }
  // dP/dw_i = W_F dF/du_i / W_u,ii; dg_j/dw_i = W_e,jj dc_j/du_i / W_u,ii.
  Eigen::VectorXd per_variable(n), per_constraint(m);
  for (Eigen::Index i = 0; i < n; ++i) per_variable(i) = 1.0 / scaling_.variable_weight(static_cast<std::size_t>(i));
  for (Eigen::Index j = 0; j < m; ++j) per_constraint(j) = scaling_.constraint_weight(static_cast<std::size_t>(j));
  s.cost_gradient = scaling_.cost_weight() * raw.cost_gradient.cwiseProduct(per_variable);
  s.jacobian = per_constraint.asDiagonal() * raw.jacobian * per_variable.asDiagonal();
  return s;
}

std::vector<WeightedPoint> WeightedProblem::perturbed(const WeightedPoint& at, std::span<const Perturbation> steps,
                                                     std::size_t threads) const {
  std::vector<WeightedPoint> points(steps.size());
  const auto count = static_cast<std::int64_t>(steps.size());
  const int team = thread_team(threads, steps.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (std::int64_t k = 0; k < count; ++k) {
    const Perturbation& step = steps[static_cast<std::size_t>(k)];
    std::vector<double> w = at.w;
    w[step.variable] = at.w[step.variable] + step.scaled;
    try {
      points[static_cast<std::size_t>(k)] = evaluate_near(w, step.variable, at);
    } catch (const std::exception& e) {  // none may leave the parallel region
      points[static_cast<std::size_t>(k)].w = std::move(w);
      points[static_cast<std::size_t>(k)].raw.failure = e.what();
    }
  }
  if (stop_.stop_requested()) throw SearchInterrupted();
  // The failures in the order of the steps, whatever the threads did.
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!points[k].ok()) report_failure(points[k], steps[k].variable);
  return points;
}

void WeightedProblem::report_failure(const WeightedPoint& p, std::optional<std::size_t> perturbed) const {
  if (!on_failure_) return;
  on_failure_(FailedEvaluation{.u = scaling_.physical_variables(p.w),
                               .reason = p.raw.failure.value_or(""),
                               .perturbed = perturbed,
                               .evaluations = evaluations()});
}

Sensitivities WeightedProblem::differenced(const WeightedPoint& at, DifferenceScheme scheme, std::size_t threads,
                                           std::span<const std::size_t> only) const {
  const std::size_t n = variable_count(), m = constraint_count();
  std::vector<std::size_t> variables(only.begin(), only.end());
  if (variables.empty())
    for (std::size_t i = 0; i < n; ++i) variables.push_back(i);
  const bool central = scheme == DifferenceScheme::central;
  // Each variable's +h, and -h for central differences; step k is variable variables[k / sides].
  const std::size_t sides = central ? 2 : 1;
  std::vector<Perturbation> steps;
  for (std::size_t i : variables) {
    steps.push_back({i, scaling_.scaled_perturbation(i)});
    if (central) steps.push_back({i, -scaling_.scaled_perturbation(i)});
  }
  const std::vector<WeightedPoint> flown = perturbed(at, steps, threads);
  // Forward differences whose +h failed (the point is next to an abort, say) are flown at -h:
  // backward differences, of the same order.
  std::vector<Perturbation> backward;
  std::vector<std::size_t> backward_of(variables.size(), variables.size());  // index into `backward`
  for (std::size_t k = 0; !central && k < variables.size(); ++k)
    if (!flown[k].ok()) {
      backward_of[k] = backward.size();
      backward.push_back({variables[k], -scaling_.scaled_perturbation(variables[k])});
    }
  const std::vector<WeightedPoint> flown_backward = perturbed(at, backward, threads);

  Sensitivities s;
  s.cost_gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  s.jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < variables.size(); ++k) {
    const std::size_t i = variables[k];
    const WeightedPoint& plus = flown[k * sides];
    const WeightedPoint* minus = central                          ? &flown[k * sides + 1]
                                 : backward_of[k] < backward.size() ? &flown_backward[backward_of[k]]
                                                                    : nullptr;
    // Central where both sides flew, else one-sided from `at` on the side that did.
    const WeightedPoint* high = plus.ok() ? &plus : &at;
    const WeightedPoint* low = minus && minus->ok() ? minus : &at;
    if (high == low) {
      s.failure = fmt::format("perturbing {} failed on both sides: {}", scaling_.spec().variables[i].name,
                              plus.raw.failure.value_or(""));
      return s;
    }
    const double span = (high == &plus && low == minus ? 2.0 : 1.0) * scaling_.scaled_perturbation(i);
    const auto col = static_cast<Eigen::Index>(i);
    s.cost_gradient(col) = (high->cost - low->cost) / span;
    for (std::size_t j = 0; j < m; ++j)
      s.jacobian(static_cast<Eigen::Index>(j), col) = (high->constraints[j] - low->constraints[j]) / span;
  }
  return s;
}

}  // namespace openpost::optimize
