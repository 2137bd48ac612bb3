// One step of RK4 and Shanks RK8: reference values, reuse of the end-point derivative, and the
// three outcomes (STYLE.md P4) with the state left as it was on failure.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/shanks8.hpp"
#include "test_systems.hpp"

namespace openpost::integrators {
namespace {

using test::exponential;

TEST(Stepper, ShanksOneUnitStepOfTheExponential) {
  // numerical_data.md section 1: R(1) = 151512937/55738368 exactly; 1e-15 relative is about
  // four rounding errors of the 12-stage sum.
  Shanks8 rk8(1);
  std::array<double, 1> y{1.0};
  ASSERT_TRUE(rk8.step(exponential, 0.0, y, 1.0).ok());
  EXPECT_NEAR(y[0] / (151512937.0 / 55738368.0), 1.0, 1e-15);
  EXPECT_NEAR(y[0], 2.718288002260848, 1e-15);
}

TEST(Stepper, ShanksTenStepsOfTheExponential) {
  // numerical_data.md section 1: R(0.1)^10 = 2.718281828459244843...; "to about 1e-15".
  Shanks8 rk8(1);
  std::array<double, 1> y{1.0};
  ASSERT_TRUE(test::integrate(rk8, exponential, 0.0, y, 0.1, 10));
  EXPECT_NEAR(y[0] / 2.718281828459244843, 1.0, 1e-15);
}

TEST(Stepper, Rk4OneUnitStepOfTheExponential) {
  // RK4's stability function is the quartic Taylor polynomial: R(1) = 65/24.
  Rk4 rk4(1);
  std::array<double, 1> y{1.0};
  ASSERT_TRUE(rk4.step(exponential, 0.0, y, 1.0).ok());
  EXPECT_NEAR(y[0] / (65.0 / 24.0), 1.0, 1e-15);
}

// Counts the calls of an inner system.
template <typename F>
struct Counted {
  F f;
  int calls = 0;
  DerivativeStatus operator()(double t, std::span<const double> x, std::span<double> dxdt) {
    ++calls;
    return f(t, x, dxdt);
  }
};

template <typename Stepper>
void expect_end_derivative_reused() {
  Counted<decltype(&test::oscillator)> f{&test::oscillator};
  Stepper stepper(2);
  std::array<double, 2> x{1.0, 0.0};
  ASSERT_TRUE(test::integrate(stepper, f, 0.0, x, 0.1, 10));
  const int s = static_cast<int>(Stepper::stages);
  EXPECT_EQ(f.calls, 10 * s + 1);  // s per step, plus the very first stage
  // A step from elsewhere (another t, or another state) evaluates its first stage afresh, ...
  const double t = 1.0000000000000002;  // ten steps of 0.1 end at 0.9999999999999999
  ASSERT_TRUE(stepper.step(f, t, x, 0.1).ok());
  EXPECT_EQ(f.calls, 11 * s + 2);
  const double t1 = t + 0.1;  // where that step ended, computed as the stepper does
  x[1] += 1e-3;
  ASSERT_TRUE(stepper.step(f, t1, x, 0.1).ok());
  EXPECT_EQ(f.calls, 12 * s + 3);
  // ... and so does every step after reset(), even from where the last one ended.
  stepper.reset();
  ASSERT_TRUE(stepper.step(f, t1 + 0.1, x, 0.1).ok());
  EXPECT_EQ(f.calls, 13 * s + 4);
}

TEST(Stepper, EndPointDerivativeIsTheNextFirstStage) {
  expect_end_derivative_reused<Rk4>();
  expect_end_derivative_reused<Shanks8>();
}

TEST(Stepper, ReuseGivesTheSameResultAsAFreshStart) {
  // Bit for bit: reuse is an optimisation, not an approximation.
  Shanks8 reused(2);
  Shanks8 fresh(2);
  std::array<double, 2> a{1.0, 0.0};
  std::array<double, 2> b{1.0, 0.0};
  double t = 0.0;
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(reused.step(test::oscillator, t, a, 0.3).ok());
    fresh.reset();
    ASSERT_TRUE(fresh.step(test::oscillator, t, b, 0.3).ok());
    t += 0.3;
  }
  EXPECT_EQ(a, b);
}

// Fails with `status` at the `fail_at`-th call (1-based); until then the oscillator.
struct FailingAt {
  int fail_at;
  DerivativeStatus status;
  int calls = 0;
  DerivativeStatus operator()(double t, std::span<const double> x, std::span<double> dxdt) {
    if (++calls == fail_at) return status;
    return test::oscillator(t, x, dxdt);
  }
};

TEST(Stepper, RecoverableDerivativeLeavesTheStateForARetry) {
  Rk4 rk4(2);
  FailingAt f{3, DerivativeStatus::recoverable};
  std::array<double, 2> x{1.0, 0.0};
  const StepResult r = rk4.step(f, 2.0, x, 0.5);
  EXPECT_EQ(r.status, DerivativeStatus::recoverable);
  EXPECT_EQ(r.failure, StepFailure::derivative);
  EXPECT_EQ(r.stage, 3u);
  EXPECT_EQ(r.t_stage, 2.25);  // c_3 = 1/2
  EXPECT_EQ(x, (std::array<double, 2>{1.0, 0.0}));
  EXPECT_FALSE(rk4.dense_output().has_value());
  // The caller shortens the step and carries on.
  EXPECT_TRUE(rk4.step(f, 2.0, x, 0.25).ok());
  EXPECT_NE(x[1], 0.0);

  const Diagnostic d = rk4.failure_diagnostic(r, 2.0, 0.5);
  EXPECT_EQ(d.id, "INTEGRATION_DERIVATIVE_RECOVERABLE");
  EXPECT_EQ(d.message,
            "the derivative could not be evaluated at stage 3 of 4 (t = 2.25) of the RK4 step from "
            "t = 2 with dt = 0.5; a shorter step may succeed");
}

TEST(Stepper, FatalDerivativeAtTheEndPoint) {
  Shanks8 rk8(2);
  FailingAt f{13, DerivativeStatus::fatal};  // 12 stages, then f(t + dt, x1)
  std::array<double, 2> x{1.0, 0.0};
  const StepResult r = rk8.step(f, 0.0, x, 0.5);
  EXPECT_EQ(r.status, DerivativeStatus::fatal);
  EXPECT_EQ(r.stage, 13u);
  EXPECT_EQ(r.t_stage, 0.5);
  EXPECT_EQ(x, (std::array<double, 2>{1.0, 0.0}));
  const Diagnostic d = rk8.failure_diagnostic(r, 0.0, 0.5);
  EXPECT_EQ(d.id, "INTEGRATION_DERIVATIVE_FATAL");
  EXPECT_EQ(d.message,
            "the derivative failed at the end point (t = 0.5) of the RK8 (Shanks 8-12) step from "
            "t = 0 with dt = 0.5");
}

// A derivative that reports ok but puts `bad` into component 2 at the third stage's state.
struct PoisonsComponentTwo {
  double bad;
  int calls = 0;
  DerivativeStatus operator()(double, std::span<const double> x, std::span<double> dxdt) {
    for (std::size_t i = 0; i < x.size(); ++i) dxdt[i] = -x[i];
    if (++calls == 3) dxdt[2] = bad;
    return DerivativeStatus::ok;
  }
};

TEST(Stepper, NonFiniteStateIsFatalAndNamesTheComponent) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Rk4 rk4(4);
    PoisonsComponentTwo f{bad};
    std::array<double, 4> x{1.0, 2.0, 3.0, 4.0};
    const StepResult r = rk4.step(f, 10.0, x, 0.1);
    EXPECT_EQ(r.status, DerivativeStatus::fatal);
    EXPECT_EQ(r.failure, StepFailure::state_not_finite);
    EXPECT_EQ(r.component, 2u);
    EXPECT_FALSE(std::isfinite(r.value));
    EXPECT_EQ(x, (std::array<double, 4>{1.0, 2.0, 3.0, 4.0}));  // the last good state
    EXPECT_FALSE(rk4.dense_output().has_value());
    const Diagnostic d = rk4.failure_diagnostic(r, 10.0, 0.1);
    EXPECT_EQ(d.id, "INTEGRATION_STATE_NOT_FINITE");
    EXPECT_TRUE(d.message.starts_with(
        "the RK4 step from t = 10 with dt = 0.1 gives a state that is not finite: component [2] = "))
        << d.message;
    // An infinite stage derivative usually turns into a NaN (inf - inf) by the end of the step.
    EXPECT_TRUE(d.message.ends_with("nan") || d.message.ends_with("inf")) << d.message;
  }
}

