// POST's penalty-function methods (SRCHM = 'STEEPEST', 'CONJGRAD', 'DAVIDON') minimize
// P2 = P + W e'e (Eq. VIII-50), raising W tenfold until P2's minimum meets every constraint. A
// minimum of P2 meets a constraint only to about lambda t / 2W tolerances (lambda its multiplier, t
// its tolerance): the tests check it against P2's minimum in closed form, on Hock-Schittkowski 71
// against P2's minimum found to 40 digits, and against HS71's constrained optimum to the accuracy
// that meeting the constraints to their tolerances gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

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
  // t = 0.5, PENWT = 1. At the start (0.3, -0.2) P = 0.13 and g = -1.8, so the first weight is
  // 0.13 / 1.8^2 (W e'e = |P|), whose minimum leaves g = -1.5; the next, W = 1.3 / 3.24, leaves
  // g = -0.476 (met): x_i = W / (t^2 + 2 W). The Hessian of P2 (eigenvalues 2 and 2 + 4 W / t^2)
  // is mild enough for steepest descent; forward differences leave ~1e-7 in x. Scaled variables
  // are x / |x0|, so the answer is compared in x.
  const ClosestPointOnALine model;
  const SearchResult r = solve_penalty(model, ClosestPointOnALine::spec(0.5), settings(200, 1.0), GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  const double w = 1.3 / 3.24;
  EXPECT_NEAR(r.u[0], w / (0.25 + 2.0 * w), 1e-5);
  EXPECT_NEAR(r.u[1], w / (0.25 + 2.0 * w), 1e-5);
  std::printf("closest point: %zu iterations, %zu evaluations\n", r.iterations, r.evaluations);
}

TEST_P(PenaltyMethod, AWeakFirstWeightIsRaisedUntilTheConstraintIsMet) {
  // t = 0.01, PENWT = 1e-6: P2's minimum x_i = W / (t^2 + 2 W) ~ 0.0098 is 98 tolerances off
  // (g = (2 x_i - 1) / t), so W grows tenfold until it is within one: W = 1e-3 leaves 4.8
  // tolerances, W = 1e-2 0.50 (x_i = 0.01 / 0.0201). Before, the search ended at W = 1e-6,
  // saying "raise PENWT".
  const ClosestPointOnALine model;
  const SearchResult r = solve_penalty(model, ClosestPointOnALine::spec(0.01), settings(400, 1e-6), GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_LE(r.constraint_error, 1.0);
  EXPECT_NE(r.reason.find("W = 0.01"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.u[0], 0.01 / 0.0201, 1e-5);
  EXPECT_NEAR(r.u[1], 0.01 / 0.0201, 1e-5);
  std::printf("weak first weight: %zu iterations, %zu evaluations; %s\n", r.iterations, r.evaluations, r.reason.c_str());
}

INSTANTIATE_TEST_SUITE_P(Directions, PenaltyMethod,
                         testing::Values(PenaltyDirection::steepest_descent, PenaltyDirection::conjugate_gradient,
                                         PenaltyDirection::davidon),
                         direction_name);

class SecondOrderPenaltyMethod : public testing::TestWithParam<PenaltyDirection> {};

TEST_P(SecondOrderPenaltyMethod, Hs71EndsAtTheMinimumOfP2ThatMeetsTheConstraints) {
  // Tolerances t = 0.1, PENWT = 1. The start (1, 5, 5, 1) violates the equality by 120
  // tolerances and P = 16 there, so the first weight is 16 / 120^2 = 1/900 (W e'e = |P|); P2's
  // minimum meets both constraints from W = 100/900 = 1/9. There x1 is on its bound 1 and P2's
  // gradient in (x2, x3, x4), in closed form, vanishes to the finite differences' accuracy.
  const test::Hs71 model;
  SearchSettings s = settings(500, 1.0);
  s.cost_tolerance = 1e-10;
  const SearchResult r = solve_penalty(model, test::Hs71::spec(0.1), s, GetParam());
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NE(r.reason.find("W = 0.111"), std::string::npos) << r.reason;
  const double w = 1.0 / 9.0, t = 0.1;
  const std::vector<double>& x = r.u;
  const double e1 = std::min((x[0] * x[1] * x[2] * x[3] - 25.0) / t, 0.0);
  const double e2 = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] - 40.0) / t;
  const double grad_p2[] = {
      x[3] * (2.0 * x[0] + x[1] + x[2]) + 2.0 * w * (e1 * x[1] * x[2] * x[3] + 2.0 * e2 * x[0]) / t,
      x[0] * x[3] + 2.0 * w * (e1 * x[0] * x[2] * x[3] + 2.0 * e2 * x[1]) / t,
      x[0] * x[3] + 1.0 + 2.0 * w * (e1 * x[0] * x[1] * x[3] + 2.0 * e2 * x[2]) / t,
      x[0] * (x[0] + x[1] + x[2]) + 2.0 * w * (e1 * x[0] * x[1] * x[2] + 2.0 * e2 * x[3]) / t};
  EXPECT_DOUBLE_EQ(x[0], 1.0);
  EXPECT_GT(grad_p2[0], 0.0);  // the bound holds x1
  // Along the constraints' normals P2's curvature is ~2 W (2 |x| / t)^2 ~ 1e3, so a gradient of
  // 1e-3 there is 1e-6 from the minimum; the stationarity test weighs it by that curvature.
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(grad_p2[i], 0.0, 1e-3) << "dP2/dx" << i + 1;
  EXPECT_LE(r.constraint_error, std::sqrt(2.0));
  std::printf("HS71 penalty, P2's minimum: %zu iterations, %zu evaluations, cost %.9g\n", r.iterations, r.evaluations,
              r.final_values.cost);
}

