// Geodetic coordinates: published WGS 84 examples, round trips over the whole range of latitude
// and heights from -10 km to 1000 km and beyond, the special points inside the evolute, and the
// size of the manual's approximation (Eq. IV-1) against the exact conversion.
//
// Round-trip tolerance, 4 eps |r| (eps = 2^-52): a Cartesian coordinate near the Earth is
// resolved only to ulp(6.4e6 m) = 9.3e-10 m and a latitude to ulp(1.5 rad) * a = 1.4e-9 m, so a
// fixed 1e-9 m cannot be met by any double implementation. The forward formula rounds about four
// times (N, N + h, two products) and the inverse about as often, each within eps |r|; 4 eps |r|
// (5.7e-9 m at the surface, 6.5e-9 m at 1000 km, 3.4e-7 m at the Moon's distance) bounds the
// round trip; the worst case measured over 2e6 random points from -10 km to 1000 km was
// 3.3 eps |r| (2.7 eps |r| on the grid below).

#include "openpost/planet/geodetic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "openpost/planet/presets.hpp"

namespace openpost::planet {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kArcsec = kDeg / 3600.0;

double round_trip_tol(double r_m) { return 4.0 * kEps * r_m; }

TEST(Geodetic, EpsgGuidanceNote72ExampleForward) {
  // IOGP Publication 373-7-2 (EPSG Guidance Note 7-2), "Geographic/geocentric conversions"
  // (EPSG method 9602), worked example on WGS 84: 53 deg 48' 33.820" N, 2 deg 07' 46.380" E,
  // h = 73.000 m gives X = 3771793.968 m, Y = 140253.342 m, Z = 5124304.349 m (as quoted,
  // identically, by the Apache SIS, PHPCoord and PROJ test suites and docs, which cite the note;
  // the note itself was not at hand). Tolerance: half the millimetre printed.
  const Spheroid wgs84(kWgs84);
  const GeodeticPosition p{(53.0 + 48.0 / 60.0) * kDeg + 33.820 * kArcsec,
                           (2.0 + 7.0 / 60.0) * kDeg + 46.380 * kArcsec, 73.0};
  const Vec3 r_E = r_E_from_geodetic(wgs84, p);
  EXPECT_NEAR(r_E.x(), 3771793.968, 0.5e-3);
  EXPECT_NEAR(r_E.y(), 140253.342, 0.5e-3);
  EXPECT_NEAR(r_E.z(), 5124304.349, 0.5e-3);
}

TEST(Geodetic, EpsgGuidanceNote72ExampleReverse) {
  // The same example read backwards, from the printed (rounded) X, Y, Z. Tolerances: half the
  // printed 0.001" (2.4e-9 rad) plus the 0.5 mm rounding of X, Y, Z (8e-11 rad); for h half the
  // printed millimetre plus that rounding.
  const Spheroid wgs84(kWgs84);
  const GeodeticPosition p = geodetic_from_r_E(wgs84, Vec3(3771793.968, 140253.342, 5124304.349));
  EXPECT_NEAR(p.lat_rad, (53.0 + 48.0 / 60.0) * kDeg + 33.820 * kArcsec, 0.0006 * kArcsec);
  EXPECT_NEAR(p.lon_rad, (2.0 + 7.0 / 60.0) * kDeg + 46.380 * kArcsec, 0.0006 * kArcsec);
  EXPECT_NEAR(p.height_m, 73.000, 1.0e-3);
}

TEST(Geodetic, NescCase1InitialPoint) {
  // refdata/nesc/README.md section 1.2 and case 1: geodetic latitude 0, longitude 0, altitude
  // 30 000 ft on WGS 84 gives eiPosition_ft_X(0) = 20955646.325459316 ft (SIM 05), Y = Z = 0.
  // Exact value a/0.3048 + 30000 = 20955646.3254593175...; tolerance 3 ulp of 2.1e7 ft.
  const Spheroid wgs84(kWgs84);
  const Vec3 r_E = r_E_from_geodetic(wgs84, {0.0, 0.0, 30000.0 * kFoot_m});
  EXPECT_NEAR(r_E.x() / kFoot_m, 20955646.325459316, 1.2e-8);
  EXPECT_EQ(r_E.y(), 0.0);
  EXPECT_EQ(r_E.z(), 0.0);
  const GeodeticPosition back = geodetic_from_r_E(wgs84, r_E);
  EXPECT_EQ(back.lat_rad, 0.0);
  EXPECT_NEAR(back.height_m, 30000.0 * kFoot_m, round_trip_tol(r_E.norm()));
}

void expect_round_trip(const Spheroid& shape, const GeodeticPosition& p) {
  const Vec3 r_E = r_E_from_geodetic(shape, p);
  const double tol = round_trip_tol(r_E.norm());
  const GeodeticPosition back = geodetic_from_r_E(shape, r_E);
  EXPECT_NEAR(back.height_m, p.height_m, tol) << p.lat_rad / kDeg << " deg, h " << p.height_m;
  EXPECT_NEAR(back.lat_rad * r_E.norm(), p.lat_rad * r_E.norm(), tol) << p.lat_rad / kDeg;
  if (std::abs(p.lat_rad) < kPi / 2) {  // at a pole the longitude is any; atan2(0, 0) = 0
    EXPECT_NEAR(std::remainder(back.lon_rad - p.lon_rad, 2 * kPi) * std::hypot(r_E.x(), r_E.y()),
                0.0, tol);
  }
  // And Cartesian -> geodetic -> Cartesian.
  EXPECT_LT((r_E_from_geodetic(shape, back) - r_E).norm(), tol) << p.lat_rad / kDeg;
}

TEST(Geodetic, RoundTripOverLatitudeAndHeight) {
  const Spheroid wgs84(kWgs84);
  for (double h : {-10e3, -1e3, -1.0, 0.0, 1e-3, 1.0, 9144.0, 1e5, 4e5, 1e6})
    for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 0.5)
      for (double lon_deg : {-179.5, -90.0, 0.0, 12.3, 135.0, 180.0})
        expect_round_trip(wgs84, {lat_deg * kDeg, lon_deg * kDeg, h});
}

