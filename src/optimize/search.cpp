#include "openpost/optimize/search.hpp"

#include <fmt/format.h>

#include <optional>

#include "openpost/optimize/penalty.hpp"
#include "openpost/optimize/pga.hpp"
#include "openpost/optimize/slsqp.hpp"
#include "openpost/optimize/weighted_problem.hpp"

namespace openpost::optimize {

std::optional<SearchMethod> search_method(std::string_view srchm) {
  if (srchm == "PGA") return SearchMethod::pga;
  if (srchm == "TARGET") return SearchMethod::target;
  if (srchm == "STEEPEST") return SearchMethod::steepest_descent;
  if (srchm == "CONJGRAD") return SearchMethod::conjugate_gradient;
  if (srchm == "DAVIDON") return SearchMethod::davidon;
  if (srchm == "SLSQP") return SearchMethod::slsqp;
  return std::nullopt;
}

std::string_view method_description(SearchMethod method) {
  switch (method) {
    case SearchMethod::pga: return "accelerated projected gradient (PGA)";
    case SearchMethod::target: return "targeting only (TARGET)";
    case SearchMethod::steepest_descent: return "penalty function, steepest descent (STEEPEST)";
    case SearchMethod::conjugate_gradient: return "penalty function, conjugate gradients (CONJGRAD)";
    case SearchMethod::davidon: return "penalty function, Davidon's method (DAVIDON)";
    case SearchMethod::slsqp: return "NLopt SLSQP";
  }
  return "";
}

namespace {

SearchResult solve_by(SearchMethod method, const Model& model, const ProblemSpec& spec, const SearchSettings& settings) {
  switch (method) {
    case SearchMethod::pga: return solve_pga(model, spec, settings);
    case SearchMethod::target: return solve_targeting(model, spec, settings);
    case SearchMethod::steepest_descent: return solve_penalty(model, spec, settings, PenaltyDirection::steepest_descent);
    case SearchMethod::conjugate_gradient:
      return solve_penalty(model, spec, settings, PenaltyDirection::conjugate_gradient);
    case SearchMethod::davidon: return solve_penalty(model, spec, settings, PenaltyDirection::davidon);
    case SearchMethod::slsqp: return solve_slsqp(model, spec, settings);
  }
  return {};
}

}  // namespace

SearchResult solve(SearchMethod method, const Model& model, const ProblemSpec& spec, const SearchSettings& settings) {
  // The last iterate reported, for a search that is interrupted.
  std::optional<IterationReport> last;
  SearchSettings observed = settings;
  observed.on_iteration = [&](const IterationReport& r) {
    last = r;
    if (settings.on_iteration) settings.on_iteration(r);
  };
  try {
    return solve_by(method, model, spec, observed);
  } catch (const SearchInterrupted&) {
    SearchResult result;
    result.interrupted = true;
    result.reason = last ? fmt::format("interrupted after iteration {}", last->iteration) : "interrupted before the first iteration";
    if (last) {
      result.u = last->u;
      result.iterations = last->iteration;
      result.evaluations = last->evaluations;
      result.weighted_cost = last->weighted_cost;
      result.constraint_error = last->constraint_error;
    } else {
      for (const IndependentVariable& v : spec.variables) result.u.push_back(v.start);
    }
    result.final_values.failure = "the search was interrupted";
    return result;
  }
}

}  // namespace openpost::optimize
