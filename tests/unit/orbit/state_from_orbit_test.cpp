// Position and velocity from orbital parameters (Eqs. VI-12, VI-13): published states, the
// perifocal construction, round trips with conic_elements over a grid that includes the
// degenerate and near-degenerate inclinations and eccentricities, and validation.

#include "openpost/orbit/state_from_orbit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "openpost/orbit/conic.hpp"
#include "test_support.hpp"

namespace openpost::orbit {
namespace {

using test::angle_distance;
using test::kDeg;
using test::kPi;

constexpr double kMu = test::kEarthMu_m3_s2;

double rel_error(const Vec3& actual, const Vec3& expected) {
  return (actual - expected).norm() / expected.norm();
}

Mat3 perifocal_attitude(double lan, double inc, double argp) {
  return (Eigen::AngleAxisd(lan, Vec3::UnitZ()) * Eigen::AngleAxisd(inc, Vec3::UnitX()) *
          Eigen::AngleAxisd(argp, Vec3::UnitZ()))
      .toRotationMatrix();
}

TEST(StateFromOrbit, PublishedStates) {
  // The elements of Vallado Example 2-5 and Curtis Example 4.3 (20-digit values of
  // conic_reference.py) give back the books' states: 1e-12 relative (the elements carry 1e-20,
  // the evaluation a few ulps).
  {
    const OrbitSpec spec{6038561.7048232076201, 66216113.534534136561,  1.5336055626394494249,
                         3.9775750028016948666, 0.93174281024085574699, 1.6115525008444035572};
    const CartesianState s = state_from_orbit(spec, kMu);
    EXPECT_LT(rel_error(s.r_I_m, Vec3(6524834.0, 6862875.0, 6448296.0)), 1e-12);
    EXPECT_LT(rel_error(s.v_I_m_s, Vec3(4901.327, 5533.756, -1976.341)), 1e-12);
  }
  {
    const OrbitSpec spec{7283464.7329604759276, 10292725.501794832917,  2.6747036137846093727,
                         4.4554640412232870992, 0.35025820088546496042, 0.49646987174893054076};
    const CartesianState s = state_from_orbit(spec, 398600e9);
    EXPECT_LT(rel_error(s.r_I_m, Vec3(-6045e3, -3490e3, 2500e3)), 1e-12);
    EXPECT_LT(rel_error(s.v_I_m_s, Vec3(-3457.0, 6618.0, 2533.0)), 1e-12);
  }
}

TEST(StateFromOrbit, MatchesThePerifocalConstruction) {
  // Eq. VI-13's [Omega][i][rho] x with V from (V_r, V_theta) against Curtis's perifocal state
  // rotated by R_z(Omega) R_x(i) R_z(omega) (test_support.hpp): 1e-14 relative (two orderings of
  // the same dozen products).
  double worst = 0.0;
  for (const double e : {0.0, 0.3, 0.95})
    for (const double inc : {0.0, 0.7, 2.5, kPi})
      for (const double theta : {0.0, 1.0, 3.0, 5.0}) {
        const double rp = 6800e3, ra = rp * (1.0 + e) / (1.0 - e);
        const OrbitSpec spec{rp, ra, inc, 1.3, 4.2, theta};
        const CartesianState s = state_from_orbit(spec, kMu);
        const test::State ref =
            test::perifocal_state(rp * (1.0 + e), e, theta, kMu, perifocal_attitude(1.3, inc, 4.2));
        worst = std::max({worst, rel_error(s.r_I_m, ref.r), rel_error(s.v_I_m_s, ref.v)});
      }
  EXPECT_LT(worst, 1e-14);
}

struct GridWorst {
  double state = 0.0;  // state -> elements -> state, relative
  double radii = 0.0;  // spec -> state -> elements, r_p and r_a relative
};

TEST(StateFromOrbit, RoundTripsOverTheGrid) {
  // state -> elements -> state must close to 1e-12 relative everywhere: away from the bands the
  // elements are exact to rounding; inside them (e, sin i = 1e-13) the conventions move the
  // state by at most 2 e or 2 sin i (2e-13).
  // spec -> elements: r_p, r_a to 1e-12 relative; the node to 1e-13 + 1e-15 / sin i and the
  // perigee to 1e-13 + 1e-15 / e (a node or perigee defined by a tilt or an eccentricity x is
  // known to ~eps / x); where a flag is set, its convention.
  const std::vector<double> eccentricities{0.0, 1e-13, 1e-10, 1e-6, 0.1, 0.5, 0.9, 0.99};
  const std::vector<double> inclinations{0.0,       1e-13,      1e-10,       1e-6,        0.5,
                                         kPi / 2.0, kPi - 1e-6, kPi - 1e-10, kPi - 1e-13, kPi};
  GridWorst worst;
  int cases = 0;
  for (const double e : eccentricities)
    for (const double inc : inclinations)
      for (const double lan : {0.0, 2.0, 5.5})
        for (const double argp : {0.0, 1.0, 4.0})
          for (const double theta : {0.0, 0.5, kPi, 4.5}) {
            const double rp = 7000e3, ra = rp * (1.0 + e) / (1.0 - e);
            const OrbitSpec spec{rp, ra, inc, lan, argp, theta};
            const CartesianState s1 = state_from_orbit(spec, kMu);
            const ConicElements c = conic_elements(s1.r_I_m, s1.v_I_m_s, kMu);
            const OrbitSpec back{c.perigee_radius_m, c.apogee_radius_m, c.inclination_rad,
                                 c.lan_rad,          c.arg_perigee_rad, c.true_anomaly_rad};
            const CartesianState s2 = state_from_orbit(back, kMu);
            SCOPED_TRACE(testing::Message() << "e = " << e << ", i = " << inc << ", Omega = " << lan
                                            << ", omega = " << argp << ", theta = " << theta);
            ++cases;
            const double state_error =
                std::max(rel_error(s2.r_I_m, s1.r_I_m), rel_error(s2.v_I_m_s, s1.v_I_m_s));
            EXPECT_LT(state_error, 1e-12);
            worst.state = std::max(worst.state, state_error);

            const double radii_error = std::max(std::abs(c.perigee_radius_m - rp) / rp,
                                                std::abs(c.apogee_radius_m - ra) / ra);
            EXPECT_LT(radii_error, 1e-12);
            worst.radii = std::max(worst.radii, radii_error);
            EXPECT_NEAR(c.inclination_rad, inc, 1e-15);
            ASSERT_EQ(c.equatorial, std::sin(inc) < 1e-11);
            ASSERT_EQ(c.circular, e < 1e-11);
            const double node_tol = 1e-13 + 1e-15 / std::sin(inc);
            const double perigee_tol = 1e-13 + 1e-15 / e;
            if (c.equatorial) {
              EXPECT_EQ(c.lan_rad, 0.0);
            } else {
              EXPECT_LT(angle_distance(c.lan_rad, lan), node_tol);
            }
            if (c.circular) {
              EXPECT_EQ(c.arg_perigee_rad, 0.0);
              EXPECT_EQ(c.true_anomaly_rad, c.arg_vehicle_rad);
            } else {
              EXPECT_LT(angle_distance(c.true_anomaly_rad, theta), perigee_tol);
              if (!c.equatorial) {
                EXPECT_LT(angle_distance(c.arg_perigee_rad, argp), node_tol + perigee_tol);
              }
            }
            if (!c.equatorial) {
              EXPECT_LT(angle_distance(c.arg_vehicle_rad, argp + theta), node_tol);
            }
          }
  EXPECT_EQ(cases, 8 * 10 * 3 * 3 * 4);
  RecordProperty("worst_state_round_trip", (testing::Message() << worst.state).GetString());
  RecordProperty("worst_radii_round_trip", (testing::Message() << worst.radii).GetString());
}

TEST(StateFromOrbit, RoundTripAtTheBandEdges) {
  // Just inside the bands (e, sin i = 5e-12) the conventions move the rebuilt state by up to
  // 2 x 5e-12 of r: the cost of the thresholds, bounded as conic.hpp says.
  for (const double x : {5e-12, 9e-12}) {
    const double rp = 7000e3, ra = rp * (1.0 + x) / (1.0 - x);
    const OrbitSpec spec{rp, ra, x, 2.0, 1.0, 0.5};
    const CartesianState s1 = state_from_orbit(spec, kMu);
    const ConicElements c = conic_elements(s1.r_I_m, s1.v_I_m_s, kMu);
    ASSERT_TRUE(c.circular && c.equatorial);
    const CartesianState s2 =
        state_from_orbit({c.perigee_radius_m, c.apogee_radius_m, c.inclination_rad, c.lan_rad,
                          c.arg_perigee_rad, c.true_anomaly_rad},
                         kMu);
    EXPECT_LT(rel_error(s2.r_I_m, s1.r_I_m), 4.0 * x);
    EXPECT_LT(rel_error(s2.v_I_m_s, s1.v_I_m_s), 4.0 * x);
  }
}

std::vector<std::string> ids(const OrbitSpec& spec, double mu) {
  std::vector<std::string> out;
  const Diagnostics diagnostics = validate(spec, mu);
  for (const Diagnostic& d : diagnostics.items()) out.push_back(d.id);
  return out;
}

TEST(StateFromOrbit, Validation) {
  const OrbitSpec good{7000e3, 8000e3, 0.5, 1.0, 2.0, 3.0};
  EXPECT_TRUE(validate(good, kMu).empty());
  EXPECT_TRUE(validate({7000e3, 7000e3, 0.0, 0.0, 0.0, 0.0}, kMu).empty());      // circular
  EXPECT_TRUE(validate({7000e3, 8000e3, kPi, -10.0, 20.0, -3.0}, kMu).empty());  // any angle

  EXPECT_EQ(ids(good, 0.0), std::vector<std::string>{"ORBIT_MU_NOT_POSITIVE"});
  EXPECT_EQ(ids({0.0, 8000e3, 0.5, 1.0, 2.0, 3.0}, kMu),
            std::vector<std::string>{"ORBIT_PERIGEE_RADIUS_NOT_POSITIVE"});
  EXPECT_EQ(ids({7000e3, 6000e3, 0.5, 1.0, 2.0, 3.0}, kMu),
            std::vector<std::string>{"ORBIT_APOGEE_BELOW_PERIGEE"});
  EXPECT_EQ(ids({7000e3, 8000e3, -0.1, 1.0, 2.0, 3.0}, kMu),
            std::vector<std::string>{"ORBIT_INCLINATION_OUT_OF_RANGE"});
  EXPECT_EQ(ids({7000e3, 8000e3, 3.2, 1.0, 2.0, 3.0}, kMu),
            std::vector<std::string>{"ORBIT_INCLINATION_OUT_OF_RANGE"});
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ids({7000e3, inf, 0.5, std::nan(""), 2.0, 3.0}, kMu),
            (std::vector<std::string>{"ORBIT_ELEMENT_NOT_FINITE", "ORBIT_ELEMENT_NOT_FINITE"}));
  // Every problem is reported, in order.
  EXPECT_EQ(ids({-1.0, 8000e3, 4.0, 1.0, 2.0, 3.0}, -1.0),
            (std::vector<std::string>{"ORBIT_MU_NOT_POSITIVE", "ORBIT_PERIGEE_RADIUS_NOT_POSITIVE",
                                      "ORBIT_INCLINATION_OUT_OF_RANGE"}));

  // The message names the values; state_from_orbit throws the first problem.
  const Diagnostics d = validate({7000e3, 6000e3, 0.5, 1.0, 2.0, 3.0}, kMu);
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_NE(d.items()[0].message.find("6000000"), std::string::npos);
  EXPECT_NE(d.items()[0].message.find("hyperbolic orbit cannot be given by apogee"),
            std::string::npos);
  try {
    (void)state_from_orbit({7000e3, 6000e3, 0.5, 1.0, 2.0, 3.0}, kMu);
    ADD_FAILURE() << "no exception";
  } catch (const DiagnosticError& e) {
    EXPECT_EQ(e.diagnostic().id, "ORBIT_APOGEE_BELOW_PERIGEE");
  }
}

}  // namespace
}  // namespace openpost::orbit
