// POST's penalty-function methods (SRCHM = 'STEEPEST', 'CONJGRAD', 'DAVIDON') minimize
// P2 = P + W e'e (Eq. VIII-50). Their answer is P2's minimum, which meets a constraint only to
// about lambda t / 2W tolerances (lambda its multiplier, t its tolerance): the tests check it
// against P2's minimum in closed form, and on Hock-Schittkowski 71 against P2's minimum found to
// 40 digits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <span>
#include <string>

#include "openpost/optimize/penalty.hpp"
#include "test_problems.hpp"

namespace openpost::optimize {
namespace {

// min x1^2 + x2^2 subject to x1 + x2 = 1 within t. With g = (x1 + x2 - 1) / t, P2 = x1^2 + x2^2
// + W g^2 is least where 2 x_i + 2 W g / t = 0: x1 = x2 = W / (t^2 + 2 W).
class ClosestPointOnALine final : public Model {
 public:
  [[nodiscard]] Evaluation evaluate(std::span<const double> x) const override {
    return {.cost = x[0] * x[0] + x[1] * x[1], .constraint_values = {x[0] + x[1]}, .failure = {}, .work = 0, .memo = {}, .evaluations = 1};
  }
  static ProblemSpec spec(double tolerance) {
    ProblemSpec s;
    s.variables = {{.name = "x1", .start = 0.3, .perturbation = 1e-7, .scale = {}, .lower = {}, .upper = {}},
                   {.name = "x2", .start = -0.2, .perturbation = 1e-7, .scale = {}, .lower = {}, .upper = {}}};
    s.constraints = {{.name = "sum", .kind = ConstraintKind::equal, .target = 1.0, .tolerance = tolerance}};
    s.cost = "f";
    return s;
  }
};

SearchSettings settings(std::size_t max_iterations, double weight) {
  SearchSettings s;
  s.max_iterations = max_iterations;
  s.cost_tolerance = 1e-12;
  s.variable_tolerance = 1e-8;
  s.penalty_weight = weight;
  return s;
}

std::string direction_name(const testing::TestParamInfo<PenaltyDirection>& info) {
  switch (info.param) {
    case PenaltyDirection::steepest_descent: return "STEEPEST";
    case PenaltyDirection::conjugate_gradient: return "CONJGRAD";
    case PenaltyDirection::davidon: return "DAVIDON";
  }
  return "unknown";
}

class PenaltyMethod : public testing::TestWithParam<PenaltyDirection> {};

TEST_P(PenaltyMethod, ReachesThePenaltyFunctionsMinimum) {
  // t = 0.5, W = 1: x_i = 1 / 2.25, g = -0.222 tolerances (met). The Hessian of P2 (eigenvalues
  // 2 and 18) is mild enough for steepest descent; forward differences leave ~1e-7 in x.
  // Scaled variables are x / |x0|, so the answer is compared in x.
  const ClosestPointOnALine model;
  const SearchResult r = solve_penalty(model, ClosestPointOnALine::spec(0.5), settings(200, 1.0), GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.u[0], 1.0 / 2.25, 1e-5);
  EXPECT_NEAR(r.u[1], 1.0 / 2.25, 1e-5);
  std::printf("closest point: %zu iterations, %zu evaluations\n", r.iterations, r.evaluations);
}

TEST_P(PenaltyMethod, AWeakPenaltyLeavesTheConstraintUnmetAndSaysSo) {
  // t = 0.01, W = 1e-6: x_i = 1e-6 / (1e-4 + 2e-6) ~ 0.0098, g ~ -98 tolerances.
  const ClosestPointOnALine model;
  const SearchResult r = solve_penalty(model, ClosestPointOnALine::spec(0.01), settings(200, 1e-6), GetParam());
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.reason.find("raise PENWT"), std::string::npos) << r.reason;
}

INSTANTIATE_TEST_SUITE_P(Directions, PenaltyMethod,
                         testing::Values(PenaltyDirection::steepest_descent, PenaltyDirection::conjugate_gradient,
                                         PenaltyDirection::davidon),
                         direction_name);

class SecondOrderPenaltyMethod : public testing::TestWithParam<PenaltyDirection> {};

TEST_P(SecondOrderPenaltyMethod, Hs71) {
  // Tolerances t = 0.1, W = 1: P2's minimum has x1 on its bound 1 and (x2, x3, x4) =
  // (4.7431557756388570, 3.8211306598525470, 1.3792175019218822), where f = 17.012361905076345,
  // c1 = 24.99724 (-0.028 tolerances) and c2 = 40.00081 (0.008): both met, and the cost 1.7e-3
  // below HS71's constrained optimum 17.014017. (mpmath, 40 digits: the root of grad P2 in
  // (x2, x3, x4), with dP2/dx1 = 1.09 > 0 at the bound.) P2's valley is ill-conditioned (the
  // penalty's curvature is ~(2 |x| / t)^2 ~ 1e4 against the cost's ~1): 1e-6 in the cost, 1e-3
  // in the variables.
  const test::Hs71 model;
  const SearchResult r = solve_penalty(model, test::Hs71::spec(0.1), settings(500, 1.0), GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.final_values.cost, 17.012361905076345, 1e-6);
  const double expected[] = {1.0, 4.7431557756388570, 3.8211306598525470, 1.3792175019218822};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.u[static_cast<std::size_t>(i)], expected[i], 1e-3) << "x" << i + 1;
  std::printf("HS71 penalty: %zu iterations, %zu evaluations, cost %.9g\n", r.iterations, r.evaluations,
              r.final_values.cost);
}

TEST_P(SecondOrderPenaltyMethod, AStallInAnIllConditionedValleyIsNotConvergence) {
  // Tolerances 1e-6 on HS71: the penalty's curvature, ~(2 |x| / t)^2 ~ 1e14, against the cost's
  // ~1. The search stalls far from P2's minimum with the constraints met, or runs out of
  // iterations; either way it does not claim convergence.
  const test::Hs71 model;
  const SearchResult r = solve_penalty(model, test::Hs71::spec(1e-6), settings(200, 1.0), GetParam());
  EXPECT_FALSE(r.converged) << r.reason;
  if (r.constraint_error <= 1.0 && r.iterations < 200) {
    EXPECT_NE(r.reason.find("not stationary"), std::string::npos) << r.reason;
  }
}

INSTANTIATE_TEST_SUITE_P(Directions, SecondOrderPenaltyMethod,
                         testing::Values(PenaltyDirection::conjugate_gradient, PenaltyDirection::davidon), direction_name);

}  // namespace
}  // namespace openpost::optimize
