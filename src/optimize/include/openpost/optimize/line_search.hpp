#pragma once
// POST's one-dimensional minimization (Eqs. VIII-60 to VIII-68): the step gamma along a search
// direction that minimizes a function f(gamma) of which the value and slope at 0 are known, by
// the manual's sequence of polynomial fits, each minimized in closed form and checked by one
// evaluation of f:
//   p1  quadratic through f(0), f'(0), f(gamma0)                 (VIII-61, VIII-62)
//   p2  cubic through f(0), f'(0) and the two samples            (VIII-63, VIII-64)
//   p3  quadratic through the three samples around the lowest    (VIII-65, VIII-66)
//   p4  cubic through those and p3's minimum                      (VIII-67, VIII-68)
// The sequence stops when a fit's minimizer agrees with the previous one, or the fit's value
// there agrees with f; otherwise the lowest sample is taken. Steps are kept in (0, max_step]
// (the active-set limit, VIII-59). An evaluation that fails (a trajectory that aborts) is not
// fatal: the trial step is cut back towards the best point so far. The result is always the
// lowest sample, so f(step) <= f(0).

#include <cstddef>
#include <functional>
#include <optional>

namespace openpost::optimize {

// f at a step, or nothing when it cannot be evaluated there.
using LineFunction = std::function<std::optional<double>(double step)>;

struct LineSearchSettings {
  double step_agreement = 0.05;  // relative: two minimizers this close are the same
  double fit_agreement = 0.05;   // a fit within this fraction of the decrease f(0) - f is good
  std::size_t max_cuts = 8;      // failed or non-decreasing trials cut by 4 at most this often
};

struct LineSearchResult {
  double step = 0.0;   // 0 when no sampled step lowered f
  double value = 0.0;  // f(step)
  std::size_t evaluations = 0;
  std::size_t failures = 0;  // evaluations that failed
};

[[nodiscard]] LineSearchResult minimize_along_line(const LineFunction& f, double value_at_0, double slope_at_0,
                                                   double first_step, double max_step,
                                                   const LineSearchSettings& settings = {});

}  // namespace openpost::optimize
