#include "openpost/optimize/active_geometry.hpp"

#include <algorithm>

namespace openpost::optimize {

ActiveGeometry::ActiveGeometry(const Eigen::MatrixXd& jacobian, std::span<const std::size_t> active,
                               const std::vector<bool>& free)
    : free_(free) {
  const Eigen::Index n = jacobian.cols();
  const auto na = static_cast<Eigen::Index>(active.size());
  sensitivity_ = Eigen::MatrixXd::Zero(na, n);
  for (Eigen::Index k = 0; k < na; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      if (free_[static_cast<std::size_t>(i)])
        sensitivity_(k, i) = jacobian(static_cast<Eigen::Index>(active[static_cast<std::size_t>(k)]), i);
  if (na == 0) {
    pseudo_inverse_ = Eigen::MatrixXd::Zero(n, 0);
    return;
  }
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(sensitivity_);
  pseudo_inverse_ = cod.pseudoInverse();
  rank_ = cod.rank();
}

Eigen::VectorXd ActiveGeometry::correction(const Eigen::VectorXd& active_errors) const {
  return -(pseudo_inverse_ * active_errors);  // Eqs. VIII-38, VIII-40, VIII-43
}

Eigen::VectorXd ActiveGeometry::projected(const Eigen::VectorXd& v) const {
  Eigen::VectorXd free_part = v;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!free_[static_cast<std::size_t>(i)]) free_part(i) = 0.0;
  return free_part - pseudo_inverse_ * (sensitivity_ * free_part);  // Eqs. VIII-27 to VIII-29
}

Eigen::VectorXd ActiveGeometry::multipliers(const Eigen::VectorXd& cost_gradient) const {
  return pseudo_inverse_.transpose() * cost_gradient;  // (SS')^-1 S grad P, Eq. VIII-13
}

CorrectionCase ActiveGeometry::correction_case() const {
  const auto free_count = static_cast<Eigen::Index>(std::ranges::count(free_, true));
  if (sensitivity_.rows() < free_count) return CorrectionCase::minimum_norm;
  if (sensitivity_.rows() == free_count) return CorrectionCase::newton_raphson;
  return CorrectionCase::least_squares;
}

std::size_t ActiveGeometry::freedom() const {
  const auto free_count = static_cast<Eigen::Index>(std::ranges::count(free_, true));
  return static_cast<std::size_t>(std::max<Eigen::Index>(free_count - rank_, 0));
}

}  // namespace openpost::optimize
