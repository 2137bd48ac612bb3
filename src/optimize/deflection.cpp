#include "openpost/optimize/deflection.hpp"

#include <cmath>

namespace openpost::optimize {

bool Deflection::update(const Eigen::VectorXd& dw, const Eigen::VectorXd& dy) {
  const double curvature = dw.dot(dy);
  const Eigen::VectorXd h_dy = h_ * dy;
  const double dy_h_dy = dy.dot(h_dy);
  // Skipped where the step shows no positive curvature (to round-off) or the gradient did not change.
  if (!(curvature > 1e-14 * dw.norm() * dy.norm()) || !(dy_h_dy > 0.0)) return false;
  h_ += dw * dw.transpose() / curvature - h_dy * h_dy.transpose() / dy_h_dy;  // Eq. VIII-48
  ++updates_;
  return true;
}

}  // namespace openpost::optimize