TEST(Geodetic, RoundTripNearThePolesAndTheEquator) {
  const Spheroid wgs84(kWgs84);
  for (double h : {-10e3, 0.0, 1e6})
    for (double lat : {kPi / 2, kPi / 2 - 1e-12, kPi / 2 - 1e-8, kPi / 2 - 1e-4, 1e-12, 1e-300,
                       -1e-9, -kPi / 2 + 1e-10, -kPi / 2})
      expect_round_trip(wgs84, {lat, 0.7, h});
}

TEST(Geodetic, RoundTripFarFromThePlanet) {
  // Geostationary radius and the Moon's distance: the tolerance scales with |r| (see above).
  const Spheroid wgs84(kWgs84);
  for (double h : {35786e3, 384400e3})
    for (double lat_deg : {-89.9, -30.0, 0.0, 45.0, 89.99})
      expect_round_trip(wgs84, {lat_deg * kDeg, 1.0, h});
}

TEST(Geodetic, OtherPresetsRoundTrip) {
  for (const PlanetConstants& planet : {kFisher1960, kSmithsonian}) {
    const Spheroid shape(planet);
    for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 5.0)
      expect_round_trip(shape, {lat_deg * kDeg, -2.0, 2e5});
  }
}

TEST(Geodetic, SphereLatitudeIsGeocentric) {
  const Spheroid sphere(kSphere);
  const Vec3 r_E(3.0e6, -4.0e6, 5.0e6);
  const GeodeticPosition p = geodetic_from_r_E(sphere, r_E);
  EXPECT_NEAR(p.lat_rad, std::atan2(5.0e6, 5.0e6), 1e-15);
  EXPECT_NEAR(p.height_m, r_E.norm() - kSphere.equatorial_radius_m, round_trip_tol(r_E.norm()));
  const GeodeticPosition centre = geodetic_from_r_E(sphere, Vec3::Zero());
  EXPECT_EQ(centre.height_m, -kSphere.equatorial_radius_m);
}

