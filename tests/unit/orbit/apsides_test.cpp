// orbit::apsides, the apsides alone for a step that watches ALTA or ALTP, gives exactly what
// conic_elements gives: the same perigee and apogee radii, bit for bit, and the perigee's
// direction's z component, for an ellipse, a circle, a hyperbola and a rectilinear ellipse.

#include <gtest/gtest.h>

#include <cmath>

#include "openpost/orbit/conic.hpp"
#include "test_support.hpp"

namespace openpost::orbit {
namespace {

using test::kDeg;

constexpr double kMu = test::kEarthMu_m3_s2;

void expect_same_apsides(const test::State& s) {
  const ConicElements c = conic_elements(s.r, s.v, kMu);
  const Apsides a = apsides(s.r, s.v, kMu);
  EXPECT_EQ(a.perigee_radius_m, c.perigee_radius_m);
  EXPECT_EQ(a.apogee_radius_m, c.apogee_radius_m);
  EXPECT_EQ(a.sin_perigee_latitude, c.u_perigee_I.z());
  EXPECT_NEAR(std::asin(a.sin_perigee_latitude), c.perigee_latitude_rad, 1e-15);
}

TEST(Apsides, AreTheConicsForEveryKindOfConic) {
  const Mat3 C = test::general_attitude();
  expect_same_apsides(test::perifocal_state(7000e3, 0.1, 40.0 * kDeg, kMu, C));   // ellipse
  expect_same_apsides(test::perifocal_state(7000e3, 0.0, 200.0 * kDeg, kMu, C));  // circle: perigee at the node
  expect_same_apsides(test::perifocal_state(9000e3, 1.5, 30.0 * kDeg, kMu, C));   // hyperbola: no apogee
  expect_same_apsides({.r = Vec3(7000e3, 1000e3, 2000e3), .v = Vec3(700.0, 100.0, 200.0)});  // rectilinear
  const Apsides open = apsides(Vec3(9000e3, 0.0, 0.0), Vec3(0.0, 12000.0, 0.0), kMu);
  EXPECT_TRUE(std::isinf(open.apogee_radius_m));
}

}  // namespace
}  // namespace openpost::orbit
