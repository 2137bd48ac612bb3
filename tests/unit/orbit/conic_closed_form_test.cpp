// Closed forms of the conic (Eq. VII-1): the circular orbit, Kepler's equation and Kepler's second
// law for ellipses and hyperbolae, Barker's equation for the parabola, vis-viva and the apsis
// speeds, and the velocity to circularize. States are built in the perifocal frame
// (test_support.hpp), independently of state_from_orbit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "openpost/orbit/conic.hpp"
#include "test_support.hpp"

namespace openpost::orbit {
namespace {

using test::angle_between;
using test::angle_distance;
using test::kDeg;
using test::kPi;

constexpr double kMu = test::kEarthMu_m3_s2;
constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(ConicClosedForm, CircularOrbit) {
  // r = 7000 km, V = sqrt(mu/r) along h x r: a = r, e = 0, P = 2 pi sqrt(a^3/mu), V_p = V_a = V.
  // The state carries ~1e-16 relative rounding, so e ~ 1e-16 (below kCircularEccentricity) and
  // the radii and speeds agree with the closed forms to a few ulps (tolerance 1e-14).
  const double r = 7000e3;
  const double v = std::sqrt(kMu / r);
  const Mat3 C = test::general_attitude();
  const ConicElements c = conic_elements(C * Vec3(r, 0.0, 0.0), C * Vec3(0.0, v, 0.0), kMu);
  EXPECT_EQ(c.type, ConicType::elliptic);
  EXPECT_TRUE(c.circular);
  EXPECT_LT(c.eccentricity, 1e-15);
  EXPECT_NEAR(c.semimajor_axis_m, r, 1e-14 * r);
  EXPECT_NEAR(c.period_s, 2.0 * kPi * std::sqrt(r * r * r / kMu), 1e-14 * c.period_s);
  EXPECT_NEAR(c.perigee_radius_m, r, 1e-14 * r);
  EXPECT_NEAR(c.apogee_radius_m, r, 1e-14 * r);
  EXPECT_NEAR(c.perigee_speed_m_s, v, 1e-14 * v);
  EXPECT_NEAR(c.apogee_speed_m_s, v, 1e-14 * v);
  EXPECT_NEAR(c.circular_speed_m_s, v, 1e-14 * v);
  EXPECT_NEAR(c.dv_circularize_m_s, 0.0, 1e-14 * v);
  EXPECT_NEAR(c.energy_m2_s2, -kMu / (2.0 * r), 1e-14 * kMu / r);
  // Convention: perigee at the node, so the anomalies equal the argument of vehicle and the time
  // since perigee is the time since the node, rho / n.
  EXPECT_EQ(c.arg_perigee_rad, 0.0);
  EXPECT_EQ(c.true_anomaly_rad, c.arg_vehicle_rad);
  EXPECT_NEAR(c.eccentric_anomaly_rad, c.arg_vehicle_rad, 1e-15);
  EXPECT_NEAR(c.mean_anomaly_rad, c.arg_vehicle_rad, 1e-15);
  EXPECT_NEAR(c.time_since_perigee_s, c.arg_vehicle_rad / (2.0 * kPi) * c.period_s,
              1e-12 * c.period_s);
}

TEST(ConicClosedForm, EllipseKeplerEquationAndSecondLaw) {
  // Over a grid of e and theta: the elements of the construction; E from the textbook relation
  // cos E = (e + cos theta)/(1 + e cos theta) with the quadrant of theta; M = E - e sin E; the time
  // since perigee against the quadrature of dt = r^2/h dtheta (good to ~1e-14); TSP + TTP = P.
  // Tolerances follow the conditioning: the energy V^2/2 - mu/r cancels by a factor ~ 2a/r, so
  // a, r_a, P and TSP carry ~ eps (a/r) relative (8 eps (a/r) allowed); angles fixed by the
  // eccentricity vector carry ~ eps/e (4 eps/e allowed); both times the input's own rounding.
  const Mat3 C = test::general_attitude();
  const double p = 8000e3;
  double worst_tsp = 0.0;
  for (const double e : {0.001, 0.1, 0.5, 0.9, 0.99}) {
    for (const double theta_deg : {0.0, 1.0, 45.0, 90.0, 179.0, 180.0, 181.0, 270.0, 359.0}) {
      const double theta = theta_deg * kDeg;
      const test::State s = test::perifocal_state(p, e, theta, kMu, C);
      const ConicElements c = conic_elements(s.r, s.v, kMu);
      SCOPED_TRACE(testing::Message() << "e = " << e << ", theta = " << theta_deg << " deg");
      ASSERT_EQ(c.type, ConicType::elliptic);
      const double a = p / (1.0 - e * e);
      // The construction itself rounds: e + cos theta cancels near apogee by up to 1/(1 - e).
      const double input = 1.0 / (1.0 - e);
      const double rel = 8.0 * kEps * (a / s.r.norm() + input);
      const double angle_tol = 4.0 * kEps * input / e + 1e-15;
      EXPECT_NEAR(c.eccentricity, e, 8.0 * kEps * input);
      EXPECT_NEAR(c.semimajor_axis_m, a, rel * a);
      EXPECT_NEAR(c.semilatus_rectum_m, p, 8.0 * kEps * input * p);
      EXPECT_NEAR(angle_distance(c.true_anomaly_rad, theta), 0.0, angle_tol);
      EXPECT_LT(angle_between(c.u_perigee_I, C.col(0)), angle_tol);
      EXPECT_NEAR(c.perigee_radius_m, a * (1.0 - e), 1e-15 * a);
      EXPECT_NEAR(c.apogee_radius_m, a * (1.0 + e), 2.0 * rel * a);

      double E = std::acos((e + std::cos(theta)) / (1.0 + e * std::cos(theta)));
      if (std::sin(theta) < 0.0) E = 2.0 * kPi - E;
      // acos loses accuracy near 0 and pi (to ~1e-8 rad there).
      const bool acos_ill = std::abs(std::sin(E)) < 0.05;
      EXPECT_NEAR(angle_distance(c.eccentric_anomaly_rad, E), 0.0,
                  acos_ill ? 1e-7 : angle_tol + 1e-14);
      EXPECT_NEAR(angle_distance(c.mean_anomaly_rad,
                                 c.eccentric_anomaly_rad - e * std::sin(c.eccentric_anomaly_rad)),
                  0.0, 1e-15);

      const double P = 2.0 * kPi * std::sqrt(a * a * a / kMu);
      const double signed_theta = theta > kPi ? theta - 2.0 * kPi : theta;
      const double t = test::time_from_perigee_by_quadrature(p, e, signed_theta, kMu);
      // Times since perigee are compared on the circle of length P (at perigee, TSP may be 0 or
      // just below P); E's uncertainty adds angle_tol / n.
      const double tsp_error = std::abs(std::remainder(c.time_since_perigee_s - t, P));
      EXPECT_NEAR(c.period_s, P, 1.5 * rel * P);
      EXPECT_LT(tsp_error, (1.5 * rel + angle_tol / (2.0 * kPi) + 1e-14) * P);
      EXPECT_NEAR(c.time_since_perigee_s + c.time_to_perigee_s, c.period_s, 1e-15 * P);
      EXPECT_GE(c.time_since_perigee_s, 0.0);
      EXPECT_LT(c.time_since_perigee_s, c.period_s);
      worst_tsp = std::max(worst_tsp, tsp_error / P);
    }
  }
  RecordProperty("worst_tsp_error_over_period", (testing::Message() << worst_tsp).GetString());
}

TEST(ConicClosedForm, HyperbolaSecondLawAndAsymptote) {
  // Over e and theta on both sides of perigee: TSP against the quadrature (signed, negative before
  // perigee; 1e-11 relative as for the ellipse); e sinh F - F = M; V_inf^2 = 2E = mu / (-a);
  // theta_max = cos^-1(-1/e); the outgoing asymptote at theta_max from perigee in the direction
  // of motion (1e-13 rad: the atan2 forms keep full precision).
  const Mat3 C = test::general_attitude();
  const double p = 12000e3;
  for (const double e : {1.001, 1.2, 2.0, 10.0}) {
    const double theta_max = std::acos(-1.0 / e);
    for (const double fraction : {-0.99, -0.5, -0.01, 0.0, 0.3, 0.9, 0.999}) {
      const double theta = fraction * theta_max;
      const test::State s = test::perifocal_state(p, e, theta, kMu, C);
      const ConicElements c = conic_elements(s.r, s.v, kMu);
      SCOPED_TRACE(testing::Message() << "e = " << e << ", theta = " << theta / kDeg << " deg");
      ASSERT_EQ(c.type, ConicType::hyperbolic);
      const double a = p / (1.0 - e * e);
      // Near the asymptote 1 + e cos theta cancels in the construction: the input is uncertain
      // by eps r/r_p relative, and so is everything derived from it.
      // The energy cancels by |a|/r as for the ellipse (a factor 1000 at e = 1.001).
      const double input = (1.0 + e) / (1.0 + e * std::cos(theta));
      const double rel = 8.0 * kEps * (std::abs(a) / s.r.norm() + input);
      EXPECT_NEAR(c.eccentricity, e, 8.0 * kEps * input * e);
      EXPECT_NEAR(c.semimajor_axis_m, a, rel * std::abs(a));
      EXPECT_NEAR(angle_distance(c.true_anomaly_rad, theta), 0.0, 1e-13);
      const double t = test::time_from_perigee_by_quadrature(p, e, theta, kMu);
      const double scale = std::sqrt(-a * a * a / kMu);  // 1 / n
      EXPECT_NEAR(c.time_since_perigee_s, t, (1.5 * rel + 1e-13) * std::max(std::abs(t), scale));
      if (theta != 0.0) {
        EXPECT_EQ(c.time_since_perigee_s < 0.0, theta < 0.0);
      }
      EXPECT_NEAR(c.mean_anomaly_rad,
                  e * std::sinh(c.eccentric_anomaly_rad) - c.eccentric_anomaly_rad,
                  1e-13 * std::max(1.0, std::abs(c.mean_anomaly_rad)));
      // The hyperbolic anomaly from the textbook tanh(F/2) = sqrt((e-1)/(e+1)) tan(theta/2).
      EXPECT_NEAR(c.eccentric_anomaly_rad,
                  2.0 * std::atanh(std::sqrt((e - 1.0) / (e + 1.0)) * std::tan(theta / 2.0)),
                  1e-12 * std::max(1.0, std::abs(c.eccentric_anomaly_rad)));
      const double v_inf2 = kMu / (-a);
      EXPECT_NEAR(c.hyperbolic_excess_speed_m_s * c.hyperbolic_excess_speed_m_s, v_inf2,
                  1e-12 * v_inf2);
      EXPECT_NEAR(c.max_true_anomaly_rad, theta_max, 1e-13);
      const Vec3 u_inf = C * Vec3(std::cos(theta_max), std::sin(theta_max), 0.0);
      EXPECT_NEAR(c.asymptote_declination_rad, std::asin(u_inf.z()), 1e-13);
      EXPECT_NEAR(angle_distance(c.asymptote_right_ascension_rad, std::atan2(u_inf.y(), u_inf.x())),
                  0.0, 1e-13);
    }
  }
}

TEST(ConicClosedForm, HyperbolaAsymptoteIsTheVelocityFarOut) {
  // Far along the outgoing branch (theta = theta_max - 1e-6) the velocity points along the
  // asymptote to within the angle left, e sin(1e-6) / (e + cos theta) ~ 1e-6 rad of the limit;
  // and the asymptote found from the near-perigee state is the same.
  const Mat3 C = test::general_attitude();
  const double p = 10000e3, e = 1.5;
  const double theta_max = std::acos(-1.0 / e);
  const ConicElements near = conic_elements(test::perifocal_state(p, e, 0.2, kMu, C).r,
                                            test::perifocal_state(p, e, 0.2, kMu, C).v, kMu);
  const test::State far = test::perifocal_state(p, e, theta_max - 1e-6, kMu, C);
  const double dec = near.asymptote_declination_rad, ra = near.asymptote_right_ascension_rad;
  const Vec3 u_inf(std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec));
  EXPECT_LT(angle_between(far.v, u_inf), 3e-6);
  EXPECT_LT(angle_between(far.r, u_inf), 3e-6);
}

TEST(ConicClosedForm, ParabolaBarker) {
  // An exact parabola (e = 1, V^2 = 2 mu / r): within kParabolicEnergy of E = 0, so treated as a
  // parabola. Barker: TSP = sqrt(p^3/mu) (B + B^3/3) / 2, B = tan(theta/2), against the closed
  // form and the quadrature (1e-12 relative); no period; V_inf = 0; theta_max = pi; the asymptote
  // opposite perigee; apogee infinite.
  const Mat3 C = test::general_attitude();
  const double p = 9000e3;
  for (const double theta_deg : {-120.0, -10.0, 0.0, 30.0, 150.0}) {
    const double theta = theta_deg * kDeg;
    const test::State s = test::perifocal_state(p, 1.0, theta, kMu, C);
    const ConicElements c = conic_elements(s.r, s.v, kMu);
    SCOPED_TRACE(testing::Message() << "theta = " << theta_deg << " deg");
    ASSERT_EQ(c.type, ConicType::parabolic);
    EXPECT_NEAR(c.eccentricity, 1.0, 16.0 * kEps / (1.0 + std::cos(theta)));  // 8 eps r / r_p
    EXPECT_NEAR(angle_distance(c.true_anomaly_rad, theta), 0.0, 1e-14);
    EXPECT_NEAR(c.perigee_radius_m, p / 2.0, 1e-15 * p);
    const double B = std::tan(theta / 2.0);
    const double barker = 0.5 * std::sqrt(p * p * p / kMu) * (B + B * B * B / 3.0);
    const double scale = std::sqrt(p * p * p / kMu);
    EXPECT_NEAR(c.time_since_perigee_s, barker, 1e-12 * std::max(std::abs(barker), scale));
    EXPECT_NEAR(c.time_since_perigee_s, test::time_from_perigee_by_quadrature(p, 1.0, theta, kMu),
                1e-12 * std::max(std::abs(barker), scale));
    EXPECT_TRUE(std::isnan(c.period_s));
    EXPECT_TRUE(std::isnan(c.time_to_perigee_s));
    EXPECT_TRUE(std::isnan(c.eccentric_anomaly_rad));
    EXPECT_TRUE(std::isnan(c.mean_anomaly_rad));
    EXPECT_EQ(c.hyperbolic_excess_speed_m_s, 0.0);
    EXPECT_EQ(c.max_true_anomaly_rad, kPi);
    EXPECT_EQ(c.apogee_radius_m, std::numeric_limits<double>::infinity());
    const Vec3 away = -C.col(0);
    EXPECT_NEAR(c.asymptote_declination_rad, std::asin(away.z()), 1e-14);
    EXPECT_NEAR(angle_distance(c.asymptote_right_ascension_rad, std::atan2(away.y(), away.x())),
                0.0, 1e-14);
  }
}

TEST(ConicClosedForm, VisVivaApsisSpeedsAndCircularization) {
  // V_p r_p = V_a r_a = h; V_p^2 = mu (2/r_p - 1/a) (VII-1: sqrt(mu/a (1+e)/(1-e))); V_a likewise;
  // the velocity to circularize against the vector difference sqrt(mu/r) u_h x u_r - V_I.
  // Tolerance 1e-13 relative: a few operations on values known to ~1e-16.
  const Mat3 C = test::general_attitude();
  const double p = 7500e3, e = 0.3;
  const test::State s = test::perifocal_state(p, e, 2.0, kMu, C);
  const ConicElements c = conic_elements(s.r, s.v, kMu);
  const double a = c.semimajor_axis_m;
  EXPECT_NEAR(c.perigee_speed_m_s * c.perigee_radius_m, c.angular_momentum_m2_s,
              1e-13 * c.angular_momentum_m2_s);
  EXPECT_NEAR(c.apogee_speed_m_s * c.apogee_radius_m, c.angular_momentum_m2_s,
              1e-13 * c.angular_momentum_m2_s);
  EXPECT_NEAR(c.perigee_speed_m_s, std::sqrt(kMu / a * (1.0 + e) / (1.0 - e)),
              1e-13 * c.perigee_speed_m_s);
  EXPECT_NEAR(c.apogee_speed_m_s, std::sqrt(kMu / a * (1.0 - e) / (1.0 + e)),
              1e-13 * c.apogee_speed_m_s);
  EXPECT_NEAR(s.v.squaredNorm(), kMu * (2.0 / s.r.norm() - 1.0 / a), 1e-13 * s.v.squaredNorm());
  const Vec3 v_c = std::sqrt(kMu / s.r.norm()) * s.r.cross(s.v).cross(s.r).normalized();
  EXPECT_NEAR(c.dv_circularize_m_s, (v_c - s.v).norm(), 1e-13 * s.v.norm());
  EXPECT_NEAR(c.circular_speed_m_s, std::sqrt(kMu / s.r.norm()), 1e-15 * c.circular_speed_m_s);
  // Energy and h from their definitions.
  EXPECT_NEAR(c.energy_m2_s2, 0.5 * s.v.squaredNorm() - kMu / s.r.norm(), 1e-15 * kMu / s.r.norm());
  EXPECT_LT((c.h_I_m2_s - s.r.cross(s.v)).norm(), 4 * kEps * c.angular_momentum_m2_s);
}

}  // namespace
}  // namespace openpost::orbit
