#pragma once
// Davidon's deflection matrix (Davidon 1959; Fletcher and Powell 1963; manual Eqs. VIII-47 and
// VIII-48), shared by the accelerated projected gradient and the Davidon penalty method:
//   H_1 = I,   H_n = H_(n-1) + A_n + B_n,
//   A_n = dw dw' / (dw' dy),   B_n = -H_(n-1) dy dy' H_(n-1) / (dy' H_(n-1) dy),
// dw the change of the variables and dy that of the (projected) gradient between two
// optimization steps. H approximates the inverse Hessian, so -H grad is a quasi-Newton direction
// whose natural step is 1. An update that would lose positive definiteness (dw' dy <= 0: the
// gradient did not grow along the step) is skipped.

#include "openpost/core/linear_algebra.hpp"

namespace openpost::optimize {

class Deflection {
 public:
  explicit Deflection(Eigen::Index n) : h_(Eigen::MatrixXd::Identity(n, n)) {}

  void reset() {
    h_.setIdentity();
    updates_ = 0;
  }
  // Whether the update was made.
  bool update(const Eigen::VectorXd& dw, const Eigen::VectorXd& dy);
  [[nodiscard]] Eigen::VectorXd apply(const Eigen::VectorXd& v) const { return h_ * v; }
  // Whether H holds curvature information (at least one update since the last reset).
  [[nodiscard]] bool informed() const { return updates_ > 0; }

 private:
  Eigen::MatrixXd h_;
  int updates_ = 0;
};

}  // namespace openpost::optimize
