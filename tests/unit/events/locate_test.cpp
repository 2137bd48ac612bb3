// Locating a crossing inside a step (manual p. VI-3 and VI-4, Eq. VI-1) against closed forms: the time,
// the criterion there and the number of evaluations; failures become a diagnostic.

#include "openpost/events/crossing.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "openpost/events/criterion_tolerance.hpp"
#include "openpost/events/locate_failure.hpp"

namespace openpost::events {
namespace {

using ::testing::HasSubstr;

constexpr double kG0 = 9.80665;  // m/s^2, standard gravity

// Counts the calls of g, to check LocateResult::evaluations.
template <typename F>
struct Counted {
  F f;
  std::size_t calls = 0;
  double operator()(double t) {
    ++calls;
    return f(t);
  }
};
template <typename F>
Counted(F) -> Counted<F>;

LocateSettings with_tolerance(double tol) {
  LocateSettings s;
  s.criterion_tolerance = tol;
  return s;
}

TEST(LocateCrossing, FallingBodyReachesAltitudeAtTheClosedFormTime) {
  // In vacuum from rest, h(t) = h0 - g t^2 / 2 reaches h at t = sqrt(2 (h0 - h) / g).
  const double h0 = 1000.0;
  for (const double h : {0.0, 250.0, 999.0}) {
    const double t_exact = std::sqrt(2.0 * (h0 - h) / kG0);
    const double t0 = std::floor(t_exact * 2.0) / 2.0, t1 = t0 + 0.5;  // the 0.5 s step holding it
    Counted g{[&](double t) { return h0 - 0.5 * kG0 * t * t - h; }};
    // CRTOL 1e-8 m: at the crossing speed |h'| = g t >= 4.4 m/s the time is within
    // 1e-8 / 4.4 = 2.3e-9 s; the last secant step lands much closer.
    const LocateResult r = locate_crossing(g, t0, g.f(t0), t1, g.f(t1), with_tolerance(1e-8));
    ASSERT_TRUE(r.ok()) << h;
    EXPECT_EQ(r.status, LocateStatus::criterion_met);
    EXPECT_NEAR(r.t, t_exact, 1e-9) << h;
    EXPECT_LE(std::abs(r.g), 1e-8);
    EXPECT_EQ(r.evaluations, g.calls);
    // Secant then inverse quadratic: 3 calls; 5 for 999 m, where the step starts at the top (h' = 0).
    EXPECT_LE(r.evaluations, h == 999.0 ? 5u : 3u) << h;
  }
}

TEST(LocateCrossing, FallingBodyWithTheDefaultLengthTolerance) {
  // The default 1e-6 m at 140 m/s bounds the time error by 7.1e-9 s (this bracket: 3.7e-13 s).
  const double h0 = 1000.0, t_exact = std::sqrt(2.0 * h0 / kG0);  // 14.2801 s
  Counted g{[&](double t) { return h0 - 0.5 * kG0 * t * t; }};
  const double tol = default_criterion_tolerance(variable_id("ALTITO"));
  const LocateResult r = locate_crossing(g, 14.0, g.f(14.0), 14.5, g.f(14.5), with_tolerance(tol));
  ASSERT_TRUE(r.ok());
  EXPECT_LE(std::abs(r.g), tol);
  EXPECT_NEAR(r.t, t_exact, tol / (kG0 * t_exact));
  EXPECT_LE(r.evaluations, 3u);
}

TEST(LocateCrossing, LinearCriterionTakesOneEvaluation) {
  // TIME = 30 s inside a step from 29.7 s to 30.2 s: Eq. VI-1 is exact for a linear criterion.
  Counted g{[](double t) { return t - 30.0; }};
  const LocateResult r = locate_crossing(g, 29.7, g.f(29.7), 30.2, g.f(30.2), with_tolerance(1e-9));
  EXPECT_EQ(r.status, LocateStatus::criterion_met);
  EXPECT_NEAR(r.t, 30.0, 1e-14);  // one rounding of the secant formula at t = 30
  EXPECT_EQ(r.evaluations, 1u);
  EXPECT_EQ(g.calls, 1u);
}

TEST(LocateCrossing, BackwardStep) {
  Counted g{[&](double t) { return 1000.0 - 0.5 * kG0 * t * t; }};
  const LocateResult r = locate_crossing(g, 14.5, g.f(14.5), 14.0, g.f(14.0), with_tolerance(1e-8));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.t, std::sqrt(2000.0 / kG0), 1e-9);
}

TEST(LocateCrossing, SteepAndFlatExponential) {
  // g = exp(50 (t - 0.3)) - 1 on [0, 1]: flat (slope 3e-5) at t0, g(1) = 1.6e15. Plain regula
  // falsi would creep from t0; the safeguard converges. Root 0.3, slope 50 there: |g| <= 1e-12
  // puts t within 2e-14 of it, and the time tolerance stops it within 1e-12 s, whichever first.
  Counted g{[](double t) { return std::expm1(50.0 * (t - 0.3)); }};
  const LocateResult r = locate_crossing(g, 0.0, g.f(0.0), 1.0, g.f(1.0), with_tolerance(1e-12));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.t, 0.3, r.status == LocateStatus::criterion_met ? 2e-14 + 1e-16 : 1e-12);
  EXPECT_LE(r.evaluations, 30u);  // bisection alone: log2(1 / 2e-14) = 45
  EXPECT_EQ(r.evaluations, g.calls);
}

