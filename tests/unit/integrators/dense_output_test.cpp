// Dense output: the cubic Hermite interpolant over the last step (hermite_interpolant.hpp).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/shanks8.hpp"
#include "test_systems.hpp"

namespace openpost::integrators {
namespace {

// The largest interpolation error at theta = 1/8 .. 7/8 over one step of h from the exact state
// (cos t0, -sin t0) of the oscillator.
template <typename Stepper>
double interpolation_error(double t0, double h) {
  Stepper stepper(2);
  std::array<double, 2> x{std::cos(t0), -std::sin(t0)};
  EXPECT_TRUE(stepper.step(test::oscillator, t0, x, h).ok());
  const auto dense = stepper.dense_output();
  EXPECT_TRUE(dense.has_value());
  double worst = 0.0;
  for (int k = 1; k < 8; ++k) {
    const double t = t0 + h * k / 8.0;
    std::array<double, 2> xi{};
    dense->state_at(t, xi);
    const std::array<double, 2> exact{std::cos(t), -std::sin(t)};
    worst = std::fmax(worst, test::max_abs_diff(xi, exact));
  }
  return worst;
}

// Halves h twice from h0; the interpolation error's order is expected within 0.2 of 4.
template <typename Stepper>
void expect_fourth_order_interpolation(double h0) {
  const double t0 = 0.7;
  double previous = interpolation_error<Stepper>(t0, h0);
  for (const double h : {h0 / 2.0, h0 / 4.0}) {
    const double error = interpolation_error<Stepper>(t0, h);
    const double order = std::log2(previous / error);
    std::printf("[ measured ] %.*s dense output h = %.4f: error %.3e, order %.3f\n",
                static_cast<int>(Stepper::name.size()), Stepper::name.data(), h, error, order);
    EXPECT_NEAR(order, 4.0, 0.2);
    previous = error;
  }
}

TEST(DenseOutput, HermiteInterpolantIsFourthOrderInTheStep) {
  // The Hermite error is at most h^4/384 max|x| (here |x| = 1), plus what the end
  // points carry: the step's local error, O(h^5). For RK8 that is negligible (1e-10 at h = 0.4),
  // so the error stays under the Hermite bound; for RK4 it is h^5/120, as large as the Hermite
  // term at h = 0.4 and a third of it at h = 0.1, so RK4 is measured from h = 0.1 down (the
  // ratio still tends to 16 from above). All errors are far above round-off.
  expect_fourth_order_interpolation<Shanks8>(0.4);
  EXPECT_LT(interpolation_error<Shanks8>(0.7, 0.4), std::pow(0.4, 4) / 384.0);
  expect_fourth_order_interpolation<Rk4>(0.1);
}

TEST(DenseOutput, ExactAtTheStepEnds) {
  Shanks8 rk8(2);
  std::array<double, 2> x{1.0, 0.0};
  const double t0 = 0.1;
  const double h = 0.2;  // 0.1 + 0.2 is not 0.3 in binary: the end is t0 + h, as the stepper has it
  ASSERT_TRUE(rk8.step(test::oscillator, t0, x, h).ok());
  const auto dense = rk8.dense_output();
  ASSERT_TRUE(dense.has_value());
  EXPECT_EQ(dense->t_begin(), t0);
  EXPECT_EQ(dense->t_end(), t0 + h);
  std::array<double, 2> out{};
  dense->state_at(dense->t_end(), out);
  EXPECT_EQ(out, x);
  dense->state_at(t0, out);
  EXPECT_EQ(out, (std::array<double, 2>{1.0, 0.0}));
}

TEST(DenseOutput, BackwardStep) {
  // A negative step interpolates the same way; error within the forward step's bound.
  Rk4 rk4(2);
  const double t0 = 1.0;
  std::array<double, 2> x{std::cos(t0), -std::sin(t0)};
  ASSERT_TRUE(rk4.step(test::oscillator, t0, x, -0.25).ok());
  std::array<double, 2> out{};
  rk4.dense_output()->state_at(t0 - 0.125, out);
  const std::array<double, 2> exact{std::cos(t0 - 0.125), -std::sin(t0 - 0.125)};
  EXPECT_LT(test::max_abs_diff(out, exact), std::pow(0.25, 4) / 384.0 + 1e-6);
}

TEST(DenseOutput, OnlyAfterASuccessfulStepAndUntilReset) {
  Rk4 rk4(2);
  EXPECT_FALSE(rk4.dense_output().has_value());
  std::array<double, 2> x{1.0, 0.0};
  ASSERT_TRUE(rk4.step(test::oscillator, 0.0, x, 0.1).ok());
  EXPECT_TRUE(rk4.dense_output().has_value());
  rk4.reset();
  EXPECT_FALSE(rk4.dense_output().has_value());
}

TEST(DenseOutput, SizesAreChecked) {
  const std::array<double, 2> two{1.0, 2.0};
  const std::array<double, 1> one{1.0};
  EXPECT_THROW(HermiteInterpolant(0.0, 1.0, two, two, two, one), std::invalid_argument);
  const HermiteInterpolant ok(0.0, 1.0, two, two, two, two);
  std::array<double, 1> out{};
  EXPECT_THROW(ok.state_at(0.5, out), std::invalid_argument);
}

}  // namespace
}  // namespace openpost::integrators
