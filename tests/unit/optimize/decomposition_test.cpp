// Decomposition by partitioning into full-rank subproblems (manual Appendix A) on problems whose
// answers are known in closed form: the master problem searched with the constrained derivatives
// reaches the optimum of the undecomposed problem; the constrained derivatives equal differences
// of targeted master evaluations; the Jacobian-reuse rule saves evaluations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "openpost/optimize/decomposition.hpp"
#include "openpost/optimize/pga.hpp"
#include "openpost/optimize/slsqp.hpp"

namespace openpost::optimize {
namespace {

// Two segments in flight order and a master constraint, variables (y1, z, y2):
//   segment 1: g1 = y1 + z + a y1^3 = r       (its target r a master variable)
//   segment 2: g2 = y2 + a y2^3 - y1 = 1 + a   (acted on by the earlier segment's control y1)
//   master:    C  = z + y2 = 2,  min F = y1^2 + y2^2 + z^2.
// With r free, g1 constrains nothing: min F s.t. y2 + a y2^3 = 1 + a + y1 and z = 2 - y2. At
// y1 = 0, y2 = 1 (the root of y2 + a y2^3 = 1 + a), z = 1: F = 2, and dF/dy1 there is
// 2 y1 + 2 (y2 - z) dy2/dy1 = 0, so it is the optimum for any a >= 0 (F is convex along the
// constraint); then r = 1.
class TwoSegments final : public Model {
 public:
  explicit TwoSegments(double a) : a_(a) {}
  [[nodiscard]] Evaluation evaluate(std::span<const double> x) const override {
    const double y1 = x[0], z = x[1], y2 = x[2];
    return {.cost = y1 * y1 + y2 * y2 + z * z,
            .constraint_values = {y1 + z + a_ * y1 * y1 * y1, y2 + a_ * y2 * y2 * y2 - y1, z + y2},
            .failure = {}, .work = 0, .memo = {}, .evaluations = 1};
  }
  static ProblemSpec spec(double tolerance) {
    ProblemSpec s;
    for (double start : {0.3, 0.5, 0.4})
      s.variables.push_back({.name = "x", .start = start, .perturbation = 1e-7, .scale = 1.0, .lower = {}, .upper = {}});
    s.constraints = {{.name = "g1", .kind = ConstraintKind::equal, .target = 0.5, .tolerance = tolerance},
                     {.name = "g2", .kind = ConstraintKind::equal, .target = 0.0, .tolerance = tolerance},
                     {.name = "C", .kind = ConstraintKind::equal, .target = 2.0, .tolerance = tolerance}};
    s.cost = "F";
    return s;
  }
  [[nodiscard]] double a() const { return a_; }

