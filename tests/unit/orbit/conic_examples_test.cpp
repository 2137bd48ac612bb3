// The conic of published worked examples (Eq. VII-1): Vallado, "Fundamentals of Astrodynamics and
// Applications", Example 2-5 (RV2COE); Curtis, "Orbital Mechanics for Engineering
// Students", Examples 4.3 (state to elements) and 4.7 (elements to state, a hyperbola).
//
// Each case is checked twice:
//  - against the book's printed numbers, to half a unit of the last printed digit unless noted;
//  - against 20-digit values from an independent derivation, tools/refgen-style, in
//    tools/refgen/conic_reference.py (mpmath at 40 digits, the textbooks' own algorithms:
//    RV2COE with acos and quadrant checks on the eccentricity vector; Curtis's perifocal COE2RV;
//    times by quadrature of dt = r^2/h dtheta; the asymptote as cos(theta_max) e + sin(theta_max)
//    h x e). Tolerance 1e-12 relative (angles 1e-12 rad): the double inputs differ from the decimal
//    ones by 1e-16 relative and these orbits are well conditioned (e far from 0 and 1, i far from
//    0 and pi), so only a few hundred ulps of rounding separate the two; measured below 1e-14.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "openpost/orbit/conic.hpp"
#include "test_support.hpp"

