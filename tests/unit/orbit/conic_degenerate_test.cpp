// The degenerate conics and their conventions (conic.hpp, docs/orbit.md section 3): circular,
// equatorial (prograde and retrograde), both, rectilinear (elliptic, at rest, hyperbolic,
// parabolic), the thresholds' edges, and the inputs that define no conic.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/orbit/conic.hpp"
#include "test_support.hpp"

namespace openpost::orbit {
namespace {

using test::angle_between;
using test::angle_distance;
using test::kDeg;
using test::kPi;

constexpr double kMu = test::kEarthMu_m3_s2;
constexpr double kInf = std::numeric_limits<double>::infinity();

Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 rot_x(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }

ConicElements conic_of(const test::State& s) { return conic_elements(s.r, s.v, kMu); }

TEST(ConicDegenerate, CircularInclined) {
  // Perigee is undefined: argument of perigee 0, true anomaly = argument of vehicle, perigee
  // direction = the ascending node, E = M = theta. Built with Omega = 50, i = 60, rho = 200 deg.
  const Mat3 C = rot_z(50.0 * kDeg) * rot_x(60.0 * kDeg);
  const ConicElements c = conic_of(test::perifocal_state(7000e3, 0.0, 200.0 * kDeg, kMu, C));
  EXPECT_TRUE(c.circular);
  EXPECT_FALSE(c.equatorial || c.rectilinear);
  EXPECT_NEAR(c.inclination_rad, 60.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.lan_rad, 50.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.arg_vehicle_rad, 200.0 * kDeg, 1e-14);
  EXPECT_EQ(c.arg_perigee_rad, 0.0);
  EXPECT_EQ(c.true_anomaly_rad, c.arg_vehicle_rad);
  EXPECT_LT(angle_between(c.u_perigee_I, C.col(0)), 1e-14);  // the node
  EXPECT_NEAR(c.perigee_latitude_rad, 0.0, 1e-14);
  EXPECT_NEAR(c.perigee_longitude_rad, 50.0 * kDeg, 1e-14);
}

TEST(ConicDegenerate, EquatorialPrograde) {
  // i = 0: node 0 (the x axis); rho is the true longitude from x, omega the longitude of perigee.
  // Longitude of perigee 100 deg, theta = 70 deg.
  const ConicElements c =
      conic_of(test::perifocal_state(9000e3, 0.2, 70.0 * kDeg, kMu, rot_z(100.0 * kDeg)));
  EXPECT_TRUE(c.equatorial);
  EXPECT_FALSE(c.circular || c.rectilinear);
  EXPECT_EQ(c.inclination_rad, 0.0);
  EXPECT_EQ(c.lan_rad, 0.0);
  EXPECT_NEAR(c.arg_perigee_rad, 100.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.true_anomaly_rad, 70.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.arg_vehicle_rad, 170.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.perigee_longitude_rad, 100.0 * kDeg, 1e-14);
  EXPECT_EQ(c.perigee_latitude_rad, 0.0);
}

TEST(ConicDegenerate, EquatorialRetrograde) {
  // i = pi: node 0; angles from x in the direction of motion (westward), so that the state is
  // [Omega = 0]_z [i = pi]_x [rho]_z x as in Eq. VI-13. Perigee at inertial longitude 100 deg
  // is omega = -100 deg = 260 deg; the vehicle 70 deg past perigee (westward) is at rho = 330 deg.
  const Mat3 C = rot_z(100.0 * kDeg) * rot_x(kPi);
  const ConicElements c = conic_of(test::perifocal_state(9000e3, 0.2, 70.0 * kDeg, kMu, C));
  EXPECT_TRUE(c.equatorial);
  EXPECT_EQ(c.inclination_rad, kPi);
  EXPECT_EQ(c.lan_rad, 0.0);
  EXPECT_NEAR(c.arg_perigee_rad, 260.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.true_anomaly_rad, 70.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.arg_vehicle_rad, 330.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.perigee_longitude_rad, 100.0 * kDeg, 1e-14);  // inertial longitude: eastward
}

TEST(ConicDegenerate, CircularEquatorial) {
  // Both: node 0, omega 0, theta = rho = the inertial longitude of the vehicle (prograde).
  const ConicElements c =
      conic_of(test::perifocal_state(42164e3, 0.0, 123.0 * kDeg, kMu, Mat3::Identity()));
  EXPECT_TRUE(c.circular && c.equatorial);
  EXPECT_EQ(c.lan_rad, 0.0);
  EXPECT_EQ(c.arg_perigee_rad, 0.0);
  EXPECT_NEAR(c.true_anomaly_rad, 123.0 * kDeg, 1e-14);
  EXPECT_EQ(c.arg_vehicle_rad, c.true_anomaly_rad);
  EXPECT_LT(angle_between(c.u_perigee_I, Vec3::UnitX()), 1e-14);
}

TEST(ConicDegenerate, ThresholdEdges) {
  // Inside the bands the flag is set and the value kept (e = 1e-13, sin i = 1e-13); outside
  // (1e-9) the angles are computed, with omega and theta each uncertain by ~1e-16 / e but their
  // sum rho exact to 1e-14 (it depends on the plane only).
  const double rho = 1.0;
  {
    const ConicElements c =
        conic_of(test::perifocal_state(7000e3, 1e-13, rho, kMu, test::general_attitude()));
    EXPECT_TRUE(c.circular);
    EXPECT_NEAR(c.eccentricity, 1e-13, 1e-15);
    EXPECT_EQ(c.arg_perigee_rad, 0.0);
  }
  {
    const ConicElements c =
        conic_of(test::perifocal_state(7000e3, 1e-9, rho, kMu, test::general_attitude()));
    EXPECT_FALSE(c.circular);
    EXPECT_NEAR(c.eccentricity, 1e-9, 1e-15);
    EXPECT_NEAR(c.true_anomaly_rad, rho, 1e-6);
    EXPECT_NEAR(angle_distance(c.arg_perigee_rad + c.true_anomaly_rad, c.arg_vehicle_rad), 0.0,
                1e-14);
  }
  for (const double i : {1e-13, kPi - 1e-13}) {
    const ConicElements c =
        conic_of(test::perifocal_state(7000e3, 0.1, rho, kMu, rot_z(0.3) * rot_x(i)));
    EXPECT_TRUE(c.equatorial);
    EXPECT_NEAR(c.inclination_rad, i, 1e-15);
    EXPECT_EQ(c.lan_rad, 0.0);
  }
  {
    const ConicElements c =
        conic_of(test::perifocal_state(7000e3, 0.1, rho, kMu, rot_z(0.3) * rot_x(1e-9)));
    EXPECT_FALSE(c.equatorial);
    EXPECT_NEAR(c.inclination_rad, 1e-9, 1e-15);
    EXPECT_NEAR(c.lan_rad, 0.3, 1e-6);  // the node of a 1e-9 rad tilt is known to ~1e-16 / 1e-9
    EXPECT_NEAR(angle_distance(c.lan_rad + c.arg_perigee_rad, 0.3), 0.0, 1e-14);
  }
}

TEST(ConicDegenerate, RectilinearEllipse) {
  // Radial motion outward below escape speed: the plane is undefined (i, node, rho, omega NaN);
  // e = 1, theta = pi, perigee at the centre (r_p = 0, V_p infinite) in the direction -r;
  // r_a = 2a. Radial Kepler equation r = a (1 - cos E), t = sqrt(a^3/mu) (E - sin E), checked
  // against the quadrature of dt = dr / V(r) with V^2 = 2 (E + mu/r) (1e-9 relative: the
  // integrand has a square-root behaviour at r = 0 that slows the adaptive rule).
  const Vec3 u(0.48, -0.6, 0.64);
  const double r = 7000e3, v = 5000.0;
  const ConicElements c = conic_elements(r * u, v * u, kMu);
  EXPECT_TRUE(c.rectilinear);
  EXPECT_EQ(c.type, ConicType::elliptic);
  EXPECT_FALSE(c.circular || c.equatorial);
  EXPECT_EQ(c.eccentricity, 1.0);
  EXPECT_EQ(c.true_anomaly_rad, kPi);
  EXPECT_TRUE(std::isnan(c.inclination_rad));
  EXPECT_TRUE(std::isnan(c.lan_rad));
  EXPECT_TRUE(std::isnan(c.arg_vehicle_rad));
  EXPECT_TRUE(std::isnan(c.arg_perigee_rad));
  // r x V of parallel vectors is zero to rounding (~1e-16 r V).
  EXPECT_LT(c.angular_momentum_m2_s, 1e-15 * r * v);
  EXPECT_LT(c.perigee_radius_m, 1e-15 * r);
  EXPECT_EQ(c.perigee_speed_m_s, kInf);
  const double a = -kMu / (2.0 * (0.5 * v * v - kMu / r));
  EXPECT_NEAR(c.apogee_radius_m, 2.0 * a, 1e-15 * a);
  EXPECT_LT(c.apogee_speed_m_s, 1e-15 * v);
  EXPECT_LT(angle_between(c.u_perigee_I, -u), 1e-15);
  const double E = std::acos(1.0 - r / a);  // outbound: 0 < E < pi
  EXPECT_NEAR(c.eccentric_anomaly_rad, E, 1e-14);
  const double energy = c.energy_m2_s2;
  const double t = test::integrate(
      [&](double x) { return 1.0 / std::sqrt(2.0 * (energy + kMu / x)); }, 0.0, r, 1e-12);
  EXPECT_NEAR(c.time_since_perigee_s, std::sqrt(a * a * a / kMu) * (E - std::sin(E)),
              1e-13 * c.period_s);
  EXPECT_NEAR(c.time_since_perigee_s, t, 1e-9 * t);
  EXPECT_NEAR(c.period_s, 2.0 * kPi * std::sqrt(a * a * a / kMu), 1e-15 * c.period_s);
  // Every plane through r gives the same velocity to circularize: sqrt(V_c^2 + V^2).
  EXPECT_NEAR(c.dv_circularize_m_s, std::sqrt(kMu / r + v * v), 1e-15 * v);
  EXPECT_TRUE(std::isnan(c.asymptote_declination_rad));
}

TEST(ConicDegenerate, AtRest) {
  // V = 0: apogee of a radial ellipse, a = r/2, E = M = pi, TSP = P/2.
  const double r = 8000e3;
  const ConicElements c = conic_elements(Vec3(0.0, 0.0, r), Vec3::Zero(), kMu);
  EXPECT_TRUE(c.rectilinear);
  EXPECT_NEAR(c.semimajor_axis_m, r / 2.0, 1e-15 * r);
  EXPECT_NEAR(c.apogee_radius_m, r, 1e-15 * r);
  EXPECT_NEAR(c.eccentric_anomaly_rad, kPi, 1e-15);
  EXPECT_NEAR(c.mean_anomaly_rad, kPi, 1e-15);
  EXPECT_NEAR(c.time_since_perigee_s, c.period_s / 2.0, 1e-15 * c.period_s);
  EXPECT_NEAR(c.perigee_latitude_rad, -kPi / 2.0, 1e-15);  // perigee direction -r
}

TEST(ConicDegenerate, RectilinearHyperbola) {
  // Radial escape, outward and inward: e = 1, F signed with r.v; the outgoing asymptote is along r
  // (theta = theta_max = pi); V_inf^2 = 2E. Radial hyperbolic Kepler equation
  // r = -a (cosh F - 1), t = sqrt(-a^3/mu) (sinh F - F).
  const Vec3 u(0.0, 0.6, -0.8);
  const double r = 7000e3, v = 15000.0;
  for (const double sign : {1.0, -1.0}) {
    const ConicElements c = conic_elements(r * u, sign * v * u, kMu);
    EXPECT_TRUE(c.rectilinear);
    EXPECT_EQ(c.type, ConicType::hyperbolic);
    const double a = c.semimajor_axis_m;
    const double F = sign * std::acosh(1.0 - r / a);
    EXPECT_NEAR(c.eccentric_anomaly_rad, F, 1e-14 * std::abs(F));
    EXPECT_NEAR(c.time_since_perigee_s, std::sqrt(-a * a * a / kMu) * (std::sinh(F) - F),
                1e-13 * std::abs(c.time_since_perigee_s));
    EXPECT_EQ(c.max_true_anomaly_rad, kPi);
    EXPECT_NEAR(c.hyperbolic_excess_speed_m_s, std::sqrt(v * v - 2.0 * kMu / r), 1e-14 * v);
    EXPECT_NEAR(c.asymptote_declination_rad, std::asin(u.z()), 1e-15);
    EXPECT_NEAR(c.asymptote_right_ascension_rad, std::atan2(u.y(), u.x()), 1e-15);
  }
}

TEST(ConicDegenerate, RectilinearParabola) {
  // Radial motion at escape speed: Barker's equation in the limit p = 0, TSP = sqrt(2 r^3/mu) / 3
  // (1e-14 relative).
  const double r = 7000e3;
  const Vec3 u = Vec3(1.0, 2.0, 2.0) / 3.0;
  const ConicElements c = conic_elements(r * u, std::sqrt(2.0 * kMu / r) * u, kMu);
  EXPECT_TRUE(c.rectilinear);
  EXPECT_EQ(c.type, ConicType::parabolic);
  EXPECT_NEAR(c.time_since_perigee_s, std::sqrt(2.0 * r * r * r / kMu) / 3.0,
              1e-14 * c.time_since_perigee_s);
  EXPECT_LT(
      angle_between(
          Vec3(std::cos(c.asymptote_declination_rad) * std::cos(c.asymptote_right_ascension_rad),
               std::cos(c.asymptote_declination_rad) * std::sin(c.asymptote_right_ascension_rad),
               std::sin(c.asymptote_declination_rad)),
          u),
      1e-15);
}

std::string error_id(const Vec3& r, const Vec3& v, double mu) {
  try {
    (void)conic_elements(r, v, mu);
  } catch (const DiagnosticError& e) {
    return e.diagnostic().id;
  }
  return "no error";
}

TEST(ConicDegenerate, InputsThatDefineNoConic) {
  const Vec3 r(7000e3, 0.0, 0.0), v(0.0, 7500.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_id(r, v, 0.0), "ORBIT_MU_NOT_POSITIVE");
  EXPECT_EQ(error_id(r, v, -kMu), "ORBIT_MU_NOT_POSITIVE");
  EXPECT_EQ(error_id(r, v, nan), "ORBIT_MU_NOT_POSITIVE");
  EXPECT_EQ(error_id(Vec3(nan, 0.0, 0.0), v, kMu), "ORBIT_STATE_NOT_FINITE");
  EXPECT_EQ(error_id(r, Vec3(0.0, kInf, 0.0), kMu), "ORBIT_STATE_NOT_FINITE");
  EXPECT_EQ(error_id(Vec3::Zero(), v, kMu), "ORBIT_POSITION_ZERO");
  EXPECT_EQ(error_id(r, v, kMu), "no error");
}

}  // namespace
}  // namespace openpost::orbit
