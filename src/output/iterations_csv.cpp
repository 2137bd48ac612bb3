#include "openpost/output/iterations_csv.hpp"

#include <fmt/format.h>

namespace openpost::output {

std::string iterations_csv(std::span<const IterationRecord> iterations) {
  std::string out = "ITERATION,COST,CONSTRAINT_ERROR,STEP,TRAJECTORIES\n";
  for (const IterationRecord& r : iterations)
    out += fmt::format("{},{},{},{},{}\n", r.iteration, r.cost, r.constraint_error, r.step, r.trajectories);
  return out;
}

}  // namespace openpost::output
