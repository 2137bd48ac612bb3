// Detecting a crossing inside a step: the sign test with its direction, the tolerance band at a
// step's end (manual p. VI-4: "within the specified tolerance of the desired value"), tangency,
// and an event whose criterion is already met when it starts being monitored (p. VI-2).

#include "openpost/events/crossing.hpp"

#include <gtest/gtest.h>

namespace openpost::events {
namespace {

constexpr auto kEither = CrossingDirection::either;
constexpr auto kUp = CrossingDirection::increasing;
constexpr auto kDown = CrossingDirection::decreasing;

TEST(Brackets, HonoursTheDirection) {
  // g from below to above zero: an increasing crossing.
  EXPECT_TRUE(brackets(-1.0, 2.0, kUp));
  EXPECT_TRUE(brackets(-1.0, 2.0, kEither));
  EXPECT_FALSE(brackets(-1.0, 2.0, kDown));
  // From above to below: decreasing.
  EXPECT_TRUE(brackets(3.0, -0.5, kDown));
  EXPECT_TRUE(brackets(3.0, -0.5, kEither));
  EXPECT_FALSE(brackets(3.0, -0.5, kUp));
  // No sign change.
  for (const auto d : {kEither, kUp, kDown}) {
    EXPECT_FALSE(brackets(1.0, 2.0, d));
    EXPECT_FALSE(brackets(-1.0, -2.0, d));
  }
}

TEST(Brackets, AZeroBelongsToTheStepThatEndsThere) {
  EXPECT_TRUE(brackets(-1.0, 0.0, kUp));    // reached at the step's end
  EXPECT_TRUE(brackets(1.0, 0.0, kDown));
  EXPECT_TRUE(brackets(1.0, 0.0, kEither));
  EXPECT_FALSE(brackets(0.0, 1.0, kUp));    // at its start: the step before found it
  EXPECT_FALSE(brackets(0.0, -1.0, kDown));
  EXPECT_FALSE(brackets(0.0, 1.0, kEither));
  EXPECT_FALSE(brackets(0.0, 0.0, kEither));
}

TEST(Crosses, AStepEndingWithinToleranceCountsFromTheAllowedSide) {
  const double tol = 1e-6;
  EXPECT_TRUE(crosses(-1.0, -0.5e-6, tol, kUp));    // approaching from below, within tolerance
  EXPECT_TRUE(crosses(-1.0, -0.5e-6, tol, kEither));
  EXPECT_FALSE(crosses(-1.0, -0.5e-6, tol, kDown));
  EXPECT_TRUE(crosses(1.0, 0.5e-6, tol, kDown));     // approaching from above
  EXPECT_FALSE(crosses(1.0, 0.5e-6, tol, kUp));      // it could only cross downwards
  EXPECT_FALSE(crosses(-1.0, -2e-6, tol, kEither));  // outside the band
  EXPECT_TRUE(crosses(-1.0, 5.0, tol, kUp));         // an ordinary crossing
}

TEST(Crosses, TangencyIsSeenOnlyWhenAStepEndsAtIt) {
  // g(t) = (t - 1)^2 touches zero at t = 1 without crossing.
  auto g = [](double t) { return (t - 1.0) * (t - 1.0); };
  const double tol = 1e-9;
  EXPECT_FALSE(crosses(g(0.5), g(1.5), tol, kEither));  // a step over the touch does not see it
  EXPECT_TRUE(crosses(g(0.5), g(1.0), tol, kDown));     // a step ending at it does
  EXPECT_TRUE(crosses(g(0.5), g(1.0 + 1e-5), tol, kEither));  // g = 1e-10, within tolerance
}

TEST(MetAtStart, WithinToleranceWhateverTheDirection) {
  // TDURP = 0 at a phase start, or an altitude already at its value: the event occurs at once.
  EXPECT_TRUE(met_at_start(0.0, 1e-9));
  EXPECT_TRUE(met_at_start(-1e-9, 1e-9));
  EXPECT_TRUE(met_at_start(0.7e-9, 1e-9));
  EXPECT_FALSE(met_at_start(1.1e-9, 1e-9));
  EXPECT_FALSE(met_at_start(-2.0, 1e-9));
}

}  // namespace
}  // namespace openpost::events
