#pragma once
// POST's penalty-function methods (SRCHM = 'STEEPEST', 'CONJGRAD', 'DAVIDON'; manual Eq. VIII-50
// and the directions after it): an unconstrained minimization of
//   P2 = P + W e'e,
// P the weighted cost, e the violations in tolerances (an equality's g_j; an inequality's g_j
// where negative) and W = PENWT, by
//   steepest descent         s = -grad P2,
//   conjugate gradients      s_n = -grad P2_n + (|grad P2_n|^2 / |grad P2_(n-1)|^2) s_(n-1)
//                            (Fletcher-Reeves; restarted every n iterations and when s is not downhill),
//   Davidon's method         s_n = -H_n grad P2_n (deflection.hpp),
// each step minimizing P2 along s by line_search.hpp, its trial points projected onto the
// bounds (ray.hpp); a variable on a bound that -grad P2 would cross is held there. P2's minimum meets the
// constraints only approximately: an equality ends about |dP/dg| / 2W tolerances from its target,
// so W must be large enough for that to be within 1; a larger W makes P2 harder to minimize. It
// has converged when every constraint is met and an iteration changed P2 by less than COSTTL
// and w by less than INDVTL (VIII-75).

#include "openpost/optimize/problem.hpp"
#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/search_settings.hpp"

namespace openpost::optimize {

enum class PenaltyDirection { steepest_descent, conjugate_gradient, davidon };

[[nodiscard]] SearchResult solve_penalty(const Model& model, const ProblemSpec& spec, const SearchSettings& settings,
                                         PenaltyDirection direction);

}  // namespace openpost::optimize
