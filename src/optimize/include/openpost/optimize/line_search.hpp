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

// The penalty methods' line search: a minimum of f bracketed, then refined. From the first trial,
// a step lower than f(0) is sought by cutting (to the minimizer of the quadratic through f(0),
// f'(0) and the trial, kept between a tenth and a half of it; a failed trial by 4); while f still
// falls the step grows by 4 (to max_step at most); three steps a < b < c with f(b) below both
// ends are then narrowed by Brent's safeguarded parabolic steps, or golden sections where a
// parabola does not help, until c - a is within `tolerance` of b. A trial that fails is an
// upper end of the bracket (f = infinity). The result is the lowest sample, so f(step) <= f(0).
// Unlike minimize_along_line, whose fits stop where they agree, this one does not end short of
// a minimum it has not bracketed: the steps of a function with a steep wall (P2 across a
// constraint's bound) do not shrink by a constant factor from one search to the next.
struct BracketingSettings {
  double growth = 4.0;           // a trial lower than the last is followed by one this many times longer
  double least_cut = 0.1;        // a trial not below f(0) is followed by one at least this fraction of it
  double tolerance = 1e-2;       // relative width of the bracket at which its lowest step is taken
  std::size_t max_evaluations = 60;
};

[[nodiscard]] LineSearchResult bracket_minimum_along_line(const LineFunction& f, double value_at_0,
                                                          double slope_at_0, double first_step, double max_step,
                                                          const BracketingSettings& settings = {});

}  // namespace openpost::optimize
