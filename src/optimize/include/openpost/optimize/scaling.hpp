#pragma once
// POST's problem scaling (Eqs. VIII-30 to VIII-35): the methods search the weighted problem
//   w   = [W_u] u      percentage scaling, W_u,ii = 1 / |u_i| at the start (VIII-34); 1 where the
//                      start is 0, where the percentage is undefined; or 1 / USCALE(i) where
//                      the deck gives the variable's own scale
//   P   = W_F F        W_F = WOPT (VIII-31), negated for a maximization: always a minimization
//   g_j = [W_e] c_j    W_e,jj = 1 / tolerance_j (VIII-35), c_j measured from its target and signed
//                      as in VIII-2: g_j = 0 for an equality, g_j >= 0 feasible for an inequality
// so a constraint is met when |g_j| <= 1 (equality) or g_j >= -1 (inequality).

#include <cstddef>
#include <span>
#include <vector>

#include "openpost/optimize/problem.hpp"

namespace openpost::optimize {

class Scaling {
 public:
  explicit Scaling(const ProblemSpec& spec);

  [[nodiscard]] std::vector<double> scaled_variables(std::span<const double> u) const;
  [[nodiscard]] std::vector<double> physical_variables(std::span<const double> w) const;
  // The finite-difference step of variable i in scaled units: PERT(i) W_u,ii.
  [[nodiscard]] double scaled_perturbation(std::size_t i) const;
  // The bounds of variable i in scaled units (infinite when none).
  [[nodiscard]] double scaled_lower(std::size_t i) const;
  [[nodiscard]] double scaled_upper(std::size_t i) const;

  // The weights themselves: dw_i/du_i, dP/dF (0 when there is no cost) and dg_j/dc_j.
  [[nodiscard]] double variable_weight(std::size_t i) const { return variable_weights_[i]; }
  [[nodiscard]] double cost_weight() const;
  [[nodiscard]] double constraint_weight(std::size_t j) const;

  [[nodiscard]] double scaled_cost(double cost) const;
  [[nodiscard]] double scaled_constraint(std::size_t j, double value) const;
  [[nodiscard]] bool met(std::size_t j, double scaled) const;
  // Constraint j's violation at its weighted value g: g for an equality, min(g, 0) for an
  // inequality, in tolerances.
  [[nodiscard]] double violation(std::size_t j, double scaled) const;
  // The weighted constraint error: the root sum of squares of the violations (g_j for an
  // equality, min(g_j, 0) for an inequality), in tolerances.
  [[nodiscard]] double constraint_error(std::span<const double> scaled) const;

  [[nodiscard]] const ProblemSpec& spec() const { return spec_; }

 private:
  ProblemSpec spec_;
  std::vector<double> variable_weights_;  // W_u,ii
};

}  // namespace openpost::optimize
