#pragma once
// iterations.csv (DECK.md section 5): after a search, one row per iteration, written as the
// search goes (a killed search leaves its rows in the run's staging folder, output_folder.hpp).

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "openpost/output/atomic_file.hpp"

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

// The columns ITERATION,COST,CONSTRAINT_ERROR,ACTIVE,STEP,OPTIMIZATION_STEP,CORRECTION_STEP,
// TRAJECTORIES, then one per independent variable headed by `independent_headers` (e.g.
// 'DELV@2[m/s]'); one row per add(), handed to the system at once. The file appears at `path`
// only when commit() succeeds.
class IterationsCsv {
 public:
  IterationsCsv(const std::filesystem::path& path, std::span<const std::string> independent_headers);
  void add(const IterationRecord& iteration);
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
};

}  // namespace openpost::output
