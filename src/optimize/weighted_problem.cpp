#include "openpost/optimize/weighted_problem.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cstdint>
#include <exception>
#include <utility>

namespace openpost::optimize {

WeightedProblem::WeightedProblem(const Model& model, const ProblemSpec& spec, std::stop_token stop)
    : model_(model), scaling_(spec), stop_(std::move(stop)) {}

std::vector<double> WeightedProblem::start() const {
  std::vector<double> u;
  for (const IndependentVariable& v : scaling_.spec().variables) u.push_back(v.start);
  return scaling_.scaled_variables(u);
}

WeightedPoint WeightedProblem::evaluate(std::span<const double> w) const {
  return weighed(w, model_.evaluate(scaling_.physical_variables(w)));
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
  if (p.raw.failure) return p;
  if (p.raw.constraint_values.size() != constraint_count()) {
    p.raw.failure = fmt::format("the model gave {} constraint values for {} constraints",
                                p.raw.constraint_values.size(), constraint_count());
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

Sensitivities WeightedProblem::differenced(const WeightedPoint& at, DifferenceScheme scheme, std::size_t threads,
                                           std::span<const std::size_t> only) const {
  const std::size_t n = variable_count(), m = constraint_count();
  std::vector<std::size_t> variables(only.begin(), only.end());
  if (variables.empty())
    for (std::size_t i = 0; i < n; ++i) variables.push_back(i);
  const bool central = scheme == DifferenceScheme::central;
  // Trial k: variable variables[k / sides], plus (k even or forward) or minus (k odd, central).
  const std::size_t sides = central ? 2 : 1;
  std::vector<WeightedPoint> trials(variables.size() * sides);
  const auto count = static_cast<std::int64_t>(trials.size());
  const int team = threads > 0 ? static_cast<int>(threads) : omp_get_num_procs();
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (std::int64_t k = 0; k < count; ++k) {
    const auto trial = static_cast<std::size_t>(k);
    const std::size_t i = variables[trial / sides];
    const double h = scaling_.scaled_perturbation(i);
    std::vector<double> w = at.w;
    w[i] = at.w[i] + (trial % sides == 0 ? h : -h);
    try {
      trials[trial] = evaluate_near(w, i, at);
    } catch (const std::exception& e) {  // none may leave the parallel region
      trials[trial].raw.failure = e.what();
    }
  }
  if (stop_.stop_requested()) throw SearchInterrupted();
  Sensitivities s;
  s.cost_gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  s.jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < variables.size(); ++k) {
    const std::size_t i = variables[k];
    const WeightedPoint& plus = trials[k * sides];
    const WeightedPoint& base = central ? trials[k * sides + 1] : at;
    for (const WeightedPoint* p : {&plus, &base})
      if (p->raw.failure) {
        s.failure = fmt::format("perturbing {}: {}", scaling_.spec().variables[i].name, *p->raw.failure);
        return s;
      }
    const double span = (central ? 2.0 : 1.0) * scaling_.scaled_perturbation(i);
    const auto col = static_cast<Eigen::Index>(i);
    s.cost_gradient(col) = (plus.cost - base.cost) / span;
    for (std::size_t j = 0; j < m; ++j)
      s.jacobian(static_cast<Eigen::Index>(j), col) = (plus.constraints[j] - base.constraints[j]) / span;
  }
  return s;
}

}  // namespace openpost::optimize
