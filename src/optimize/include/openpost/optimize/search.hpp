#pragma once
// The search methods by their SRCHM names (DECK.md section 4): POST's own (PGA, TARGET and the
// penalty methods) and NLopt's SLSQP, all on the same problem (problem.hpp) and settings.

#include <optional>
#include <string_view>

#include "openpost/optimize/problem.hpp"
#include "openpost/optimize/search_result.hpp"
#include "openpost/optimize/search_settings.hpp"

namespace openpost::optimize {

enum class SearchMethod { pga, target, steepest_descent, conjugate_gradient, davidon, slsqp };

// 'PGA', 'TARGET', 'STEEPEST', 'CONJGRAD', 'DAVIDON', 'SLSQP'; nothing for another name.
[[nodiscard]] std::optional<SearchMethod> search_method(std::string_view srchm);
[[nodiscard]] std::string_view method_description(SearchMethod method);

[[nodiscard]] SearchResult solve(SearchMethod method, const Model& model, const ProblemSpec& spec,
                                 const SearchSettings& settings);

}  // namespace openpost::optimize