TEST(Geodetic, CentreMapsToThePole) {
  // The nearest surface points of the centre are the poles, at distance b.
  const Spheroid wgs84(kWgs84);
  const GeodeticPosition p = geodetic_from_r_E(wgs84, Vec3::Zero());
  EXPECT_DOUBLE_EQ(p.lat_rad, kPi / 2);
  EXPECT_NEAR(p.height_m, -wgs84.polar_radius_m(), 1e-8);
}

TEST(Geodetic, EquatorialPlaneInsideTheEvolute) {
  // From (rho, 0) with rho < a e^2 the nearest surface points are (a cos b, +-b sin b), where
  // calculus on |(a cos beta - rho, b sin beta)|^2 gives cos beta = rho / (a e^2); their normal
  // has tan phi = (a/b) tan beta. Tolerances: 1e-12 rad and 1e-8 m, a few ulp of the result.
  const Spheroid wgs84(kWgs84);
  const double a = wgs84.equatorial_radius_m(), b = wgs84.polar_radius_m();
  const double e2 = wgs84.eccentricity_squared();
  for (double rho : {1.0, 1e4, 3e4, 0.999 * a * e2}) {
    const double beta = std::acos(rho / (a * e2));
    const double phi = std::atan(a / b * std::tan(beta));
    const double dist = std::hypot(a * std::cos(beta) - rho, b * std::sin(beta));
    const LatitudeHeight north = geodetic_lat_height(wgs84, rho, 0.0);
    EXPECT_NEAR(north.lat_rad, phi, 1e-12) << rho;
    EXPECT_NEAR(north.height_m, -dist, 1e-8) << rho;
    EXPECT_NEAR(geodetic_lat_height(wgs84, rho, -0.0).lat_rad, -phi, 1e-12) << rho;
  }
}

TEST(Geodetic, AxisCuspOfTheEvolute) {
  // On the axis at z = a e^2 / sqrt(1 - e^2) (the evolute's cusp, where Vermeille's cube root is
  // zero) the nearest surface point is still the pole.
  const Spheroid wgs84(kWgs84);
  const double z = wgs84.equatorial_radius_m() * wgs84.eccentricity_squared() /
                   std::sqrt(wgs84.axis_ratio_squared());
  const LatitudeHeight lh = geodetic_lat_height(wgs84, 0.0, z);
  EXPECT_DOUBLE_EQ(lh.lat_rad, kPi / 2);
  EXPECT_NEAR(lh.height_m, z - wgs84.polar_radius_m(), 1e-8);
}

TEST(Geodetic, InsideTheEvoluteOffTheEquator) {
  // Three normals pass through such a point. The one returned must (a) pass through it (the
  // forward formula rebuilds it) and (b) be the nearest: no surface point on a fine grid is
  // nearer. Tolerances: 1e-8 m, a few ulp of 6.4e6 m.
  const Spheroid wgs84(kWgs84);
  const double a = wgs84.equatorial_radius_m(), b = wgs84.polar_radius_m();
  for (const auto& [rho, z] : {std::pair{5e3, 3e3}, std::pair{2e4, 1e3}, std::pair{1e3, 2e4}}) {
    const LatitudeHeight lh = geodetic_lat_height(wgs84, rho, z);
    const Vec3 rebuilt = r_E_from_geodetic(wgs84, {lh.lat_rad, 0.0, lh.height_m});
    EXPECT_NEAR(rebuilt.x(), rho, 1e-8);
    EXPECT_NEAR(rebuilt.z(), z, 1e-8);
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = -20000; i <= 20000; ++i) {
      const double beta = i * (kPi / 2) / 20000.0;
      nearest = std::min(nearest, std::hypot(a * std::cos(beta) - rho, b * std::sin(beta) - z));
    }
    EXPECT_LE(-lh.height_m, nearest + 1e-8);
  }
}

