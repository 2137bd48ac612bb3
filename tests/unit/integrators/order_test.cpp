// Measured order of accuracy by step halving (STYLE.md P6, after odeint's
// test/numeric/runge_kutta.cpp) and forward-backward reversibility (after Tudat's
// unitTestForwardsBackwardsIntegration.cpp), on the harmonic oscillator and a Kepler orbit of
// eccentricity 0.5 (mu = a = 1, period 2 pi).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>

#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/shanks8.hpp"
#include "test_systems.hpp"

namespace openpost::integrators {
namespace {

constexpr double kE = 0.5;  // eccentricity of the Kepler orbit

// The max-norm error at t = duration after `steps` equal steps from x0.
template <typename Stepper, typename F, std::size_t N>
double error_after(F f, const std::array<double, N>& x0, const std::array<double, N>& exact,
                   double duration, int steps) {
  Stepper stepper(N);
  std::array<double, N> x = x0;
  EXPECT_TRUE(test::integrate(stepper, f, 0.0, x, duration / steps, steps));
  return test::max_abs_diff(x, exact);
}

// Errors at steps, 2 steps and 4 steps; the two measured orders log2(e(h) / e(h/2)) are
// expected within `tolerance` of the method's order.
template <typename Stepper, typename F, std::size_t N>
void expect_order(std::string_view problem, F f, const std::array<double, N>& x0,
                  const std::array<double, N>& exact, double duration, int steps, double tolerance) {
  std::array<double, 3> err{};
  for (std::size_t i = 0; i < 3; ++i)
    err[i] = error_after<Stepper>(f, x0, exact, duration, steps << i);
  const double p1 = std::log2(err[0] / err[1]);
  const double p2 = std::log2(err[1] / err[2]);
  std::printf("[ measured ] %.*s %.*s: steps %d/%d/%d, errors %.3e %.3e %.3e, orders %.3f %.3f\n",
              static_cast<int>(Stepper::name.size()), Stepper::name.data(),
              static_cast<int>(problem.size()), problem.data(), steps, 2 * steps, 4 * steps, err[0],
              err[1], err[2], p1, p2);
  EXPECT_NEAR(p1, Stepper::order, tolerance) << problem;
  EXPECT_NEAR(p2, Stepper::order, tolerance) << problem;
}

const std::array<double, 2> kOscStart{1.0, 0.0};
constexpr double kOscT = 10.0;
const std::array<double, 2> kOscEnd{std::cos(kOscT), -std::sin(kOscT)};

// Half a Kepler period, periapsis to apoapsis (closed-form end state). After a whole period the
// O(h^p) term of the return-to-start error nearly cancels (for RK8 the apparent order is ~9
// at steps double precision can resolve: 8.75, 8.98 from 128 to 512 steps per orbit), so the
// half period shows the method's order more cleanly.
const std::array<double, 6> kPeri = test::periapsis_state(1.0, 1.0, kE, 0.0);
const std::array<double, 6> kApo = test::apoapsis_state(1.0, 1.0, kE, 0.0);
const double kHalfPeriod = std::numbers::pi;

TEST(Order, Rk4IsFourthOrder) {
  // Errors from 7e-6 down to 3e-8, far above round-off (1e-14): the ratio is 16 to 2 %
  // (measured orders 4.02-4.05); +-0.2 is the brief's bound.
  expect_order<Rk4>("oscillator", test::oscillator, kOscStart, kOscEnd, kOscT, 100, 0.2);
  expect_order<Rk4>("Kepler e=0.5", test::TwoBody{1.0}, kPeri, kApo, kHalfPeriod, 250, 0.2);
}

TEST(Order, Shanks8IsEighthOrder) {
  // Steps chosen so that the smallest error (~1e-12 oscillator, 1.6e-13 Kepler) stays two
  // decades above the round-off floor (~1e-14 for 128 to 160 steps) and the largest is in the
  // asymptotic range (the oscillator at h = 0.5 still shows 7.6; the Kepler orbit at 64 steps
  // per half orbit 8.2). +-0.3 is the brief's bound.
  expect_order<Shanks8>("oscillator", test::oscillator, kOscStart, kOscEnd, kOscT, 32, 0.3);
  expect_order<Shanks8>("Kepler e=0.5", test::TwoBody{1.0}, kPeri, kApo, kHalfPeriod, 32, 0.3);
}

// Integrate one period forward, then back with -dt: returns the round-trip error and the one-way
// error against the exact return to periapsis.
template <typename Stepper>
std::array<double, 2> round_trip(int steps) {
  Stepper stepper(6);
  test::TwoBody f{1.0};
  const double dt = 2.0 * std::numbers::pi / steps;
  std::array<double, 6> x = kPeri;
  EXPECT_TRUE(test::integrate(stepper, f, 0.0, x, dt, steps));
  const double one_way = test::max_abs_diff(x, kPeri);
  stepper.reset();
  EXPECT_TRUE(test::integrate(stepper, f, 2.0 * std::numbers::pi, x, -dt, steps));
  return {test::max_abs_diff(x, kPeri), one_way};
}

TEST(Reversibility, ForwardThenBackReturnsToTheStart) {
  // The backward leg retraces the orbit with the same |h|, so its truncation error is of the
  // one-way error's size; the two can add or cancel, and the flow of an e = 0.5 orbit magnifies
  // a state error along track. Bound: 4 x the one-way error, plus a round-off floor of
  // 2 x 1e-16 per step (512 and 4000 steps of values of size 1). Measured round-trip errors are
  // printed with the one-way errors.
  for (const int steps : {256, 512}) {
    const auto [trip, one_way] = round_trip<Shanks8>(steps);
    std::printf("[ measured ] RK8 %d steps/orbit: round trip %.3e, one way %.3e\n", steps, trip, one_way);
    EXPECT_LT(trip, 4.0 * one_way + 2e-16 * 2 * steps);
  }
  for (const int steps : {1000, 2000}) {
    const auto [trip, one_way] = round_trip<Rk4>(steps);
    std::printf("[ measured ] RK4 %d steps/orbit: round trip %.3e, one way %.3e\n", steps, trip, one_way);
    EXPECT_LT(trip, 4.0 * one_way + 2e-16 * 2 * steps);
  }
}

}  // namespace
}  // namespace openpost::integrators
