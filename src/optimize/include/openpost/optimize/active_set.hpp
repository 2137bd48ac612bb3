#pragma once
// Which constraints and bounds shape a step of the projected gradient search (manual Section
// VIII), on the weighted problem (scaling.hpp):
//   active constraints (VIII-12): every equality; an inequality that is violated or within one
//     tolerance of its bound (g_j <= 1). The manual's c_j <= 0 is taken with the tolerance band,
//     so an inequality that a correction has brought to its bound stays active despite the
//     round-off and nonlinearity that leave it just inside;
//   the step limit (VIII-57 to VIII-59): along a direction s, the linear distance at which the
//     first inactive inequality reaches its bound, g_k + gamma (J s)_k = 0, or the first free
//     variable its bound (UMIN, UMAX), so that no step makes the active set grow;
//   variables held at their bounds: those at a bound that the direction would cross.

#include <cstddef>
#include <span>
#include <vector>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/optimize/scaling.hpp"

namespace openpost::optimize {

[[nodiscard]] std::vector<std::size_t> active_constraints(const Scaling& scaling, std::span<const double> constraints);

// Infinity when nothing limits the step.
[[nodiscard]] double step_limit(const Scaling& scaling, std::span<const double> w, const Eigen::VectorXd& direction,
                                std::span<const double> constraints, const Eigen::MatrixXd& jacobian,
                                std::span<const std::size_t> active);

// The free variables (true in `free`) that sit on a bound the direction points out of.
[[nodiscard]] std::vector<std::size_t> variables_leaving_bounds(const Scaling& scaling, std::span<const double> w,
                                                                const Eigen::VectorXd& direction,
                                                                const std::vector<bool>& free);

}  // namespace openpost::optimize
