#include "openpost/optimize/weighted_problem.hpp"

#include <fmt/format.h>

namespace openpost::optimize {

WeightedProblem::WeightedProblem(const Model& model, const ProblemSpec& spec) : model_(model), scaling_(spec) {}

std::vector<double> WeightedProblem::start() const {
  std::vector<double> u;
  for (const IndependentVariable& v : scaling_.spec().variables) u.push_back(v.start);
  return scaling_.scaled_variables(u);
}

WeightedPoint WeightedProblem::evaluate(std::span<const double> w) const {
  WeightedPoint p;
  p.w.assign(w.begin(), w.end());
  ++evaluations_;
  p.raw = model_.evaluate(scaling_.physical_variables(w));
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

Sensitivities WeightedProblem::sensitivities(const WeightedPoint& at, DifferenceScheme scheme) const {
  const std::size_t n = variable_count(), m = constraint_count();
  Sensitivities s;
  s.cost_gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  s.jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double h = scaling_.scaled_perturbation(i);
    std::vector<double> w = at.w;
    w[i] = at.w[i] + h;
    const WeightedPoint plus = evaluate(w);
    WeightedPoint minus;
    if (scheme == DifferenceScheme::central) {
      w[i] = at.w[i] - h;
      minus = evaluate(w);
    }
    const WeightedPoint& base = scheme == DifferenceScheme::central ? minus : at;
    for (const WeightedPoint* p : {&plus, &base})
      if (p->raw.failure) {
        s.failure = fmt::format("perturbing {}: {}", scaling_.spec().variables[i].name, *p->raw.failure);
        return s;
      }
    const double span = scheme == DifferenceScheme::central ? 2.0 * h : h;
    const auto col = static_cast<Eigen::Index>(i);
    s.cost_gradient(col) = (plus.cost - base.cost) / span;
    for (std::size_t j = 0; j < m; ++j)
      s.jacobian(static_cast<Eigen::Index>(j), col) = (plus.constraints[j] - base.constraints[j]) / span;
  }
  return s;
}

}  // namespace openpost::optimize
