// The step-count guard (odeint's max_step_checker, CVODE's mxstep).

#include "openpost/integrators/step_guard.hpp"

#include <gtest/gtest.h>

namespace openpost::integrators {
namespace {

TEST(StepGuard, AllowsMaxStepsThenNamesTheTimeAndTheLimit) {
  StepGuard guard(3);
  EXPECT_FALSE(guard.count_step(0.0).has_value());
  EXPECT_FALSE(guard.count_step(0.5).has_value());
  EXPECT_FALSE(guard.count_step(1.0).has_value());
  EXPECT_EQ(guard.count(), 3u);
  const auto d = guard.count_step(1.5);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->id, "INTEGRATION_TOO_MANY_STEPS");
  EXPECT_EQ(d->severity, Severity::error);
  EXPECT_EQ(d->message, "integration stopped at t = 1.5: the limit of 3 steps was reached");
  EXPECT_FALSE(d->suggestion.empty());
  EXPECT_EQ(format_diagnostic(*d),
            "error: integration stopped at t = 1.5: the limit of 3 steps was reached "
            "[INTEGRATION_TOO_MANY_STEPS]\n    hint: " + d->suggestion);
  EXPECT_EQ(guard.count(), 3u);  // a refused step is not counted
}

TEST(StepGuard, ResetStartsTheCountAgain) {
  StepGuard guard(1);
  EXPECT_FALSE(guard.count_step(0.0).has_value());
  EXPECT_TRUE(guard.count_step(1.0).has_value());
  guard.reset();
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_FALSE(guard.count_step(1.0).has_value());
  EXPECT_EQ(guard.max_steps(), 1u);
}

}  // namespace
}  // namespace openpost::integrators
