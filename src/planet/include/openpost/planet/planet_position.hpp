#pragma once
// Where the vehicle is over the planet (manual Eq. IV-1 and the auxiliary position equations
// VII-7), from its inertial position r_I at time t; and the inverse, from geodetic or the
// manual's (Eqs. VI-4, VI-5) Earth-relative coordinates to r_I.
//
// Frames (docs/conventions.md): I is planet-centred inertial, E planet-fixed, with a common z axis
// along the spin axis, E turned by omega_p t from I (Eq. III-10): x_E is the Greenwich meridian
// and coincides with x_I at t = 0. Latitudes and heights are invariant under that rotation.

#include "openpost/core/linear_algebra.hpp"
#include "openpost/planet/geodetic.hpp"
#include "openpost/planet/spheroid.hpp"

namespace openpost::planet {

struct PlanetPosition {
  double radius_m = 0.0;            // r, the distance from the planet's centre
  double geocentric_lat_rad = 0.0;  // phi_c = sin^-1(z_I / r), Eqs. IV-1, VII-7
  double geodetic_lat_rad = 0.0;    // phi_g, exact: latitude of the ellipsoid normal through r_I
  double inertial_lon_rad = 0.0;    // theta_I = tan^-1(y_I / x_I), VII-7, in (-pi, pi]
  double relative_lon_rad = 0.0;    // theta = theta_I - omega_p t, VII-7, in [-pi, pi]
  double surface_radius_m = 0.0;    // R_s(phi_c), Eq. IV-1
  double radial_altitude_m = 0.0;   // h = r - R_s, Eq. IV-1: POST's altitude, along the radius
  double geodetic_height_m = 0.0;   // height along the ellipsoid normal (NESC `altitudeMsl`)
};

[[nodiscard]] PlanetPosition planet_position(const Spheroid& shape, double rotation_rate_rad_s,
                                             const Vec3& r_I, double time_s);

// r_I of the point at geodetic latitude, planet-relative longitude and height `position` at time
// t (exact), the inverse of planet_position's geodetic_lat_rad, relative_lon_rad and
// geodetic_height_m.
[[nodiscard]] Vec3 r_I_from_geodetic(const Spheroid& shape, double rotation_rate_rad_s,
                                     const GeodeticPosition& position, double time_s);

// The manual's initialisation from geodetic latitude phi_g, relative longitude theta and altitude
// h (Eqs. VI-4, VI-5): theta_I = theta + omega_p t, phi_c = tan^-1(tan phi_g / k),
// r = h + R_s(phi_c), r_I = r (cos phi_c cos theta_I, cos phi_c sin theta_I, sin phi_c). The
// inverse of planet_position's manual_geodetic_lat_rad(geocentric_lat_rad), relative_lon_rad and
// radial_altitude_m; not of the exact geodetic coordinates.
[[nodiscard]] Vec3 r_I_from_manual_coordinates(const Spheroid& shape, double rotation_rate_rad_s,
                                               double geodetic_lat_rad, double relative_lon_rad,
                                               double radial_altitude_m, double time_s);

}  // namespace openpost::planet
