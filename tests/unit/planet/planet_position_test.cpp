// The auxiliary position quantities (Eqs. IV-1, VII-7) from r_I and t, and the two inverses
// (exact geodetic; the manual's Eqs. VI-4, VI-5).

#include "openpost/planet/planet_position.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "openpost/math/frames.hpp"
#include "openpost/planet/presets.hpp"

namespace openpost::planet {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(PlanetPosition, NescCase1Start) {
  // refdata/nesc/README.md case 1 at t = 0: ECI position (20955646.325459316, 0, 0) ft is
  // geodetic latitude 0, longitude 0, altitude 30 000 ft on WGS 84, where ECI and ECEF
  // coincide. Tolerance on heights: 3 ulp of the 6.4e6 m radius.
  const Spheroid wgs84(kWgs84);
  const Vec3 r_I(20955646.325459316 * kFoot_m, 0.0, 0.0);
  const PlanetPosition p = planet_position(wgs84, kWgs84.rotation_rate_rad_s, r_I, 0.0);
  EXPECT_EQ(p.geocentric_lat_rad, 0.0);
  EXPECT_EQ(p.geodetic_lat_rad, 0.0);
  EXPECT_EQ(p.inertial_lon_rad, 0.0);
  EXPECT_EQ(p.relative_lon_rad, 0.0);
  EXPECT_EQ(p.surface_radius_m, 6378137.0);
  EXPECT_NEAR(p.geodetic_height_m, 9144.0, 3e-9);
  EXPECT_NEAR(p.radial_altitude_m, 9144.0, 3e-9);  // equal on the equator
  EXPECT_EQ(p.radius_m, r_I.x());
}

TEST(PlanetPosition, LongitudesFollowThePlanetsRotation) {
  // Eq. VII-7: theta_I = tan^-1(y_I/x_I), theta = theta_I - omega_p (t - t0), t0 = 0, wrapped
  // to [-pi, pi]. After a quarter turn of the planet a point fixed in I at theta_I = 0 is at
  // relative longitude -90 deg.
  const Spheroid wgs84(kWgs84);
  const double omega = kWgs84.rotation_rate_rad_s;
  const Vec3 r_I(7e6, 0.0, 1e6);
  const double quarter_turn_s = (kPi / 2) / omega;
  EXPECT_NEAR(planet_position(wgs84, omega, r_I, quarter_turn_s).relative_lon_rad, -kPi / 2, 1e-15);
  // Wrapping: theta_I = 170 deg, 30 deg of planet rotation later theta = 140 deg; 200 deg of
  // rotation later theta = -30 deg.
  const Vec3 r170_I(std::cos(170 * kDeg), std::sin(170 * kDeg), 0.1);
  const PlanetPosition p = planet_position(wgs84, omega, 7e6 * r170_I, (30 * kDeg) / omega);
  EXPECT_NEAR(p.inertial_lon_rad, 170 * kDeg, 1e-15);
  EXPECT_NEAR(p.relative_lon_rad, 140 * kDeg, 1e-13);
  EXPECT_NEAR(planet_position(wgs84, omega, 7e6 * r170_I, (200 * kDeg) / omega).relative_lon_rad,
              -30 * kDeg, 1e-13);
}

TEST(PlanetPosition, GeocentricLatitudeAndSurfaceRadius) {
  // Eq. VII-7's sin^-1(z/r) (computed as atan2(z, rho)) and Eq. IV-1's R_s and h = r - R_s.
  const Spheroid smithsonian(kSmithsonian);
  for (double lat_deg = -85.0; lat_deg <= 85.0; lat_deg += 17.0) {
    const Vec3 r_I =
        7.1e6 * Vec3(std::cos(lat_deg * kDeg) * std::cos(1.0),
                     std::cos(lat_deg * kDeg) * std::sin(1.0), std::sin(lat_deg * kDeg));
    const PlanetPosition p =
        planet_position(smithsonian, kSmithsonian.rotation_rate_rad_s, r_I, 5.0);
    EXPECT_NEAR(p.geocentric_lat_rad, std::asin(r_I.z() / r_I.norm()), 1e-15);
    EXPECT_NEAR(p.radius_m, 7.1e6, 7.1e6 * 2 * kEps);
    // From sin phi_c = z/r inside, from phi_c here: the same to a few ulp.
    EXPECT_NEAR(p.surface_radius_m, smithsonian.surface_radius_m(p.geocentric_lat_rad),
                4 * kEps * p.surface_radius_m);
    EXPECT_EQ(p.radial_altitude_m, p.radius_m - p.surface_radius_m);
    EXPECT_GE(p.radial_altitude_m, p.geodetic_height_m - 1e-8);
  }
}

TEST(PlanetPosition, PoleHeightsAgree) {
  // On the axis the radius is the normal: both altitudes are r - RP.
  const Spheroid wgs84(kWgs84);
  const PlanetPosition p = planet_position(wgs84, 0.0, Vec3(0.0, 0.0, -6.5e6), 0.0);
  EXPECT_DOUBLE_EQ(p.geocentric_lat_rad, -kPi / 2);
  EXPECT_DOUBLE_EQ(p.geodetic_lat_rad, -kPi / 2);
  EXPECT_NEAR(p.geodetic_height_m, 6.5e6 - wgs84.polar_radius_m(), 4e-9);
  EXPECT_NEAR(p.radial_altitude_m, 6.5e6 - wgs84.polar_radius_m(), 4e-9);
}

TEST(PlanetPosition, GeodeticInverseIsTheRotatedEarthFixedPoint) {
  // r_I = C_EI^T r_E with C_EI = make_C_EI(omega, t) (Eq. III-10), against the longitude shift
  // used inside; and planet_position gives the coordinates back. Tolerance 4 eps |r| (see
  // geodetic_test.cpp).
  const Spheroid wgs84(kWgs84);
  const double omega = kWgs84.rotation_rate_rad_s;
  for (double t : {0.0, 30.0, 4000.0, 86164.0})
    for (double lat_deg : {-89.0, -33.0, 0.0, 28.5, 90.0}) {
      const GeodeticPosition g{lat_deg * kDeg, -80.6 * kDeg, 1.5e5};
      const Vec3 r_I = r_I_from_geodetic(wgs84, omega, g, t);
      const double tol = 4 * kEps * r_I.norm();
      EXPECT_LT((r_I - math::make_C_EI(omega, t).transpose() * r_E_from_geodetic(wgs84, g)).norm(),
                tol);
      const PlanetPosition p = planet_position(wgs84, omega, r_I, t);
      EXPECT_NEAR(p.geodetic_height_m, g.height_m, tol);
      EXPECT_NEAR(p.geodetic_lat_rad * r_I.norm(), g.lat_rad * r_I.norm(), tol);
      if (lat_deg != 90.0) {
        EXPECT_NEAR(p.relative_lon_rad * r_I.norm(), g.lon_rad * r_I.norm(), 1e-12 * r_I.norm());
      }
    }
}

TEST(PlanetPosition, ManualCoordinatesInverse) {
  // Eqs. VI-4, VI-5 invert (manual phi_g of Eq. IV-1, theta, h = r - R_s): rebuilding r_I from
  // them gives it back to a few ulp of |r|.
  const Spheroid fisher(kFisher1960);
  const double omega = kFisher1960.rotation_rate_rad_s;
  for (double lat_deg : {-90.0, -45.0, 0.0, 10.0, 60.0, 90.0}) {
    const Vec3 r_I = r_I_from_geodetic(fisher, omega, {lat_deg * kDeg, 2.0, 3e5}, 100.0);
    const PlanetPosition p = planet_position(fisher, omega, r_I, 100.0);
    const Vec3 again = r_I_from_manual_coordinates(
        fisher, omega, manual_geodetic_lat_rad(fisher, p.geocentric_lat_rad), p.relative_lon_rad,
        p.radial_altitude_m, 100.0);
    EXPECT_LT((again - r_I).norm(), 8 * kEps * r_I.norm()) << lat_deg;
  }
}

TEST(PlanetPosition, ManualInitialisationDiffersFromExactAboveTheSurface) {
  // Initialising from (GDLAT, ALTITO) with the manual's Eqs. VI-4, VI-5 places the vehicle where
  // the exact conversion does only on the surface. Both start from the same surface point S; the
  // exact one goes h along the normal at S, the manual's h along the radius, which leans from
  // the normal by delta = phi_g - phi_c(S): the two points are 2 h sin(delta/2) apart, 336 m at
  // 100 km and 45 deg. Tolerance 1e-6 m (rounding of 1e5 m legs).
  const Spheroid wgs84(kWgs84);
  const double lat = 45 * kDeg;
  const Vec3 exact0 = r_I_from_geodetic(wgs84, 0.0, {lat, 0.0, 0.0}, 0.0);
  const Vec3 manual0 = r_I_from_manual_coordinates(wgs84, 0.0, lat, 0.0, 0.0, 0.0);
  EXPECT_LT((manual0 - exact0).norm(), 4 * kEps * exact0.norm());
  const Vec3 exact = r_I_from_geodetic(wgs84, 0.0, {lat, 0.0, 1e5}, 0.0);
  const Vec3 manual = r_I_from_manual_coordinates(wgs84, 0.0, lat, 0.0, 1e5, 0.0);
  const double delta = lat - manual_geocentric_lat_rad(wgs84, lat);
  EXPECT_NEAR((manual - exact).norm(), 2e5 * std::sin(delta / 2), 1e-6);
  EXPECT_NEAR((manual - exact).norm(), 336.0, 1.0);
}

}  // namespace
}  // namespace openpost::planet