TEST(Stepper, FirstNonFinite) {
  const std::array<double, 3> finite{1.0, -2.0, 3.0};
  EXPECT_EQ(first_non_finite(finite), 3u);
  const std::array<double, 3> inf{1.0, -std::numeric_limits<double>::infinity(), 0.0};
  EXPECT_EQ(first_non_finite(inf), 1u);
}

TEST(Stepper, WrongStateSizeIsACallersBug) {
  Shanks8 rk8(3);
  std::array<double, 2> x{1.0, 0.0};
  try {
    (void)rk8.step(test::oscillator, 0.0, x, 0.1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "RK8 (Shanks 8-12) stepper: the state has 2 components, but the stepper was built for 3");
  }
}

TEST(Stepper, NegativeStepRunsBackwards) {
  // A negative step is an ordinary step: RK4 on y' = y with h = -1/2 gives
  // R(-1/2) = 1 - 1/2 + 1/8 - 1/48 + 1/384 = 0.6067708...; 1e-16 is under one rounding error.
  Rk4 rk4(1);
  std::array<double, 1> y{1.0};
  ASSERT_TRUE(rk4.step(exponential, 1.0, y, -0.5).ok());
  EXPECT_NEAR(y[0], 1.0 - 0.5 + 0.125 - 1.0 / 48.0 + 1.0 / 384.0, 1e-16);
}

}  // namespace
}  // namespace openpost::integrators
