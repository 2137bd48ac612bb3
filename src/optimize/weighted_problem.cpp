#include "openpost/optimize/weighted_problem.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cstdint>
#include <exception>
#include <utility>

namespace openpost::optimize {

WeightedProblem::WeightedProblem(const Model& model, const ProblemSpec& spec) : model_(model), scaling_(spec) {}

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
  ++evaluations_;
  work_ += raw.work;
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
  const std::size_t n = variable_count(), m = constraint_count();
  const bool central = scheme == DifferenceScheme::central;
  // Trial k: variable k / sides, plus (k even or forward) or minus (k odd, central).
  const std::size_t sides = central ? 2 : 1;
  std::vector<WeightedPoint> trials(n * sides);
  const auto count = static_cast<std::int64_t>(trials.size());
  const int team = threads > 0 ? static_cast<int>(threads) : omp_get_num_procs();
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (std::int64_t k = 0; k < count; ++k) {
    const auto trial = static_cast<std::size_t>(k);
    const std::size_t i = trial / sides;
    const double h = scaling_.scaled_perturbation(i);
    std::vector<double> w = at.w;
    w[i] = at.w[i] + (trial % sides == 0 ? h : -h);
    try {
      trials[trial] = evaluate_near(w, i, at);
    } catch (const std::exception& e) {  // none may leave the parallel region
      trials[trial].raw.failure = e.what();
    }
  }
  Sensitivities s;
  s.cost_gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  s.jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const WeightedPoint& plus = trials[i * sides];
    const WeightedPoint& base = central ? trials[i * sides + 1] : at;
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
