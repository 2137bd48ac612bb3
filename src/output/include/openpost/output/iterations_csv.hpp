#pragma once
// iterations.csv (DECK.md section 5): after a search, one row per iteration.

#include <span>
#include <string>
#include <vector>

namespace openpost::output {

struct IterationRecord {
  int iteration = 0;
  double cost = 0.0;              // the scaled cost the method minimizes
  double constraint_error = 0.0;  // norm of the weighted constraint errors
  int active_constraints = 0;     // PGA and TARGET: active at the iteration's start
  double step = 0.0;              // length of the step taken in the scaled independent variables
  double optimization_step = 0.0;  // of which the optimization step's length (PGA, penalty methods)
  double correction_step = 0.0;    // and the constraint correction's (PGA, TARGET)
  int trajectories = 0;           // trajectories flown so far
  std::vector<double> independents;  // the independent variables, in the deck's units
};

// The CSV text: ITERATION,COST,CONSTRAINT_ERROR,ACTIVE,STEP,OPTIMIZATION_STEP,CORRECTION_STEP,
// TRAJECTORIES, then one column per independent variable headed by `independent_headers`
// (e.g. 'DELV@2[m/s]'), and one row per record.
[[nodiscard]] std::string iterations_csv(std::span<const IterationRecord> iterations,
                                         std::span<const std::string> independent_headers);

}  // namespace openpost::output
