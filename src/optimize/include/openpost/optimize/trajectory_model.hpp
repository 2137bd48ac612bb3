#pragma once
// The $SEARCH problem of a deck as a model of the search (problem.hpp, manual Eqs. VIII-4 to
// VIII-8): the independent variables set their events' inputs (input::set_input), the whole
// trajectory is flown (sim::fly), and the cost and the constraints are read at their events, on
// each event's plus side (the values with the models of the phase it starts). A trajectory that
// aborts, fails or misses an event of the problem is a failed evaluation, with the reason. A
// trial point may move an event out of reach: each phase of a search trajectory may take ten
// times the steps of the whole nominal trajectory (at least 10 000), not the 20 million of a
// single run, so such a point fails in about the nominal's time tens of times over, not minutes.

#include <span>

#include "openpost/input/deck.hpp"
#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/problem.hpp"

namespace openpost::optimize {

class TrajectoryModel final : public Model {
 public:
  TrajectoryModel(const input::Deck& deck, input::SearchDefinition definition);

  [[nodiscard]] Evaluation evaluate(std::span<const double> u) const override;
  // The deck with the independent variables at u: the trajectory evaluate() flies.
  [[nodiscard]] input::Deck deck_at(std::span<const double> u) const;
  [[nodiscard]] const input::SearchDefinition& definition() const { return definition_; }

 private:
  const input::Deck& deck_;
  input::SearchDefinition definition_;
  std::size_t max_steps_per_phase_;
};

// The problem of a deck's search: names, starts, perturbations (PERT, or 1e-6 of the start's
// magnitude, at least 1e-6 SI), tolerances (DEPTL, or the variable's default event tolerance),
// cost and WOPT.
[[nodiscard]] ProblemSpec problem_spec(const input::SearchDefinition& definition);

}  // namespace openpost::optimize
