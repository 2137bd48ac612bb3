#pragma once
// The linear algebra of the active constraints at a point (manual Section VIII): the sensitivity
// matrix S, the rows of the Jacobian of the active constraints (VIII-14), restricted to the free
// variables (a variable held at one of its bounds has its column zeroed), and through its
// pseudo-inverse S+:
//   the constraint correction  -S+ e, which is the minimum-norm correction -S'(SS')^-1 e when
//     fewer constraints are active than variables are free (VIII-38), the Newton-Raphson
//     correction -S^-1 e when as many (VIII-40), the least-squares correction -(S'S)^-1 S'e when
//     more (VIII-43);
//   the projection P = I - S+ S onto the space Q tangent to the active constraints (VIII-26 to
//     VIII-29), zero on the fixed variables;
//   the multipliers (SS')^-1 S grad P = (S+)' grad P of the unconstraining test (VIII-13).
// A complete orthogonal decomposition gives S+, so a rank-deficient S (dependent constraints)
// is handled as the least-squares case.

#include <cstddef>
#include <span>
#include <vector>

#include "openpost/core/linear_algebra.hpp"

namespace openpost::optimize {

enum class CorrectionCase { minimum_norm, newton_raphson, least_squares };

class ActiveGeometry {
 public:
  // `active`: the indices of the active constraints (rows of `jacobian`); `free`: per variable.
  ActiveGeometry(const Eigen::MatrixXd& jacobian, std::span<const std::size_t> active, const std::vector<bool>& free);

  [[nodiscard]] Eigen::VectorXd correction(const Eigen::VectorXd& active_errors) const;
  [[nodiscard]] Eigen::VectorXd projected(const Eigen::VectorXd& v) const;
  [[nodiscard]] Eigen::VectorXd multipliers(const Eigen::VectorXd& cost_gradient) const;
  // S v: the active constraints' first-order change along v.
  [[nodiscard]] Eigen::VectorXd change_along(const Eigen::VectorXd& v) const { return sensitivity_ * v; }

  [[nodiscard]] CorrectionCase correction_case() const;
  // The dimension of Q: the free variables less the rank of S.
  [[nodiscard]] std::size_t freedom() const;

 private:
  Eigen::MatrixXd sensitivity_;     // S, na x n
  Eigen::MatrixXd pseudo_inverse_;  // S+, n x na
  std::vector<bool> free_;
  Eigen::Index rank_ = 0;
};

}  // namespace openpost::optimize
