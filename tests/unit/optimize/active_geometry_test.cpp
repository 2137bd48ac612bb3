// The active constraints' linear algebra (active_geometry.hpp) against the manual's closed forms:
// the minimum-norm correction -S'(SS')^-1 e (VIII-38), the Newton-Raphson correction -S^-1 e
// (VIII-40), the least-squares correction -(S'S)^-1 S'e (VIII-43), the projection I - S'(SS')^-1 S
// (VIII-28, VIII-29) and the multipliers (SS')^-1 S grad (VIII-13), worked by hand on small cases.
// And Davidon's matrix (deflection.hpp): the secant condition H dy = dw after each update.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <vector>

#include "openpost/optimize/active_geometry.hpp"
#include "openpost/optimize/deflection.hpp"

namespace openpost::optimize {
namespace {

constexpr double kRoundOff = 1e-14;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x(i++) = e;
  return x;
}

TEST(ActiveGeometry, MinimumNormCorrectionAndProjection) {
  // One constraint, two variables: S = [1 1], e = 2. Correction -[1 1]' 2 / 2 = (-1, -1);
  // P (1, 0) = (1, 0) - [1 1]' (1 / 2) = (0.5, -0.5); multipliers of grad (3, 3): 6 / 2 = 3.
  Eigen::MatrixXd j(1, 2);
  j << 1.0, 1.0;
  const std::array<std::size_t, 1> active{0};
  const ActiveGeometry g(j, active, {true, true});
  EXPECT_EQ(g.correction_case(), CorrectionCase::minimum_norm);
  EXPECT_EQ(g.freedom(), 1U);
  EXPECT_TRUE(g.correction(vec({2.0})).isApprox(vec({-1.0, -1.0}), kRoundOff));
  EXPECT_TRUE(g.projected(vec({1.0, 0.0})).isApprox(vec({0.5, -0.5}), kRoundOff));
  EXPECT_NEAR(g.multipliers(vec({3.0, 3.0}))(0), 3.0, kRoundOff);
}

TEST(ActiveGeometry, NewtonRaphsonCorrection) {
  // S = [[2, 0], [1, 1]], e = (2, 3): S^-1 = [[0.5, 0], [-0.5, 1]], -S^-1 e = (-1, -2); no freedom left.
  Eigen::MatrixXd j(2, 2);
  j << 2.0, 0.0, 1.0, 1.0;
  const std::array<std::size_t, 2> active{0, 1};
  const ActiveGeometry g(j, active, {true, true});
  EXPECT_EQ(g.correction_case(), CorrectionCase::newton_raphson);
  EXPECT_EQ(g.freedom(), 0U);
  EXPECT_TRUE(g.correction(vec({2.0, 3.0})).isApprox(vec({-1.0, -2.0}), kRoundOff));
  EXPECT_LT(g.projected(vec({0.3, -0.7})).norm(), kRoundOff);
}

TEST(ActiveGeometry, LeastSquaresCorrection) {
  // S = [[1, 0], [0, 1], [1, 1]], e = (1, 1, 0): S'S = [[2, 1], [1, 2]], S'e = (1, 1),
  // -(S'S)^-1 S'e = (-1/3, -1/3).
  Eigen::MatrixXd j(3, 2);
  j << 1.0, 0.0, 0.0, 1.0, 1.0, 1.0;
  const std::array<std::size_t, 3> active{0, 1, 2};
  const ActiveGeometry g(j, active, {true, true});
  EXPECT_EQ(g.correction_case(), CorrectionCase::least_squares);
  EXPECT_TRUE(g.correction(vec({1.0, 1.0, 0.0})).isApprox(vec({-1.0 / 3.0, -1.0 / 3.0}), kRoundOff));
}

TEST(ActiveGeometry, OnlyTheActiveRowsAndTheFreeColumnsCount) {
  // The Jacobian's second row is inactive; the second variable is held on a bound: S = [1 0],
  // so the correction of e = 2 moves the first variable only and nothing is left to optimize.
  Eigen::MatrixXd j(2, 2);
  j << 1.0, 1.0, 5.0, -3.0;
  const std::array<std::size_t, 1> active{0};
  const ActiveGeometry g(j, active, {true, false});
  EXPECT_TRUE(g.correction(vec({2.0})).isApprox(vec({-2.0, 0.0}), kRoundOff));
  EXPECT_EQ(g.freedom(), 0U);
  EXPECT_LT(g.projected(vec({1.0, 1.0})).norm(), kRoundOff);
}

TEST(ActiveGeometry, NoActiveConstraintProjectsNothingAway) {
  const Eigen::MatrixXd j(0, 3);
  const ActiveGeometry g(j, {}, {true, true, true});
  EXPECT_TRUE(g.projected(vec({1.0, 2.0, 3.0})).isApprox(vec({1.0, 2.0, 3.0}), kRoundOff));
  EXPECT_EQ(g.freedom(), 3U);
}

TEST(Deflection, EachUpdateMeetsTheSecantCondition) {
  // On f = w'Aw / 2, dy = A dw: after an update H dy = dw (Fletcher and Powell 1963); after n
  // updates along A-conjugate steps H = A^-1.
  Eigen::MatrixXd a(2, 2);
  a << 4.0, 1.0, 1.0, 3.0;
  Deflection h(2);
  const Eigen::VectorXd dw1 = vec({1.0, 0.0});
  ASSERT_TRUE(h.update(dw1, a * dw1));
  EXPECT_TRUE(h.apply(a * dw1).isApprox(dw1, kRoundOff));
  const Eigen::VectorXd dw2 = vec({-1.0, 4.0});  // A-conjugate to dw1: dw1' A dw2 = -4 + 4 = 0
  ASSERT_TRUE(h.update(dw2, a * dw2));
  EXPECT_TRUE(h.apply(a * dw2).isApprox(dw2, kRoundOff));
  EXPECT_TRUE(h.apply(vec({1.0, 0.0})).isApprox(a.inverse() * vec({1.0, 0.0}), 1e-13));
  EXPECT_TRUE(h.informed());
}

TEST(Deflection, AnUpdateWithoutPositiveCurvatureIsSkipped) {
  Deflection h(2);
  EXPECT_FALSE(h.update(vec({1.0, 0.0}), vec({-1.0, 0.0})));
  EXPECT_FALSE(h.informed());
  EXPECT_TRUE(h.apply(vec({1.0, 2.0})).isApprox(vec({1.0, 2.0}), kRoundOff));
}

}  // namespace
}  // namespace openpost::optimize
