#pragma once
// What a search method returns (SRCHM), in the problem's own units.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "openpost/optimize/problem.hpp"

namespace openpost::optimize {

// One iteration as the search reports it (the POST-style summary, iterations.csv).
struct IterationReport {
  std::size_t iteration = 0;
  double weighted_cost = 0.0;
  double constraint_error = 0.0;  // in tolerances
  double step = 0.0;              // |w - w_previous|, scaled variables
  std::size_t evaluations = 0;    // model evaluations so far
  std::vector<double> u;
};

struct SearchResult {
  bool converged = false;  // every constraint met and the method's own stopping test passed
  std::string reason;      // why the search ended, for the summary
  std::vector<double> u;   // the final independent variables
  Evaluation final_values;  // the model at u
  double weighted_cost = 0.0;     // P at u
  double constraint_error = 0.0;  // in tolerances (Scaling::constraint_error)
  std::size_t iterations = 0;
  std::size_t evaluations = 0;  // model evaluations, perturbed ones included
};

using IterationObserver = std::function<void(const IterationReport&)>;

}  // namespace openpost::optimize