TEST(Geodetic, NormalIsContinuousWhereTheMethodChanges) {
  // geodetic_normal iterates (Bowring) outside 0.5 RE from the centre and uses the closed form
  // (Vermeille) inside: just inside and just outside that sphere the two must agree, latitude to
  // 1e-14 rad (the normal itself turns by about 2e-15 rad over the 2e-6 m between the points) and
  // height to 4 eps RE (the heights are about -RE/2, so eps RE is their rounding). Two iterations
  // short of convergence would differ by 1e-10 rad or more.
  const Spheroid wgs84(kWgs84);
  const double r0 = 0.5 * kWgs84.equatorial_radius_m;
  for (double lat_deg : {-80.0, -30.0, 0.0, 10.0, 45.0, 89.0}) {
    const double c = std::cos(lat_deg * kDeg), s = std::sin(lat_deg * kDeg);
    const GeodeticNormal inside = geodetic_normal(wgs84, (r0 - 1e-6) * c, (r0 - 1e-6) * s);
    const GeodeticNormal outside = geodetic_normal(wgs84, (r0 + 1e-6) * c, (r0 + 1e-6) * s);
    EXPECT_NEAR(std::atan2(inside.sin_lat, inside.cos_lat), std::atan2(outside.sin_lat, outside.cos_lat), 1e-14);
    EXPECT_NEAR(inside.height_m + 2e-6 * (inside.sin_lat * s + inside.cos_lat * c), outside.height_m,
                4 * kEps * kWgs84.equatorial_radius_m);
  }
}

TEST(ManualGeodetic, ExactOnTheSurface) {
  // Eq. IV-1 and Eq. VI-4 relate the latitudes of one surface point: exact there (to a few ulp),
  // and each the inverse of the other.
  const Spheroid wgs84(kWgs84);
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 2.5) {
    const Vec3 r_E = r_E_from_geodetic(wgs84, {lat_deg * kDeg, 0.3, 0.0});
    const double phi_c = std::atan2(r_E.z(), std::hypot(r_E.x(), r_E.y()));
    EXPECT_NEAR(manual_geodetic_lat_rad(wgs84, phi_c), lat_deg * kDeg, 4e-16 * 2) << lat_deg;
    EXPECT_NEAR(manual_geocentric_lat_rad(wgs84, lat_deg * kDeg), phi_c, 4e-16 * 2) << lat_deg;
    EXPECT_NEAR(manual_geocentric_lat_rad(wgs84, manual_geodetic_lat_rad(wgs84, phi_c)), phi_c,
                4e-16 * 2);
  }
}

TEST(ManualGeodetic, ApproximationAboveTheSurface) {
  // Above the surface Eq. IV-1 gives the latitude of the normal at the surface point S below the
  // vehicle on its radius. That radius leans from the normal at S by delta = phi_g(S) - phi_c,
  // so the vehicle at radial height h sits h delta off that normal; to first order in delta the
  // exact normal then turns by delta h / r. The difference must follow this estimate to 1 %
  // (the neglected terms are of relative size e^2 = 0.7 %), which shows how far the manual's
  // latitude is from the exact one: 5.3e-6 rad at 10 km, 4.6e-4 rad at 1000 km (45 deg).
  const Spheroid wgs84(kWgs84);
  for (double lat_deg : {15.0, 45.0, 75.0, -60.0})
    for (double h : {1e4, 1e5, 1e6}) {
      const Vec3 r_E = r_E_from_geodetic(wgs84, {lat_deg * kDeg, 0.0, h});
      const double rho = std::hypot(r_E.x(), r_E.y());
      const double phi_c = std::atan2(r_E.z(), rho);
      const double r = r_E.norm();
      const double h_radial = r - wgs84.surface_radius_m(phi_c);
      const double manual = manual_geodetic_lat_rad(wgs84, phi_c);
      const double estimate = (manual - phi_c) * h_radial / r;
      EXPECT_NEAR(manual - lat_deg * kDeg, estimate, 0.01 * std::abs(estimate))
          << lat_deg << " " << h;
      // POST's altitude along the radius is never below the height along the normal (the normal
      // is the shortest way to the surface), and at most 5 m above it at 1000 km (45 deg).
      EXPECT_GE(h_radial, h - 1e-8);
      EXPECT_LT(h_radial - h, 5.0);
    }
}

}  // namespace
}  // namespace openpost::planet
