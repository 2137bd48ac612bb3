// Angles in [0, 2 pi) never print as 360 deg (issue 18): an angle that is 0 up to rounding, which
// atan2 and fmod leave a few ulps below 2 pi, reads 0 (math::wrap_two_pi, docs/orbit.md).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "openpost/math/angles.hpp"
#include "openpost/orbit/conic.hpp"
#include "test_support.hpp"

namespace openpost::orbit {
namespace {

using math::kTwoPi;
using math::wrap_two_pi;
using test::kDeg;

// The printout's format (src/app/run_trajectory.cpp: {:>18.10g} of the value in degrees).
std::string printed_deg(double rad) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", rad / kDeg);
  return text;
}

TEST(AngleWrap, RoundingBelowTwoPiIsZero) {
  // -1e-15 + 2 pi is 2 pi - 1e-15 (not 2 pi): before the fix it printed "360".
  EXPECT_EQ(printed_deg(std::fmod(-1e-15, kTwoPi) + kTwoPi), "360");
  EXPECT_EQ(wrap_two_pi(-1e-15), 0.0);
  EXPECT_EQ(wrap_two_pi(-1e-17), 0.0);                          // rounds to 2 pi itself
  EXPECT_EQ(wrap_two_pi(std::nextafter(kTwoPi, 0.0)), 0.0);     // 1 ulp below
  EXPECT_EQ(wrap_two_pi(kTwoPi), 0.0);
  EXPECT_EQ(wrap_two_pi(-5e-14), 0.0);                          // 56 ulps: inside the band
  // Beyond the band (64 ulps = 2^-44 = 5.68e-14 rad) the value is kept: 2 pi - 1e-13, and
  // 2 pi - 2e-9, which prints 359.9999999 (hand: 2e-9 rad = 1.146e-7 deg).
  EXPECT_EQ(wrap_two_pi(-1e-13), -1e-13 + kTwoPi);
  EXPECT_DOUBLE_EQ(wrap_two_pi(-2e-9), kTwoPi - 2e-9);
  EXPECT_EQ(printed_deg(wrap_two_pi(-2e-9)), "359.9999999");
  EXPECT_EQ(wrap_two_pi(0.0), 0.0);
  EXPECT_EQ(wrap_two_pi(1e-15), 1e-15);
  EXPECT_DOUBLE_EQ(wrap_two_pi(-90.0 * kDeg), 270.0 * kDeg);
  EXPECT_TRUE(std::isnan(wrap_two_pi(std::nan(""))));
}

TEST(AngleWrap, NodeJustBelowTheXAxisHasLanZero) {
  // Hand-built state: r = R (1, -d, 0) in the equator, V = V (0, cos i, sin i). Then
  // h = r x V = R V (-d sin i, -sin i, cos i), the node z x h / |z x h| = (1, -d, 0) / |...|,
  // Omega = atan2(-d, 1) = -d: the ascending node 1e-15 rad below the x axis, 0 up to rounding.
  const double R = 7000e3, V = 7546.0, i = 51.6 * kDeg, d = 1e-15;
  const Vec3 r(R, -d * R, 0.0);
  const Vec3 v(0.0, V * std::cos(i), V * std::sin(i));
  const ConicElements c = conic_elements(r, v, test::kEarthMu_m3_s2);
  ASSERT_FALSE(c.equatorial || c.rectilinear);
  EXPECT_EQ(c.lan_rad, 0.0);
  EXPECT_EQ(printed_deg(c.lan_rad), "0");
  // The vehicle sits at the node: the argument of the vehicle is 0 too (to rounding), not 2 pi.
  EXPECT_LT(c.arg_vehicle_rad, 1e-15);
  // Every [0, 2 pi) output of the block stays below the band.
  for (const double a : {c.lan_rad, c.arg_vehicle_rad, c.arg_perigee_rad, c.true_anomaly_rad,
                         c.eccentric_anomaly_rad, c.mean_anomaly_rad, c.perigee_longitude_rad}) {
    EXPECT_GE(a, 0.0);
    EXPECT_LE(a, kTwoPi - math::kWrapToZeroRad);
    EXPECT_NE(printed_deg(a), "360");
  }
  // 0.1 deg below the axis: Omega = 359.9 deg, untouched.
  const Vec3 r2 = R * Vec3(std::cos(-0.1 * kDeg), std::sin(-0.1 * kDeg), 0.0);
  const Vec3 v2 = V * Vec3(-std::sin(-0.1 * kDeg) * std::cos(i), std::cos(-0.1 * kDeg) * std::cos(i), std::sin(i));
  EXPECT_NEAR(conic_elements(r2, v2, test::kEarthMu_m3_s2).lan_rad, 359.9 * kDeg, 1e-14);
}

TEST(AngleWrap, PerigeeAtTheNodeHasArgumentOfPerigeeZero) {
  // omega = rho - theta (VII-1) with the perigee at the node: rho and theta are equal up to
  // rounding, and their difference wraps to 0 (seen as 2 pi - 6e-15 before the fix).
  for (const double theta_deg : {22.0, 198.0, 220.0, 242.0, 264.0}) {
    const Mat3 C = Eigen::AngleAxisd(0.0, Vec3::UnitZ()).toRotationMatrix() *
                   Eigen::AngleAxisd(1.0 * kDeg, Vec3::UnitX()).toRotationMatrix();
    const test::State s = test::perifocal_state(7875e3, 0.125, theta_deg * kDeg, test::kEarthMu_m3_s2, C);
    const ConicElements c = conic_elements(s.r, s.v, test::kEarthMu_m3_s2);
    SCOPED_TRACE(theta_deg);
    EXPECT_LT(test::angle_distance(c.arg_perigee_rad, 0.0), 1e-13);
    EXPECT_NE(printed_deg(c.arg_perigee_rad), "360");
    EXPECT_NE(printed_deg(c.perigee_longitude_rad), "360");
  }
}

}  // namespace
}  // namespace openpost::orbit