 private:
  double a_;
};

Partition two_segments() {
  return {.variable_segment = {1, 0, 2},
          .constraint_segment = {1, 2, 0},
          .target_varies = {true, false, false},
          .jacobian_reuse = 0.5,
          .max_newton_iterations = 30};
}

// g2's target 1 + a.
ProblemSpec spec_for(const TwoSegments& model, double tolerance) {
  ProblemSpec s = TwoSegments::spec(tolerance);
  s.constraints[1].target = 1.0 + model.a();
  return s;
}

TEST(Decomposition, MasterProblemReachesTheUndecomposedOptimum) {
  const TwoSegments model(0.2);
  const DecomposedModel decomposed(model, spec_for(model, 1e-9), two_segments());
  ASSERT_EQ(decomposed.master_spec().variables.size(), 2U);  // z and the target r of g1
  ASSERT_EQ(decomposed.master_spec().constraints.size(), 1U);
  EXPECT_EQ(decomposed.master_spec().variables[1].name, "target of g1");
  SearchSettings settings;
  settings.max_iterations = 50;
  settings.cost_tolerance = 1e-12;
  settings.variable_tolerance = 1e-9;
  const SearchResult r = solve_pga(decomposed, decomposed.master_spec(), settings);
  ASSERT_TRUE(r.converged) << r.reason;
  // Closed form: F = 2 at (y1, z, y2) = (0, 1, 1), r = 1. The derivatives come from forward
  // differences with h = 1e-7, whose error ~ h |f''| ~ 1e-7 sets how close the optimum is found.
  EXPECT_NEAR(r.final_values.cost, 2.0, 1e-6);
  EXPECT_NEAR(r.u[0], 1.0, 1e-4);  // z
  EXPECT_NEAR(r.u[1], 1.0, 1e-4);  // r
  const std::vector<double> x = decomposed.full_variables(r.final_values);
  EXPECT_NEAR(x[0], 0.0, 1e-4);
  EXPECT_NEAR(x[2], 1.0, 1e-4);
  // Every segment constraint holds at the final point, to its tolerance.
  const Evaluation& full = decomposed.full_evaluation(r.final_values);
  EXPECT_NEAR(full.constraint_values[0], r.u[1], 1e-9);
  EXPECT_NEAR(full.constraint_values[1], 1.2, 1e-9);
  // The count includes every trajectory of the subproblems.
  EXPECT_GT(r.evaluations, r.iterations * 4);
}

TEST(Decomposition, SlsqpOnTheMasterProblemAgrees) {
  const TwoSegments model(0.2);
  const DecomposedModel decomposed(model, spec_for(model, 1e-9), two_segments());
  SearchSettings settings;
  settings.max_iterations = 200;
  settings.cost_tolerance = 1e-12;
  settings.variable_tolerance = 1e-10;
  const SearchResult r = solve_slsqp(decomposed, decomposed.master_spec(), settings);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.final_values.cost, 2.0, 1e-6);
}

TEST(Decomposition, ConstrainedDerivativesEqualDifferencesOfTargetedPoints) {
  // Eqs. against central differences of the master problem itself (each point with
  // its subproblems solved to 1e-11): the master derivatives of F and C in z and r.
  const TwoSegments model(0.5);
  const DecomposedModel decomposed(model, spec_for(model, 1e-11), two_segments());
  const std::vector<double> at = {0.7, 1.3};  // z, r
  const Evaluation e = decomposed.evaluate(at);
  ASSERT_FALSE(e.failure) << *e.failure;
  const std::optional<ModelDerivatives> d = decomposed.derivatives(at, e, DifferenceScheme::central, 1);
  ASSERT_TRUE(d);
  ASSERT_TRUE(d->failure.empty()) << d->failure;
  for (std::size_t k = 0; k < 2; ++k) {
    const double h = 1e-5;
    std::vector<double> plus = at, minus = at;
    plus[k] += h;
    minus[k] -= h;
    const Evaluation ep = decomposed.evaluate(plus), em = decomposed.evaluate(minus);
    ASSERT_FALSE(ep.failure || em.failure);
    // Both sides carry the subproblems' residual (1e-11) and the differences' truncation (h^2 f'''
    // ~ 1e-10); the derivatives' own differences (h = 1e-7, central) err by ~1e-9.
    const double k_cost = (ep.cost - em.cost) / (2 * h), k_c = (ep.constraint_values[0] - em.constraint_values[0]) / (2 * h);
    EXPECT_NEAR(d->cost_gradient(static_cast<Eigen::Index>(k)), k_cost, 1e-6) << "dF/d master " << k;
    EXPECT_NEAR(d->jacobian(0, static_cast<Eigen::Index>(k)), k_c, 1e-6) << "dC/d master " << k;
  }
  // And in closed form at a = 0.5: with y1 from y1 + z + a y1^3 = r, y2 from y2 + a y2^3 = 1 + a + y1,
  // dC/dr = dy2/dr = (1 / (1 + 3 a y1^2)) / (1 + 3 a y2^2).
  const std::vector<double> x = decomposed.full_variables(e);
  const double dy1_dr = 1.0 / (1.0 + 1.5 * x[0] * x[0]), dy2_dy1 = 1.0 / (1.0 + 1.5 * x[2] * x[2]);
  EXPECT_NEAR(d->jacobian(0, 1), dy2_dy1 * dy1_dr, 1e-7);
  EXPECT_NEAR(d->jacobian(0, 0), 1.0 - dy2_dy1 * dy1_dr, 1e-7);  // dC/dz = 1 + dy2/dz, dy1/dz = -dy1/dr
}

TEST(Decomposition, ReusingTheJacobianSavesEvaluations) {
  // One segment of four controls, mildly nonlinear: g_i = y_i + 0.05 (y1 + y2 + y3 + y4)^2 + 0.1 z
  // = i. A fresh Jacobian costs four evaluations; the old one, kept while a step leaves at most
  // half the error (p = 0.5), converges nearly as fast as Newton's (the chord method), so it
  // solves the subproblem in fewer evaluations than updating after every step (p = 1e-6).
  class FourControls final : public Model {
   public:
    [[nodiscard]] Evaluation evaluate(std::span<const double> x) const override {
      const double sum = x[0] + x[1] + x[2] + x[3];
      Evaluation e{.cost = x[4] * x[4], .constraint_values = {}, .failure = {}, .work = 0, .memo = {}, .evaluations = 1};
      for (int i = 0; i < 4; ++i) e.constraint_values.push_back(x[static_cast<std::size_t>(i)] + 0.05 * sum * sum + 0.1 * x[4]);
      return e;
    }
  };
  const FourControls model;
  ProblemSpec spec;
  for (int i = 0; i < 5; ++i)
    spec.variables.push_back({.name = "x", .start = 0.0, .perturbation = 1e-7, .scale = 1.0, .lower = {}, .upper = {}});
  for (int i = 1; i <= 4; ++i)
    spec.constraints.push_back({.name = "g", .kind = ConstraintKind::equal, .target = static_cast<double>(i), .tolerance = 1e-10});
  spec.cost = "F";
  const auto evaluations_with = [&](double p) {
    const Partition partition{.variable_segment = {1, 1, 1, 1, 0},
                              .constraint_segment = {1, 1, 1, 1},
                              .target_varies = {},
                              .jacobian_reuse = p,
                              .max_newton_iterations = 30};
    const DecomposedModel decomposed(model, spec, partition);
    const Evaluation e = decomposed.evaluate(std::vector<double>{0.5});
    EXPECT_FALSE(e.failure) << *e.failure;
    return e.evaluations;
  };
  const std::size_t reused = evaluations_with(0.5), updated = evaluations_with(1e-6);
  EXPECT_LT(reused, updated);
  RecordProperty("evaluations_reused", static_cast<int>(reused));
  RecordProperty("evaluations_updated", static_cast<int>(updated));
  std::printf("subproblem evaluations: %zu with the Jacobian reused (p = 0.5), %zu updated every step\n", reused,
              updated);
}

TEST(Decomposition, AnUnsolvableSubproblemIsAFailedEvaluation) {
  // Segment 1 asks tanh(y1) + z = r with r - z = 3, beyond tanh's reach: Newton-Raphson runs
  // out of iterations, and the master point is a failed evaluation (the search cuts its step)
  // that names the segment.
  class Saturating final : public Model {
   public:
    [[nodiscard]] Evaluation evaluate(std::span<const double> x) const override {
      return {.cost = 0.0, .constraint_values = {std::tanh(x[0]) + x[1], x[2], x[1]},
              .failure = {}, .work = 0, .memo = {}, .evaluations = 1};
    }
  };
  const Saturating model;
  ProblemSpec spec = TwoSegments::spec(1e-6);
  const DecomposedModel decomposed(model, spec, two_segments());
  const Evaluation e = decomposed.evaluate(std::vector<double>{0.0, 3.0});
  ASSERT_TRUE(e.failure);
  EXPECT_NE(e.failure->find("segment 1"), std::string::npos) << *e.failure;
}

TEST(Decomposition, APartitionThatDoesNotFitIsRefusedWithTheReason) {
  const TwoSegments model(0.0);
  const ProblemSpec spec = TwoSegments::spec(1e-6);
  Partition not_square = two_segments();
  not_square.variable_segment = {1, 1, 2};
  try {
    const DecomposedModel d(model, spec, not_square);
    FAIL() << "accepted a segment with two controls for one constraint";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segment 1 has 2 control(s) for 1 constraint(s)"), std::string::npos)
        << e.what();
  }
  ProblemSpec inequality = spec;
  inequality.constraints[1].kind = ConstraintKind::at_least;
  EXPECT_THROW(DecomposedModel(model, inequality, two_segments()), std::invalid_argument);
  Partition no_master = two_segments();
  no_master.variable_segment = {1, 2, 2};
  no_master.constraint_segment = {1, 2, 2};
  no_master.target_varies = {false, false, false};
  EXPECT_THROW(DecomposedModel(model, spec, no_master), std::invalid_argument);
}

}  // namespace
}  // namespace openpost::optimize