TEST(LocateCrossing, SteepArctangent) {
  // g = atan(1e4 (t - 0.7)): slope 1e4 at the root, flat (1e-4) a step away. |g| <= 1e-10 puts t
  // within 1e-14 of it, the time tolerance within 1e-12 s.
  Counted g{[](double t) { return std::atan(1e4 * (t - 0.7)); }};
  const LocateResult r = locate_crossing(g, 0.0, g.f(0.0), 1.0, g.f(1.0), with_tolerance(1e-10));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.t, 0.7, r.status == LocateStatus::criterion_met ? 1e-14 + 2e-16 : 1e-12);
  EXPECT_LE(r.evaluations, 30u);
}

TEST(LocateCrossing, NearTangentCrossing) {
  // g = (t - 1)^2 - 1e-8 on [1, 2]: the root 1 + 1e-4 has slope 2e-4; |g| <= 1e-14 puts t within
  // 1e-14 / 2e-4 = 5e-11 of it.
  Counted g{[](double t) { return (t - 1.0) * (t - 1.0) - 1e-8; }};
  const LocateResult r = locate_crossing(g, 1.0, g.f(1.0), 2.0, g.f(2.0), with_tolerance(1e-14));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.t, 1.0 + 1e-4, 5e-11);
  EXPECT_LE(r.evaluations, 30u);
}

TEST(LocateCrossing, TripleRootConvergesOnTheTimeBracket) {
  // g = (t - 0.4)^3: zero slope at the root. With no criterion tolerance the time tolerance
  // (1e-12 s for |t| <= 1 s) stops it, at the end past the crossing (g > 0, as at t1).
  Counted g{[](double t) { return (t - 0.4) * (t - 0.4) * (t - 0.4); }};
  const LocateResult r = locate_crossing(g, 0.0, g.f(0.0), 1.0, g.f(1.0), with_tolerance(0.0));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.t, 0.4, 1e-12 + 4.0 * std::numeric_limits<double>::epsilon());
  EXPECT_GE(r.g, 0.0);
  EXPECT_LE(r.evaluations, 50u);
}

TEST(LocateCrossing, JumpIsBracketedToTheTimeTolerance) {
  // A criterion that jumps at t = 101.3 s (inside a 10 s step): no time has |g| <= CRTOL, so the
  // bracket shrinks to 1e-12 x 110 s and the time past the jump is returned, where g = +1.
  Counted g{[](double t) { return t < 101.3 ? -1.0 : 1.0; }};
  const LocateResult r = locate_crossing(g, 100.0, -1.0, 110.0, 1.0, with_tolerance(1e-6));
  EXPECT_EQ(r.status, LocateStatus::time_converged);
  EXPECT_GE(r.t, 101.3);
  EXPECT_LE(r.t - 101.3, 1.1e-10 + 1e-13);
  EXPECT_EQ(r.g, 1.0);
  EXPECT_LE(r.evaluations, 45u);  // log2(10 s / 1.1e-10 s) = 37 halvings, and a few more
}

