#pragma once
// Decomposition by partitioning into full-rank subproblems (manual Appendix A). The mission is
// split into segments k = 1..s, each with its own equality constraints and as many of the
// independent variables, its subproblem controls y^k; the other variables (the master-problem
// controls z), and the targets of chosen segment constraints (r), are the variables of a master
// problem with the cost and the remaining constraints C (Eq. A-2). Each master point is completed
// by solving the segments' subproblems in order by Newton-Raphson (Eq. A-4), each from its last
// solution, its Jacobian kept while a step leaves at most the fraction p of the error norm before
// it. Any search method then works the master problem (PGA in the manual) with the constrained
// derivatives of Eqs.: the partial derivatives of everything with respect to every
// control, by differences of untargeted trajectories at the master point, then
//   dy/dz = -A^-1 B   (Eq. A-7),   dy/dr = A^-1 E   (Eqs. ),
//   dF/dz = F_z + F_y dy/dz, dF/dr = F_y dy/dr, and so for C  (Eqs. ),
// with A = dg/dy (block lower triangular when segments are numbered in flight order: one LU of A
// is the manual's block recursion), B = dg/dz and E the columns of the identity that pick the
// constraints whose targets vary.

#include <cstddef>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "openpost/optimize/problem.hpp"
#include "openpost/optimize/weighted_problem.hpp"

namespace openpost::optimize {

struct Partition {
  // Per variable of the full problem: 0 a master-problem control z; k >= 1 a control of segment k.
  std::vector<std::size_t> variable_segment;
  // Per constraint: 0 a master-problem constraint; k >= 1 a constraint of segment k (equalities).
  std::vector<std::size_t> constraint_segment;
  // Per constraint of a segment: its target is a master-problem variable r (p_k of them in A-3).
  std::vector<bool> target_varies;
  double jacobian_reuse = 0.5;             // p, in (0, 1]
  std::size_t max_newton_iterations = 20;  // per subproblem and master point
};

class DecomposedModel final : public Model {
 public:
  // Throws std::invalid_argument, saying why, when the partition does not fit the problem (every
  // segment as many controls as constraints, equalities only, at least one master variable).
  DecomposedModel(const Model& full, const ProblemSpec& full_spec, Partition partition, std::size_t threads = 1);

  // The master problem: the variables z (in the full problem's order), then r (in the
  // constraints' order); the cost; the master-problem constraints.
  [[nodiscard]] const ProblemSpec& master_spec() const { return master_spec_; }
  // For each master variable, the full problem's variable (z) or constraint (r) it comes from.
  [[nodiscard]] bool is_target(std::size_t master_variable) const { return master_variable >= z_.size(); }
  [[nodiscard]] std::size_t source(std::size_t master_variable) const;

  [[nodiscard]] Evaluation evaluate(std::span<const double> master) const override;
  [[nodiscard]] std::optional<ModelDerivatives> derivatives(std::span<const double> master, const Evaluation& at,
                                                           DifferenceScheme scheme, std::size_t threads) const override;

  // Whether an evaluation of the master problem has its subproblems solved, and then the full
  // problem's variables and evaluation behind it.
  [[nodiscard]] static bool solved(const Evaluation& at);
  [[nodiscard]] std::vector<double> full_variables(const Evaluation& at) const;
  [[nodiscard]] const Evaluation& full_evaluation(const Evaluation& at) const;
  // The full problem's variables of the last solved master point (at first, the start).
  [[nodiscard]] std::vector<double> last_full_variables() const;

 private:
  struct Segment {
    std::size_t number = 0;
    std::vector<std::size_t> controls;     // full variables
    std::vector<std::size_t> constraints;  // full constraints
  };
  // The weighted targets of the full constraints at a master point: 0 for a fixed target,
  // (r - DEPVAL) / tolerance for one that varies.
  [[nodiscard]] std::vector<double> weighted_targets(std::span<const double> master) const;
  // A segment's constraint errors g - t at a point, in tolerances: solved when all are within 1.
  [[nodiscard]] static Eigen::VectorXd segment_error(const Segment& segment, std::span<const double> targets,
                                                     const WeightedPoint& point);
  // Solves one subproblem from `point` (replaced by the solution); the failure, if any.
  [[nodiscard]] std::optional<std::string> solve_segment(const Segment& segment, std::span<const double> targets,
                                                         WeightedPoint& point) const;

  WeightedProblem full_;
  Partition partition_;
  std::size_t threads_;
  std::vector<std::size_t> z_, r_, master_constraints_;
  std::vector<Segment> segments_;
  ProblemSpec master_spec_;

  // The last subproblem solution (the next master point's start) and each segment's Jacobian.
  mutable std::mutex state_mutex_;
  mutable std::vector<double> last_solution_w_;
  mutable std::vector<std::optional<Eigen::MatrixXd>> jacobians_;
};

}  // namespace openpost::optimize
