#pragma once
// POST's accelerated projected gradient search (SRCHM = 'PGA', manual Eqs. VIII-9 to VIII-75)
// and its targeting-only form (SRCHM = 'TARGET'), on the weighted problem (scaling.hpp).
//
// Each iteration, from the point w_n with its sensitivities (one perturbed trajectory per
// variable):
//  1. the active set (active_set.hpp, VIII-12), less the active inequalities whose multiplier
//     says the cost falls inside them (VIII-13), and the variables held at their bounds;
//  2. an optimization step along s_o = -P H P grad P (VIII-45 to VIII-49; H Davidon's matrix,
//     deflection.hpp, reset when the active set changes), minimizing the estimated net cost
//     h_o(gamma) = P(w + gamma s_o) - P(w) - mu' e(w + gamma s_o) (VIII-54 to VIII-56) within
//     the step limit (VIII-57 to VIII-59). It is skipped on the first iteration and after a
//     correction that did not reduce the constraint error, unless every constraint is met
//     (Figure VIII-7);
//  3. a constraint correction from there along s_c = -S+ e (VIII-37 to VIII-44) with the
//     Jacobian of w_n (VIII-71), minimizing h_c(gamma) = |e(w + gamma s_c)|^2 (VIII-51 to VIII-53).
// Both one-dimensional minimizations are line_search.hpp's polynomial sequence (VIII-60 to
// VIII-68); a trial trajectory that fails cuts the step. The search has converged (VIII-75) when
// every constraint is met and an iteration that tried to optimize changed P by less than
// COSTTL and w by less than INDVTL. TARGET makes only the corrections and has converged when
// every constraint is met; it ignores the cost.

#include "openpost/optimize/problem.hpp"
#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/search_settings.hpp"

namespace openpost::optimize {

[[nodiscard]] SearchResult solve_pga(const Model& model, const ProblemSpec& spec, const SearchSettings& settings);
[[nodiscard]] SearchResult solve_targeting(const Model& model, const ProblemSpec& spec, const SearchSettings& settings);

}  // namespace openpost::optimize
