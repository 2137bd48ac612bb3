#pragma once
// NLopt's SLSQP (sequential least-squares quadratic programming, D. Kraft 1988) on the weighted
// problem (scaling.hpp): SRCHM = 'SLSQP', the modern backend beside POST's own methods, for
// comparing against them. Its gradients are the weighted problem's sensitivities, computed once
// per NLopt evaluation and shared by the cost and the constraints.

#include <cstddef>

#include "openpost/optimize/problem.hpp"
#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/weighted_problem.hpp"

namespace openpost::optimize {

struct SlsqpSettings {
  // MAXITR: NLopt evaluations (each with its gradient, line-search trials included).
  std::size_t max_iterations = 20;
  DifferenceScheme differences = DifferenceScheme::forward;
  double cost_tolerance = 1e-10;      // relative change of P that ends the search
  double variable_tolerance = 1e-10;  // relative change of w that ends a targeting-only search
  IterationObserver on_iteration;  // called at each point SLSQP evaluates (line-search trials too)
};

[[nodiscard]] SearchResult solve_slsqp(const Model& model, const ProblemSpec& spec, const SlsqpSettings& settings);

}  // namespace openpost::optimize
