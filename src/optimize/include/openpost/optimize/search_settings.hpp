#pragma once
// How a search method runs ($SEARCH inputs, DECK.md section 4 and docs/optimize.md): shared by
// every SRCHM; each field says which methods read it.

#include <cstddef>
#include <optional>
#include <stop_token>

#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/weighted_problem.hpp"

namespace openpost::optimize {

struct SearchSettings {
  // MAXITR: iterations, for every method (SLSQP: the points NLopt's line searches accept).
  std::size_t max_iterations = 20;
  // MAXEVL: the trial points SLSQP may evaluate (its line searches' trials, the start and the
  // perturbed points not counted); none: MAXITR alone bounds it.
  std::optional<std::size_t> max_evaluations;
  DifferenceScheme differences = DifferenceScheme::forward;  // DIFFS
  // The stopping tolerances of Eq. VIII-75 (COSTTL, INDVTL): the search has converged when every
  // constraint is met and, across an iteration, the weighted cost changed by less than
  // cost_tolerance and the scaled variables moved by less than variable_tolerance. SLSQP uses them
  // as NLopt's absolute tolerances on the same quantities.
  double cost_tolerance = 1e-6;
  double variable_tolerance = 1e-5;
  // OPTSTP: the length, in scaled variables, of the first trial of an optimization step along a
  // direction without second-order information (PGA's first and every reset direction; steepest
  // descent and conjugate gradients every time). Under percentage scaling 0.1 is a 10 % change.
  double optimization_step = 0.1;
  // PENWT: the first weight W of the penalty function P2 = P + W e'e (Eq. VIII-50), e in
  // tolerances; the penalty methods lower it at an infeasible start and raise it until P2's
  // minimum meets the constraints (penalty.hpp).
  double penalty_weight = 1.0;
  // The threads the perturbed trajectories of a sensitivity run on (openpost run --threads);
  // 0: one per core. The result does not depend on it.
  std::size_t threads = 0;
  IterationObserver on_iteration;
  // Every failed evaluation (FailedEvaluation): a trial point the step was cut from, a perturbed
  // point differenced the other way, or the start.
  FailureObserver on_failure;
  // A request to stop (the command line's SIGINT and SIGTERM): the search ends before its next
  // evaluation is used, with SearchResult::interrupted and its last iterate.
  std::stop_token stop;
};

}  // namespace openpost::optimize
