// Two-body invariants over ten orbits with Shanks RK8 (issue 5, "Validation"): specific energy
// and angular momentum conserved to 1e-12 relative, and the position after each period back at
// the start. An Earth orbit in SI units: perigee 300 km above a 6378.137 km radius, e = 0.5
// (apogee 13 656 km altitude), inclined 51.6 deg; mu = 3.986004418e14 m^3/s^2 (WGS 84).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "openpost/integrators/shanks8.hpp"
#include "test_systems.hpp"

namespace openpost::integrators {
namespace {

TEST(Conservation, TwoBodyInvariantsOverTenOrbitsWithRk8) {
  constexpr double mu = 3.986004418e14;
  constexpr double e = 0.5;
  const double a = (6378137.0 + 300e3) / (1.0 - e);
  const double period = test::period(mu, a);  // 15 362 s
  // 256 steps per orbit: dt = 60.0 s. The largest relative energy error over ten orbits measures
  // 1.0e-13, that of the angular momentum 8e-15 (at 128 steps per orbit, dt = 120 s, the energy
  // error reaches 5e-11: too coarse for 1e-12).
  constexpr int steps_per_orbit = 256;
  const double dt = period / steps_per_orbit;
  const std::array<double, 6> x0 = test::periapsis_state(mu, a, e, 51.6 * std::numbers::pi / 180.0);
  const double energy0 = test::specific_energy(mu, x0);
  const std::array<double, 3> h0 = test::angular_momentum(x0);
  const double h0_norm = std::hypot(h0[0], h0[1], h0[2]);

  Shanks8 rk8(6);
  const test::TwoBody f{mu};
  std::array<double, 6> x = x0;
  double t = 0.0;
  double worst_energy = 0.0;
  double worst_momentum = 0.0;
  std::array<double, 2> return_error{};  // |r - r0| / a after the first and the tenth orbit
  for (int orbit = 1; orbit <= 10; ++orbit) {
    for (int i = 0; i < steps_per_orbit; ++i) {
      ASSERT_TRUE(rk8.step(f, t, x, dt).ok());
      t += dt;
      worst_energy = std::fmax(worst_energy, std::fabs(test::specific_energy(mu, x) / energy0 - 1.0));
      const std::array<double, 3> h = test::angular_momentum(x);
      worst_momentum = std::fmax(worst_momentum, std::hypot(h[0] - h0[0], h[1] - h0[1], h[2] - h0[2]) / h0_norm);
    }
    const double back = std::hypot(x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]) / a;
    if (orbit == 1) return_error[0] = back;
    if (orbit == 10) return_error[1] = back;
  }
  std::printf("[ measured ] RK8 dt = %.2f s, 10 orbits: |dE/E| <= %.2e, |dh|/|h| <= %.2e, "
              "|r - r0| / a after 1 orbit %.2e, after 10 orbits %.2e (a = %.0f m)\n",
              dt, worst_energy, worst_momentum, return_error[0], return_error[1], a);
  EXPECT_LT(worst_energy, 1e-12);    // the bound, at every step
  EXPECT_LT(worst_momentum, 1e-12);  // the bound, at every step
  // After one period the position is back at the start to 1e-12 a (13 um; measured 7e-14 a,
  // the unit orbit of order_test.cpp 3e-13 a). The along-track error grows faster than the
  // number of orbits (the energy error grows, and with it the period error): ten orbits get 100
  // times that (measured 8e-12 a).
  EXPECT_LT(return_error[0], 1e-12);
  EXPECT_LT(return_error[1], 1e-10);
}

}  // namespace
}  // namespace openpost::integrators