namespace openpost::orbit {
namespace {

using test::angle_between;
using test::angle_distance;
using test::kDeg;

constexpr double kRel = 1e-12;
constexpr double kAngle = 1e-12;  // rad

void expect_rel(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

// Vallado Example 2-5: r = (6524.834, 6862.875, 6448.296) km, v = (4.901327, 5.533756, -1.976341)
// km/s, mu = 398600.4418 km^3/s^2.
ConicElements vallado_2_5() {
  return conic_elements(Vec3(6524834.0, 6862875.0, 6448296.0), Vec3(4901.327, 5533.756, -1976.341),
                        test::kEarthMu_m3_s2);
}

TEST(ConicExamples, Vallado2_5Printed) {
  const ConicElements c = vallado_2_5();
  EXPECT_EQ(c.type, ConicType::elliptic);
  // Vallado prints p = 11067.790 km, a = 36127.343 km and i = 87.870 deg; exact arithmetic on his
  // printed inputs gives 11067.798 km, 36127.338 km and 87.8691 deg (conic_reference.py; the book
  // rounds along the way), so these three are checked to 0.01 km and 0.001 deg; e, Omega, omega
  // and nu agree to every printed digit.
  EXPECT_NEAR(c.semilatus_rectum_m, 11067.790e3, 10.0);
  EXPECT_NEAR(c.semimajor_axis_m, 36127.343e3, 10.0);
  EXPECT_NEAR(c.eccentricity, 0.832853, 0.5e-6);
  EXPECT_NEAR(c.inclination_rad / kDeg, 87.870, 1e-3);
  EXPECT_NEAR(c.lan_rad / kDeg, 227.898, 0.5e-3);
  EXPECT_NEAR(c.arg_perigee_rad / kDeg, 53.38, 0.5e-2);
  EXPECT_NEAR(c.true_anomaly_rad / kDeg, 92.335, 0.5e-3);
}

TEST(ConicExamples, Vallado2_5Independent) {
  const ConicElements c = vallado_2_5();
  expect_rel(c.energy_m2_s2, -5516604.1571643672889, kRel);
  expect_rel(c.semimajor_axis_m, 36127337.619678672091, kRel);
  expect_rel(c.angular_momentum_m2_s, 66420097178.025177387, kRel);
  expect_rel(c.semilatus_rectum_m, 11067798.342661817222, kRel);
  expect_rel(c.eccentricity, 0.83285339848752141487, kRel);
  EXPECT_NEAR(c.inclination_rad, 1.5336055626394494249, kAngle);
  EXPECT_NEAR(c.lan_rad, 3.9775750028016948666, kAngle);
  EXPECT_NEAR(c.arg_perigee_rad, 0.93174281024085574699, kAngle);
  EXPECT_NEAR(c.true_anomaly_rad, 1.6115525008444035572, kAngle);
  EXPECT_NEAR(c.arg_vehicle_rad, 2.5432953110852593042, kAngle);
  expect_rel(c.period_s, 68338.417396843077891, kRel);
  expect_rel(c.time_since_perigee_s, 1443.6000472996871185, kRel);  // by quadrature
  expect_rel(c.time_to_perigee_s, 68338.417396843077891 - 1443.6000472996871185, kRel);
  expect_rel(c.perigee_radius_m, 6038561.7048232076201, kRel);
  expect_rel(c.apogee_radius_m, 66216113.534534136561, kRel);
  expect_rel(c.perigee_speed_m_s, 10999.324081589354906, kRel);
  expect_rel(c.apogee_speed_m_s, 1003.0805740869200343, kRel);
  const Vec3 u_p(-0.3777365848420827844, -0.46253830532516328657, 0.80210559690028719965);
  EXPECT_LT(angle_between(c.u_perigee_I, u_p), kAngle);
  EXPECT_NEAR(c.perigee_latitude_rad, std::asin(0.80210559690028719965), kAngle);
  EXPECT_NEAR(c.perigee_longitude_rad, std::atan2(u_p.y(), u_p.x()) + 2.0 * test::kPi, kAngle);
  // Closed orbit: no asymptote.
  EXPECT_TRUE(std::isnan(c.hyperbolic_excess_speed_m_s));
  EXPECT_TRUE(std::isnan(c.max_true_anomaly_rad));
  EXPECT_TRUE(std::isnan(c.asymptote_declination_rad));
  EXPECT_TRUE(std::isnan(c.asymptote_right_ascension_rad));
}

// Curtis Example 4.3: r = (-6045, -3490, 2500) km, v = (-3.457, 6.618, 2.533) km/s, mu = 398600.
ConicElements curtis_4_3() {
  return conic_elements(Vec3(-6045e3, -3490e3, 2500e3), Vec3(-3457.0, 6618.0, 2533.0), 398600e9);
}

TEST(ConicExamples, Curtis4_3Printed) {
  // Curtis prints h = 58 310 km^2/s (4 significant figures: +-5 km^2/s), i = 153.2 deg,
  // Omega = 255.3 deg, e = 0.1712, omega = 20.07 deg, theta = 28.45 deg.
  const ConicElements c = curtis_4_3();
  EXPECT_NEAR(c.angular_momentum_m2_s, 58310e6, 5e6);
  EXPECT_NEAR(c.inclination_rad / kDeg, 153.2, 0.05);
  EXPECT_NEAR(c.lan_rad / kDeg, 255.3, 0.05);
  EXPECT_NEAR(c.eccentricity, 0.1712, 0.5e-4);
  EXPECT_NEAR(c.arg_perigee_rad / kDeg, 20.07, 0.5e-2);
  EXPECT_NEAR(c.true_anomaly_rad / kDeg, 28.45, 0.5e-2);
}

TEST(ConicExamples, Curtis4_3Independent) {
  const ConicElements c = curtis_4_3();
  expect_rel(c.energy_m2_s2, -22678407.247311476638, kRel);
  expect_rel(c.angular_momentum_m2_s, 58311669931.856050387, kRel);
  expect_rel(c.eccentricity, 0.17121234628445355672, kRel);
  EXPECT_NEAR(c.inclination_rad, 2.6747036137846093727, kAngle);
  EXPECT_NEAR(c.lan_rad, 4.4554640412232870992, kAngle);
  EXPECT_NEAR(c.arg_perigee_rad, 0.35025820088546496042, kAngle);
  EXPECT_NEAR(c.true_anomaly_rad, 0.49646987174893054076, kAngle);
  EXPECT_NEAR(c.arg_vehicle_rad, 0.84672807263439550118, kAngle);
  expect_rel(c.time_since_perigee_s, 457.10704101522961207, kRel);
  expect_rel(c.period_s, 8198.8576168292046843, kRel);
  expect_rel(c.perigee_speed_m_s, 8006.0345000331151428, kRel);
  expect_rel(c.apogee_speed_m_s, 5665.3283837879221126, kRel);
}

// Curtis Example 4.7: h = 80 000 km^2/s, e = 1.4, i = 30 deg, Omega = 40 deg, omega = 60 deg,
// theta = 30 deg (mu = 398600 km^3/s^2); the state below is conic_reference.py's 20-digit
// COE2RV of those elements (Curtis prints r = (-4040, 4815, 3629) km, v = (-10.39, -4.772,
// 1.744) km/s).
const Vec3 kCurtis47_r(-4039895.9232017397465, 4814560.4801823758732, 3628624.7021718842411);
const Vec3 kCurtis47_v(-10385.987618194681988, -4771.9216373408555927, 1743.875);

TEST(ConicExamples, Curtis4_7PrintedState) {
  // From Curtis's printed state (4 significant figures): the elements he started from, to what
  // those digits carry. The last digit of V_X = -10.39 km/s (+-0.005) moves V^2/2 by 0.44% of E
  // and so e by ~0.0015 (d(e^2) = (e^2 - 1)(dE/E + 2 dh/h)): e to 0.003, h to 0.1%, angles to
  // 0.05-0.1 deg.
  const ConicElements c =
      conic_elements(Vec3(-4040e3, 4815e3, 3629e3), Vec3(-10390.0, -4772.0, 1744.0), 398600e9);
  EXPECT_EQ(c.type, ConicType::hyperbolic);
  EXPECT_NEAR(c.angular_momentum_m2_s, 80000e6, 80e6);
  EXPECT_NEAR(c.eccentricity, 1.4, 3e-3);
  EXPECT_NEAR(c.inclination_rad / kDeg, 30.0, 0.05);
  EXPECT_NEAR(c.lan_rad / kDeg, 40.0, 0.05);
  EXPECT_NEAR(c.arg_perigee_rad / kDeg, 60.0, 0.1);
  EXPECT_NEAR(c.true_anomaly_rad / kDeg, 30.0, 0.1);
}

TEST(ConicExamples, Curtis4_7Hyperbola) {
  const ConicElements c = conic_elements(kCurtis47_r, kCurtis47_v, 398600e9);
  ASSERT_EQ(c.type, ConicType::hyperbolic);
  EXPECT_FALSE(c.circular || c.equatorial || c.rectilinear);
  expect_rel(c.angular_momentum_m2_s, 80000e6, kRel);
  expect_rel(c.eccentricity, 1.4, kRel);
  EXPECT_NEAR(c.inclination_rad, 30.0 * kDeg, kAngle);
  EXPECT_NEAR(c.lan_rad, 40.0 * kDeg, kAngle);
  EXPECT_NEAR(c.arg_perigee_rad, 60.0 * kDeg, kAngle);
  EXPECT_NEAR(c.true_anomaly_rad, 30.0 * kDeg, kAngle);
  EXPECT_NEAR(c.arg_vehicle_rad, 90.0 * kDeg, kAngle);
  expect_rel(c.energy_m2_s2, 11916147.0, kRel);
  expect_rel(c.semimajor_axis_m, -16725204.883759826058, kRel);
  expect_rel(c.perigee_radius_m, 6690081.9535039304231, kRel);
  expect_rel(c.time_since_perigee_s, 309.51383477531713594, kRel);  // by quadrature
  EXPECT_GT(c.eccentric_anomaly_rad, 0.0);                          // after perigee
  // Open orbit: V_inf^2 = 2E, theta_max = cos^-1(-1/e), no apogee, period or next perigee.
  expect_rel(c.hyperbolic_excess_speed_m_s, 4881.8330573668739497, kRel);
  expect_rel(c.hyperbolic_excess_speed_m_s * c.hyperbolic_excess_speed_m_s, 2.0 * c.energy_m2_s2,
             kRel);
  EXPECT_NEAR(c.max_true_anomaly_rad, 2.3663992802794319313, kAngle);
  EXPECT_NEAR(std::cos(c.max_true_anomaly_rad), -1.0 / 1.4, kAngle);
  EXPECT_EQ(c.apogee_radius_m, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(c.apogee_speed_m_s));
  EXPECT_TRUE(std::isnan(c.period_s));
  EXPECT_TRUE(std::isnan(c.time_to_perigee_s));
  // The outgoing asymptote is the direction of the velocity far out (conic_reference.py: at
  // theta_max - 1e-25 the two agree to 40 digits).
  EXPECT_NEAR(c.asymptote_declination_rad, -0.1347385487412995284, kAngle);
  EXPECT_NEAR(c.asymptote_right_ascension_rad, 4.076733672279111769, kAngle);
  const Vec3 v_far(-0.58832390385818068142, -0.79738955581223892361, -0.13433123400992965254);
  EXPECT_NEAR(c.asymptote_declination_rad, std::asin(v_far.z()), kAngle);
  EXPECT_NEAR(angle_distance(c.asymptote_right_ascension_rad, std::atan2(v_far.y(), v_far.x())),
              0.0, kAngle);
}

}  // namespace
}  // namespace openpost::orbit
