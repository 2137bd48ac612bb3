#pragma once
// The dispersed inputs of each sample (docs/montecarlo.md). Sample i is a pure function of (SEED,
// i): its own generator, std::mt19937_64 seeded by std::seed_seq{SEED, i's low 32 bits, i's high
// 32 bits}, draws its values in the order of the dispersions (libstdc++'s normal and uniform
// distributions), so a sample is the same on any thread, any MPI rank, in any order, and when a
// run is resumed.
//
// GRID dispersions make a sweep: sample i is at grid point i / NSAMP (the first grid varying
// fastest) and draws the random dispersions as any other sample. NORMAL and TNORMAL dispersions
// are correlated by DISCOR: z = L n, L L' = DISCOR, n independent standard normals; a TNORMAL
// outside its DISMIN..DISMAX draws the whole normal vector again.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "openpost/core/linear_algebra.hpp"
#include "openpost/input/monte_definition.hpp"

namespace openpost::montecarlo {

// A sample's values of the dispersed inputs (SI, in the order of the dispersions), or why it has
// none (its truncation bounds hold too little probability).
struct SampleInputs {
  std::vector<double> values_si;
  std::optional<std::string> failure;
};

class Sampler {
 public:
  explicit Sampler(const input::MonteDefinition& definition);
  [[nodiscard]] SampleInputs draw(std::size_t sample) const;

 private:
  const input::MonteDefinition& definition_;
  std::vector<std::size_t> normal_;  // the dispersions DISCOR correlates (NORMAL, TNORMAL)
  Eigen::MatrixXd cholesky_;         // L of DISCOR restricted to them
};

}  // namespace openpost::montecarlo
