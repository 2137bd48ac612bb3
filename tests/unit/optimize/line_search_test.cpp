// POST's one-dimensional minimization (line_search.hpp, Eqs. VIII-60 to VIII-68): each fit of the
// sequence is exact for a function of its own degree, so the minimum of a quadratic is found by
// p1 and that of a cubic by p2, to round-off; on a function that is neither, the sequence stops
// once a fit predicts f within 5 % of the decrease, which gets most of the decrease (the outer
// search corrects the rest). Failed evaluations and the step limit are respected.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "openpost/optimize/line_search.hpp"

namespace openpost::optimize {
namespace {

TEST(LineSearch, AQuadraticsMinimumComesFromTheFirstFit) {
  // f = (x - 2)^2 - 4: f(0) = 0, f'(0) = -4, minimum -4 at 2. p1 through f(0.1) is f itself.
  const LineFunction f = [](double x) -> std::optional<double> { return (x - 2.0) * (x - 2.0) - 4.0; };
  const LineSearchResult r = minimize_along_line(f, 0.0, -4.0, 0.1, 1e3);
  EXPECT_NEAR(r.step, 2.0, 1e-12);
  EXPECT_NEAR(r.value, -4.0, 1e-12);
  EXPECT_EQ(r.evaluations, 2U);  // the first trial, then p1's minimizer, where p1 = f
}

TEST(LineSearch, ACubicsMinimumComesFromTheSecondFit) {
  // f = x^3 - 3 x: f(0) = 0, f'(0) = -3, local minimum -2 at 1. p1 through f(0.5) is wrong
  // (minimizer 1.2); p2 through f(0.5) and f(1.2) is f itself.
  const LineFunction f = [](double x) -> std::optional<double> { return x * x * x - 3.0 * x; };
  const LineSearchResult r = minimize_along_line(f, 0.0, -3.0, 0.5, 1e3);
  EXPECT_NEAR(r.step, 1.0, 1e-12);
  EXPECT_NEAR(r.value, -2.0, 1e-12);
  EXPECT_EQ(r.evaluations, 3U);
}

TEST(LineSearch, AnyOtherSmoothFunctionMostOfTheDecrease) {
  // f = -x exp(-x): f'(0) = -1, minimum -1/e at 1. From 0.2, p1 predicts 0.552, where it is off by
  // 13 % of the decrease; p2's minimizer 0.693 is within 5 %: f = -0.3466, 94 % of the decrease.
  const LineFunction f = [](double x) -> std::optional<double> { return -x * std::exp(-x); };
  const LineSearchResult r = minimize_along_line(f, 0.0, -1.0, 0.2, 1e3);
  EXPECT_NEAR(r.step, 0.693, 0.001);
  EXPECT_LT(r.value, -0.9 / std::exp(1.0));
  EXPECT_EQ(r.evaluations, 3U);
}

TEST(LineSearch, FailedEvaluationsCutTheStep) {
  // The quadratic's minimum (2) lies where f cannot be evaluated (x > 0.5): the first trial (4)
  // fails and is cut by 4 until it succeeds (1 fails, 0.25 succeeds); the result is the best
  // point that could be evaluated, at or below 0.5.
  const LineFunction f = [](double x) -> std::optional<double> {
    if (x > 0.5) return std::nullopt;
    return (x - 2.0) * (x - 2.0) - 4.0;
  };
  const LineSearchResult r = minimize_along_line(f, 0.0, -4.0, 4.0, 1e3);
  EXPECT_GT(r.step, 0.0);
  EXPECT_LE(r.step, 0.5);
  EXPECT_LT(r.value, 0.0);
  EXPECT_GE(r.failures, 2U);
}

TEST(LineSearch, NoStepBeyondTheLimit) {
  // The minimum is at 10, the active-set limit (VIII-59) at 2.
  const LineFunction f = [](double x) -> std::optional<double> { return (x - 10.0) * (x - 10.0); };
  const LineSearchResult r = minimize_along_line(f, 100.0, -20.0, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(r.step, 2.0);
}

TEST(LineSearch, ADirectionThatIsNotDownhillGivesNoStep) {
  // The slope at 0 claims descent, but f only rises (a gradient spoiled by noise, say): after
  // the cuts the answer is no step at all.
  const LineFunction f = [](double x) -> std::optional<double> { return x; };
  const LineSearchResult r = minimize_along_line(f, 0.0, -1.0, 1.0, 1e3);
  EXPECT_EQ(r.step, 0.0);
  EXPECT_EQ(r.value, 0.0);
}

// The penalty methods' bracketing search (bracket_minimum_along_line).

TEST(BracketingLineSearch, ASlopeDownToAWallEndsAtTheWall) {
  // P2 of the transfer (docs/optimize.md, section 6): a straight line down to 0.01, then a wall
  // 2.7e16 (x - 0.01)^2 steep, whose minimum is 5e-17 past it. From a first trial 1000 times
  // beyond the wall and one 10 times short of it, the step ends within 1 % of 0.01, not short of
  // it by a factor (POST's fits, trialled beyond the wall, stop at a tenth of the trial).
  const LineFunction f = [](double x) -> std::optional<double> {
    return -2.7 * x + (x > 0.01 ? 2.7e16 * (x - 0.01) * (x - 0.01) : 0.0);
  };
  for (const double first : {10.0, 1e-3}) {
    const LineSearchResult r = bracket_minimum_along_line(f, 0.0, -2.7, first, 100.0);
    EXPECT_NEAR(r.step, 0.01, 1e-4) << "from " << first;
    EXPECT_LT(r.evaluations, 40U) << "from " << first;
  }
}

TEST(BracketingLineSearch, ASmoothMinimumIsNarrowedByParabolas) {
  // f = -x exp(-x), minimum at 1: Brent's parabolic steps narrow the bracket to 1 %.
  const LineFunction f = [](double x) -> std::optional<double> { return -x * std::exp(-x); };
  const LineSearchResult r = bracket_minimum_along_line(f, 0.0, -1.0, 0.2, 1e3);
  EXPECT_NEAR(r.step, 1.0, 0.01);
  EXPECT_LT(r.evaluations, 15U);
}

TEST(BracketingLineSearch, FailedTrialsAreUpperEndsAndTheLimitHolds) {
  // f fails beyond 3 (a trajectory that aborts); the minimum, at 2, is bracketed below the
  // failures. With the limit at 1.5 the step is the limit.
  const LineFunction f = [](double x) -> std::optional<double> {
    if (x > 3.0) return std::nullopt;
    return (x - 2.0) * (x - 2.0);
  };
  const LineSearchResult r = bracket_minimum_along_line(f, 4.0, -4.0, 10.0, 100.0);
  EXPECT_NEAR(r.step, 2.0, 0.02);
  EXPECT_GT(r.failures, 0U);
  EXPECT_DOUBLE_EQ(bracket_minimum_along_line(f, 4.0, -4.0, 0.5, 1.5).step, 1.5);
  // Not downhill at all: no step.
  const LineFunction rising = [](double x) -> std::optional<double> { return x; };
  EXPECT_EQ(bracket_minimum_along_line(rising, 0.0, -1.0, 1.0, 1e3).step, 0.0);
}

}  // namespace
}  // namespace openpost::optimize
