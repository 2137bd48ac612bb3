#pragma once
// iterations.csv (DECK.md section 5): after a search, one row per iteration.

#include <span>
#include <string>

namespace openpost::output {

struct IterationRecord {
  int iteration = 0;
  double cost = 0.0;              // the scaled cost the method minimizes
  double constraint_error = 0.0;  // norm of the weighted constraint errors
  double step = 0.0;              // length of the step taken in the scaled independent variables
  int trajectories = 0;           // trajectories flown in this iteration
};

// The CSV text: ITERATION,COST,CONSTRAINT_ERROR,STEP,TRAJECTORIES and one row per record.
[[nodiscard]] std::string iterations_csv(std::span<const IterationRecord> iterations);

}  // namespace openpost::output