TEST_P(SecondOrderPenaltyMethod, AStallInAnIllConditionedValleyIsNotClaimedAsConvergence) {
  // Tolerances 1e-6 on HS71 and COSTTL = 1e-12, near what forward differences of PERT 1e-7
  // resolve in P2's valley (the penalty's curvature ~(2 |x| / t)^2 W against the cost's ~1).
  // CONJGRAD stalls short of P2's stationarity and says so; DAVIDON gets there (to 1e-10 of f*).
  // Neither claims a convergence it has not reached.
  const test::Hs71 model;
  const SearchResult r = solve_penalty(model, test::Hs71::spec(1e-6), settings(200, 1.0), GetParam());
  if (r.converged) {
    EXPECT_NEAR(r.final_values.cost, 17.014017140224134, 1e-6) << r.reason;
  } else if (r.constraint_error <= 1.0 && r.iterations < 200) {
    EXPECT_NE(r.reason.find("not stationary"), std::string::npos) << r.reason;
  }
  std::printf("HS71 at 1e-6, COSTTL 1e-12: %s\n", r.reason.c_str());
}

INSTANTIATE_TEST_SUITE_P(Directions, SecondOrderPenaltyMethod,
                         testing::Values(PenaltyDirection::conjugate_gradient, PenaltyDirection::davidon), direction_name);

// HS71's constrained optimum, f* = 17.014017140224134 (Ipopt), each method with the tightest
// tolerances t it converges with. A point that meets the constraints to within t_j and is
// stationary for P2 is within about sum_j |lambda_j| t_j of f*, Ipopt's multipliers lambda =
// (0.55229366, 0.16146857) (first order: f - f* ~ -lambda'(c - c*)), 0.714 t. Steepest descent
// converges linearly at the rate of P2's conditioning, which grows as 1 / t: 2500 iterations at
// t = 1; CONJGRAD reaches t = 1e-4 and DAVIDON t = 1e-6 (COSTTL 1e-10, at the finite
// differences' floor, as above).
struct OptimumCase {
  PenaltyDirection direction;
  double tolerance;
  double cost_tolerance;
  std::size_t max_iterations;
};

class PenaltyOptimum : public testing::TestWithParam<OptimumCase> {};

TEST_P(PenaltyOptimum, Hs71) {
  const OptimumCase c = GetParam();
  const test::Hs71 model;
  SearchSettings s = settings(c.max_iterations, 1.0);
  s.cost_tolerance = c.cost_tolerance;
  const SearchResult r = solve_penalty(model, test::Hs71::spec(c.tolerance), s, c.direction);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.final_values.cost, 17.014017140224134, 0.714 * c.tolerance);
  EXPECT_GE(r.final_values.constraint_values[0], 25.0 - c.tolerance);
  EXPECT_NEAR(r.final_values.constraint_values[1], 40.0, c.tolerance);
  std::printf("HS71 optimum, t = %g: %zu iterations, %zu evaluations, cost %.10f (%.2e from f*); %s\n", c.tolerance,
              r.iterations, r.evaluations, r.final_values.cost, r.final_values.cost - 17.014017140224134,
              r.reason.c_str());
}

INSTANTIATE_TEST_SUITE_P(Directions, PenaltyOptimum,
                         testing::Values(OptimumCase{PenaltyDirection::steepest_descent, 1.0, 1e-8, 5000},
                                         OptimumCase{PenaltyDirection::conjugate_gradient, 1e-4, 1e-10, 500},
                                         OptimumCase{PenaltyDirection::davidon, 1e-6, 1e-10, 500}),
                         [](const testing::TestParamInfo<OptimumCase>& param_info) {
                           return direction_name(
                               testing::TestParamInfo<PenaltyDirection>(param_info.param.direction, param_info.index));
                         });

}  // namespace
}  // namespace openpost::optimize
