#pragma once
// Geodetic coordinates on the oblate spheroid: latitude of the ellipsoid normal through the point,
// longitude, and height along that normal (the NESC check-cases' `altitudeMsl`).
//
// Two families, named apart:
//   exact   - geodetic_from_r_E / r_E_from_geodetic, and geodetic_lat_height on the meridian
//             plane: the closed-form solution of Vermeille (2004), arranged to avoid cancellation
//             as in Karney's GeographicLib (docs/planet.md), for every point, the centre and the
//             poles included. Measured over 1e6 random points: latitude within 1.1 eps rad and
//             height within 2.1 eps |r| of the exact values for the double input
//             (eps = 2^-52), a round trip within 4 eps |r| (6 nm near the Earth).
//   manual  - manual_geodetic_lat_rad (Eq. IV-1) and manual_geocentric_lat_rad (Eq. VI-4): the
//             relation tan phi_g = k tan phi_c between the latitudes of one *surface* point. Exact
//             on the surface; POST applies it at the vehicle's geocentric latitude, which is an
//             approximation that grows with height: near 45 deg latitude the latitude is off by
//             5.3e-6 rad (34 m on the ground) at 10 km, 5.2e-5 rad (330 m) at 100 km and
//             4.6e-4 rad (2.9 km) at 1000 km (docs/planet.md).

#include "openpost/core/linear_algebra.hpp"
#include "openpost/planet/spheroid.hpp"

namespace openpost::planet {

struct GeodeticPosition {
  double lat_rad = 0.0;   // geodetic latitude, [-pi/2, pi/2]
  double lon_rad = 0.0;   // longitude east, in the frame of the Cartesian vector
  double height_m = 0.0;  // along the ellipsoid normal, positive outside
};

// Latitude and height of the point at distance rho_m from the spin axis and z_m above the
// equatorial plane (rho_m >= 0). Frame-free: a rotation about z changes neither.
struct LatitudeHeight {
  double lat_rad = 0.0;
  double height_m = 0.0;
};
[[nodiscard]] LatitudeHeight geodetic_lat_height(const Spheroid& shape, double rho_m, double z_m);

// The same solution without the arctangent, for the equations of motion: the sine and cosine of
// the geodetic latitude (the direction of the normal) and the height along it.
struct GeodeticNormal {
  double sin_lat = 0.0;
  double cos_lat = 1.0;
  double height_m = 0.0;
};
[[nodiscard]] GeodeticNormal geodetic_normal(const Spheroid& shape, double rho_m, double z_m);

// Its height alone (the equations of motion's ALTITO), the same number at less cost on a sphere.
[[nodiscard]] double geodetic_height_m(const Spheroid& shape, double rho_m, double z_m);

// Planet-fixed position r_E to geodetic coordinates (exact); the longitude is in (-pi, pi].
[[nodiscard]] GeodeticPosition geodetic_from_r_E(const Spheroid& shape, const Vec3& r_E);

// Geodetic coordinates to the planet-fixed position r_E (exact: the defining relation).
[[nodiscard]] Vec3 r_E_from_geodetic(const Spheroid& shape, const GeodeticPosition& position);

// Eq. IV-1, phi_g = tan^-1(k tan phi_c): the geodetic latitude of the surface point at
// geocentric latitude phi_c (the manual's geodetic latitude of the vehicle).
[[nodiscard]] double manual_geodetic_lat_rad(const Spheroid& shape, double geocentric_lat_rad);

// Eq. VI-4, phi_c = tan^-1(tan phi_g / k): the inverse of Eq. IV-1.
[[nodiscard]] double manual_geocentric_lat_rad(const Spheroid& shape, double geodetic_lat_rad);

}  // namespace openpost::planet
