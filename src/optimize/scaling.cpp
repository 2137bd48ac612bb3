#include "openpost/optimize/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace openpost::optimize {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Scaling::Scaling(const ProblemSpec& spec) : spec_(spec) {
  for (const IndependentVariable& v : spec_.variables) {
    if (v.scale)
      variable_weights_.push_back(1.0 / *v.scale);
    else
      variable_weights_.push_back(v.start != 0.0 ? 1.0 / std::abs(v.start) : 1.0);  // Eq. VIII-34
  }
}

std::vector<double> Scaling::scaled_variables(std::span<const double> u) const {
  std::vector<double> w(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) w[i] = variable_weights_[i] * u[i];  // Eq. VIII-30
  return w;
}

std::vector<double> Scaling::physical_variables(std::span<const double> w) const {
  std::vector<double> u(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) u[i] = w[i] / variable_weights_[i];
  return u;
}

double Scaling::scaled_perturbation(std::size_t i) const {
  return spec_.variables[i].perturbation * variable_weights_[i];
}

double Scaling::scaled_lower(std::size_t i) const {
  const auto& lower = spec_.variables[i].lower;
  return lower ? *lower * variable_weights_[i] : -kInf;
}

double Scaling::scaled_upper(std::size_t i) const {
  const auto& upper = spec_.variables[i].upper;
  return upper ? *upper * variable_weights_[i] : kInf;
}

double Scaling::cost_weight() const {
  if (!spec_.cost) return 0.0;
  return (spec_.sense == Sense::maximize ? -1.0 : 1.0) * spec_.cost_scale;  // Eq. VIII-31
}

double Scaling::constraint_weight(std::size_t j) const {
  const Constraint& c = spec_.constraints[j];
  return (c.kind == ConstraintKind::at_most ? -1.0 : 1.0) / c.tolerance;  // Eqs. VIII-2, VIII-32, VIII-35
}

double Scaling::scaled_cost(double cost) const { return cost_weight() * cost; }

double Scaling::scaled_constraint(std::size_t j, double value) const {
  const Constraint& c = spec_.constraints[j];
  const double sign = c.kind == ConstraintKind::at_most ? -1.0 : 1.0;
  return sign * (value - c.target) / c.tolerance;  // as constraint_weight(j), rounded once
}

bool Scaling::met(std::size_t j, double scaled) const {
  return spec_.constraints[j].kind == ConstraintKind::equal ? std::abs(scaled) <= 1.0 : scaled >= -1.0;
}

double Scaling::violation(std::size_t j, double scaled) const {
  return spec_.constraints[j].kind == ConstraintKind::equal ? scaled : std::min(scaled, 0.0);
}

double Scaling::constraint_error(std::span<const double> scaled) const {
  double sum = 0.0;
  for (std::size_t j = 0; j < scaled.size(); ++j) {
    const double v = violation(j, scaled[j]);
    sum += v * v;
  }
  return std::sqrt(sum);
}

}  // namespace openpost::optimize
