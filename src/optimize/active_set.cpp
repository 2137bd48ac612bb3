#include "openpost/optimize/active_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace openpost::optimize {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// On a bound, to round-off: a step limited by the bound lands there to about eps |w|.
bool on(double w, double bound) {
  return std::isfinite(bound) && std::abs(w - bound) <= 1e-12 * std::max(1.0, std::abs(bound));
}

}  // namespace

std::vector<std::size_t> active_constraints(const Scaling& scaling, std::span<const double> constraints) {
  std::vector<std::size_t> active;
  for (std::size_t j = 0; j < constraints.size(); ++j)
    if (scaling.spec().constraints[j].kind == ConstraintKind::equal || constraints[j] <= 1.0) active.push_back(j);
  return active;
}

double step_limit(const Scaling& scaling, std::span<const double> w, const Eigen::VectorXd& direction,
                  std::span<const double> constraints, const Eigen::MatrixXd& jacobian,
                  std::span<const std::size_t> active) {
  double limit = kInfinity;
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    if (std::ranges::find(active, k) != active.end()) continue;
    const double rate = jacobian.row(static_cast<Eigen::Index>(k)).dot(direction);  // r_k, Eq. VIII-57
    if (rate < 0.0) limit = std::min(limit, std::max(-constraints[k] / rate, 0.0));  // Eqs. VIII-58, VIII-59
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double s = direction(static_cast<Eigen::Index>(i));
    if (s < 0.0) limit = std::min(limit, (scaling.scaled_lower(i) - w[i]) / s);
    if (s > 0.0) limit = std::min(limit, (scaling.scaled_upper(i) - w[i]) / s);
  }
  return std::max(limit, 0.0);
}

std::vector<std::size_t> variables_leaving_bounds(const Scaling& scaling, std::span<const double> w,
                                                  const Eigen::VectorXd& direction, const std::vector<bool>& free) {
  std::vector<std::size_t> leaving;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double s = direction(static_cast<Eigen::Index>(i));
    if (free[i] && ((s < 0.0 && on(w[i], scaling.scaled_lower(i))) || (s > 0.0 && on(w[i], scaling.scaled_upper(i)))))
      leaving.push_back(i);
  }
  return leaving;
}

}  // namespace openpost::optimize