TEST(LocateCrossing, AnEndWithinToleranceNeedsNoEvaluation) {
  Counted g{[](double t) { return t - 5.0; }};
  LocateResult r = locate_crossing(g, 5.0 - 1e-10, -1e-10, 6.0, 1.0, with_tolerance(1e-9));
  EXPECT_EQ(r.t, 5.0 - 1e-10);  // already met at the start: the earlier time
  EXPECT_EQ(r.evaluations, 0u);
  r = locate_crossing(g, 4.0, -1.0, 5.0 + 1e-10, 1e-10, with_tolerance(1e-9));
  EXPECT_EQ(r.t, 5.0 + 1e-10);
  EXPECT_EQ(r.evaluations, 0u);
  // A step ending within tolerance without a sign change (crosses() holds): its end.
  r = locate_crossing(g, 4.0, -1.0, 5.0 - 1e-10, -1e-10, with_tolerance(1e-9));
  EXPECT_EQ(r.t, 5.0 - 1e-10);
  EXPECT_EQ(g.calls, 0u);
}

TEST(LocateCrossing, NoSignChangeIsACallersBug) {
  auto g = [](double t) { return t; };
  EXPECT_THROW((void)locate_crossing(g, 1.0, 1.0, 2.0, 2.0, with_tolerance(1e-9)), std::invalid_argument);
}

TEST(LocateCrossing, EvaluationLimitIsAFailureResult) {
  Counted g{[](double t) { return std::expm1(50.0 * (t - 0.3)); }};
  LocateSettings s = with_tolerance(1e-12);
  s.max_evaluations = 2;
  const LocateResult r = locate_crossing(g, 0.0, g.f(0.0), 1.0, g.f(1.0), s);
  EXPECT_EQ(r.status, LocateStatus::too_many_evaluations);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.evaluations, 2u);
  EXPECT_EQ(g.calls, 2u);
  EXPECT_EQ(r.g, g.f(r.t));  // the best point found

  EventSpec e{3.0, EventKind::primary, variable_id("ALTITO"), {30000.0 * kFoot_m}, 1e-6, CrossingDirection::either,
              SourceLoc{"drop.deck", 12, 3}};
  const Diagnostic d = locate_failure_diagnostic(r, e, e.values[0], 2.0, UnitSystem::english);
  EXPECT_EQ(d.id, "EVENT_NOT_LOCATED");
  EXPECT_EQ(d.loc.line, 12u);
  EXPECT_EQ(d.key_path, "$GENDAT (event 3) / CRITR");
  EXPECT_THAT(d.message, HasSubstr("event 3 (ALTITO = 30000 ft)"));
  EXPECT_THAT(d.message, HasSubstr("in the phase of event 2"));
  EXPECT_THAT(d.message, HasSubstr(fmt::format("near t = {} s, after 2 evaluations", r.t)));
}

TEST(LocateCrossing, NonFiniteCriterionIsAFailureResult) {
  // The callable returns a NaN when it cannot evaluate (e.g. the re-integration failed).
  Counted g{[](double t) { return t > 0.2 ? std::numeric_limits<double>::quiet_NaN() : t - 0.5; }};
  const LocateResult r = locate_crossing(g, 0.0, -0.5, 1.0, 0.5, with_tolerance(1e-9));
  EXPECT_EQ(r.status, LocateStatus::not_finite);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.evaluations, 1u);

  const EventSpec e{7.0, EventKind::roving, variable_id("TIME"), {0.5}, 1e-9, CrossingDirection::either, {}};
  const Diagnostic d = locate_failure_diagnostic(r, e, 0.5, 4.0, UnitSystem::metric);
  EXPECT_EQ(d.id, "EVENT_CRITERION_NOT_FINITE");
  EXPECT_THAT(d.message, HasSubstr("event 7 (TIME = 0.5 s)"));
  EXPECT_THAT(d.message, HasSubstr("phase of event 4"));
}

}  // namespace
}  // namespace openpost::events
