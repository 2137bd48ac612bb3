#pragma once
// POST's penalty-function methods (SRCHM = 'STEEPEST', 'CONJGRAD', 'DAVIDON'; manual Eq. VIII-50
// and the directions after it): unconstrained minimizations of
//   P2 = P + W e'e,
// P the weighted cost, e the violations in tolerances (an equality's g_j; an inequality's g_j
// where negative) and W the penalty weight, by
//   steepest descent         s = -grad P2,
//   conjugate gradients      s_n = -grad P2_n + (|grad P2_n|^2 / |grad P2_(n-1)|^2) s_(n-1)
//                            (Fletcher-Reeves; restarted every n iterations and when s is not downhill),
//   Davidon's method         s_n = -H_n grad P2_n (deflection.hpp),
// each step minimizing P2 along s by line_search.hpp's bracketing search, its trial points
// projected onto the bounds (ray.hpp); a variable on a bound that -grad P2 would cross is held
// there. P2's minimum meets the constraints only approximately: an equality ends about
// |dP/dg| / 2W tolerances from its target. So W is continued: it starts at PENWT (lower where the
// start violates the constraints, at W e'e = |P|), each minimization runs until P2 is
// stationary (the decrease a Newton step with the penalty's Gauss-Newton curvature predicts is
// below COSTTL), and W grows tenfold until P2's minimum meets every constraint; the search has
// then converged (docs/optimize.md, section 6).

#include "openpost/optimize/problem.hpp"
#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/search_settings.hpp"

namespace openpost::optimize {

enum class PenaltyDirection { steepest_descent, conjugate_gradient, davidon };

[[nodiscard]] SearchResult solve_penalty(const Model& model, const ProblemSpec& spec, const SearchSettings& settings,
                                         PenaltyDirection direction);

}  // namespace openpost::optimize
