// The default criterion tolerances (docs/events.md, section 4): each is reachable (well above the
// rounding of a typical value of its dimension) and implies an event-time error far below what
// a NESC check case resolves.

#include "openpost/events/criterion_tolerance.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace openpost::events {
namespace {

// 10 ulps of a large value of the quantity in a trajectory: a criterion computed in a few
// operations carries a few ulps of rounding, which a smaller tolerance could not get below.
double reachable_floor(double magnitude) {
  return 10.0 * (std::nextafter(magnitude, 2.0 * magnitude) - magnitude);
}

TEST(DefaultCriterionTolerance, ByVariable) {
  EXPECT_EQ(default_criterion_tolerance(variable_id("TIME")), 1e-9);
  EXPECT_EQ(default_criterion_tolerance(variable_id("TDURP")), 1e-9);
  EXPECT_EQ(default_criterion_tolerance(variable_id("ALTITO")), 1e-6);
  EXPECT_EQ(default_criterion_tolerance(variable_id("VELI")), 1e-8);
  EXPECT_EQ(default_criterion_tolerance(variable_id("GDLAT")), 1e-10);
  EXPECT_EQ(default_criterion_tolerance(variable_id("MACH")), 1e-10);
  EXPECT_EQ(default_criterion_tolerance(variable_id("WPROP")), 1e-5);
}

TEST(DefaultCriterionTolerance, AboveRoundingOfTypicalValues) {
  struct Case {
    Dimension dimension;
    double magnitude;  // SI
  };
  for (const Case c : {Case{Dimension::time, 1e5}, Case{Dimension::length, 4.2e7},  // a day; GEO radius
                       Case{Dimension::speed, 1.2e4}, Case{Dimension::angle, 2.0 * 3.14159},
                       Case{Dimension::force, 3.5e7},  // Saturn V lift-off weight
                       Case{Dimension::mass, 3.0e6}, Case{Dimension::pressure, 1.0e5},
                       Case{Dimension::dimensionless, 40.0}, Case{Dimension::specific_energy, 6.3e7}}) {
    EXPECT_GT(default_criterion_tolerance(c.dimension), reachable_floor(c.magnitude)) << dimension_name(c.dimension);
  }
}

TEST(DefaultCriterionTolerance, EventTimeErrorBelowAMicrosecond) {
  // tolerance / rate at the slowest rate at which such a criterion is usually used: a vertical
  // speed of 10 m/s, an acceleration of 1 m/s^2, a latitude rate of 1e-4 rad/s (a slow orbit),
  // a weight flow of 100 N/s.
  EXPECT_LE(default_criterion_tolerance(Dimension::length) / 10.0, 1e-6);
  EXPECT_LE(default_criterion_tolerance(Dimension::speed) / 1.0, 1e-6);
  EXPECT_LE(default_criterion_tolerance(Dimension::angle) / 1e-4, 1e-6);
  EXPECT_LE(default_criterion_tolerance(Dimension::force) / 100.0, 1e-6);
}

TEST(DefaultCriterionTolerance, EveryDimensionHasOne) {
  for (std::size_t i = 0; i < kDimensionCount; ++i) {
    const double tol = default_criterion_tolerance(static_cast<Dimension>(i));
    EXPECT_GT(tol, 0.0) << i;
    EXPECT_TRUE(std::isfinite(tol)) << i;
  }
}

}  // namespace
}  // namespace openpost::events
