#pragma once
// NLopt's SLSQP (sequential least-squares quadratic programming, D. Kraft 1988) on the weighted
// problem (scaling.hpp): SRCHM = 'SLSQP', the modern backend beside POST's own methods, for
// comparing against them. Its gradients are the weighted problem's sensitivities, computed once
// per NLopt evaluation and shared by the cost and the constraints. MAXITR bounds NLopt's
// evaluations (line-search trials included); COSTTL and INDVTL are its absolute tolerances on
// the weighted cost and (targeting only, where the cost is 0) the scaled variables.

#include <cstddef>

#include "openpost/optimize/problem.hpp"
#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/search_settings.hpp"

namespace openpost::optimize {


[[nodiscard]] SearchResult solve_slsqp(const Model& model, const ProblemSpec& spec, const SearchSettings& settings);

}  // namespace openpost::optimize
