// Two-body motion through the whole engine (deck -> initial state -> phases -> RK4/RK8): the
// invariants of the Kepler problem and the integrators' orders (STYLE.md P6).
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "fly_deck.hpp"
#include "openpost/core/linear_algebra.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

// The 'SPHERE' preset (r = 6371007.1809 m) with point-mass gravity and no air: a Kepler orbit with
// perigee 500 km and apogee 5000 km above the sphere (a = 9121.0 km, e = 0.2467).
constexpr double kMu = 3.986004418e14;  // the SPHERE preset's MU (src/planet/presets.cpp)
constexpr double kRadius = 6371007.1809;
const double kA = kRadius + 0.5 * (500e3 + 5000e3);
const double kPeriod = 2.0 * std::numbers::pi * std::sqrt(kA * kA * kA / kMu);

std::string orbit_deck(std::string_view integrator, double dt, double duration) {
  return fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 500000.0, ALTA = 5000000.0, INC = 30.0, LAN = 40.0, ARGP = 50.0, TRUAN = 0.0,
  INTEG = '{}', DT = {:.17g}, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = {:.17g} $END
)",
                     integrator, dt, duration);
}

struct Invariants {
  Vec3 r, v;
  double energy, h;
};
Invariants invariants(const FlightResult& result, std::size_t k) {
  Invariants i;
  i.r = Vec3(at_event(result, k, "XI"), at_event(result, k, "YI"), at_event(result, k, "ZI"));
  i.v = Vec3(at_event(result, k, "VXI"), at_event(result, k, "VYI"), at_event(result, k, "VZI"));
  i.energy = 0.5 * i.v.squaredNorm() - kMu / i.r.norm();
  i.h = i.r.cross(i.v).norm();
  return i;
}

TEST(TwoBody, Rk8ConservesEnergyAndAngularMomentumOverTenOrbits) {
  // 867 steps of 10 s per orbit, 8670 in all. Shanks' local error at this step is far below
  // rounding, so what is left is the rounding of the steps: measured 1.3e-15 (energy) and
  // 1.4e-15 (angular momentum), against the issue's 1e-12.
  const FlightResult result = fly_text(orbit_deck("RK8", 10.0, 10.0 * kPeriod));
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const Invariants start = invariants(result, 0), end = invariants(result, 1);
  EXPECT_NEAR(end.energy / start.energy - 1.0, 0.0, 1e-12);
  EXPECT_NEAR(end.h / start.h - 1.0, 0.0, 1e-12);
  EXPECT_NEAR(at_event(result, 1, "TIME"), 10.0 * kPeriod, 1e-9);
}

TEST(TwoBody, OnePeriodReturnsToTheStart) {
  const FlightResult result = fly_text(orbit_deck("RK8", 10.0, kPeriod));
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  const Invariants start = invariants(result, 0), end = invariants(result, 1);
  // The orbit closes: what is left is the integration error over 867 steps of 10 s (measured
  // 0.25 um and 2.3e-10 m/s).
  EXPECT_LT((end.r - start.r).norm(), 1e-5);
  EXPECT_LT((end.v - start.v).norm(), 1e-8);
}

// The error after one period at step h and h/2 (steps dividing the period exactly): the ratio
// is 2^p for a method of order p.
double order_of(std::string_view integrator, double steps) {
  const auto error = [&](double n) {
    const FlightResult result = fly_text(orbit_deck(integrator, kPeriod / n, kPeriod));
    EXPECT_EQ(result.end, FlightEnd::final_event) << result.reason;
    const Invariants start = invariants(result, 0), end = invariants(result, 1);
    return (end.r - start.r).norm();
  };
  return std::log2(error(steps) / error(2.0 * steps));
}

TEST(TwoBody, MeasuredOrderOfRk4IsFour) {
  // 800 and 1600 steps per orbit: errors of 2.0 cm and 1.2 mm, order 4.05 (200/400 still
  // reads 4.19, before the asymptotic range).
  EXPECT_NEAR(order_of("RK4", 800.0), 4.0, 0.1);
}

TEST(TwoBody, MeasuredOrderOfRk8IsEight) {
  // 40 and 80 steps per orbit: errors of 5.1 cm and 0.18 mm (order 8.13), well above rounding
  // (~1e-8 m).
  EXPECT_NEAR(order_of("RK8", 40.0), 8.0, 0.3);
}

}  // namespace
}  // namespace openpost::sim
