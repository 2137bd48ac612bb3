#include "openpost/output/iterations_csv.hpp"

#include <fmt/format.h>

namespace openpost::output {

IterationsCsv::IterationsCsv(const std::filesystem::path& path, std::span<const std::string> independent_headers)
    : file_(path) {
  std::string header = "ITERATION,COST,CONSTRAINT_ERROR,ACTIVE,STEP,OPTIMIZATION_STEP,CORRECTION_STEP,TRAJECTORIES";
  for (const std::string& h : independent_headers) header += "," + h;
  file_.write(header + "\n");
  file_.flush();
}

void IterationsCsv::add(const IterationRecord& r) {
  std::string line = fmt::format("{},{},{},{},{},{},{},{}", r.iteration, r.cost, r.constraint_error,
                                 r.active_constraints, r.step, r.optimization_step, r.correction_step, r.trajectories);
  for (double u : r.independents) line += fmt::format(",{}", u);
  file_.write(line + "\n");
  file_.flush();
}

}  // namespace openpost::output
