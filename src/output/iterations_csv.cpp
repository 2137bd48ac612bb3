#include "openpost/output/iterations_csv.hpp"

#include <fmt/format.h>

namespace openpost::output {

std::string iterations_csv(std::span<const IterationRecord> iterations, std::span<const std::string> independent_headers) {
  std::string out = "ITERATION,COST,CONSTRAINT_ERROR,ACTIVE,STEP,OPTIMIZATION_STEP,CORRECTION_STEP,TRAJECTORIES";
  for (const std::string& h : independent_headers) out += "," + h;
  out += "\n";
  for (const IterationRecord& r : iterations) {
    out += fmt::format("{},{},{},{},{},{},{},{}", r.iteration, r.cost, r.constraint_error, r.active_constraints, r.step,
                       r.optimization_step, r.correction_step, r.trajectories);
    for (double u : r.independents) out += fmt::format(",{}", u);
    out += "\n";
  }
  return out;
}

}  // namespace openpost::output
