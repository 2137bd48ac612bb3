#include "openpost/planet/planet_position.hpp"

#include <cmath>
#include <numbers>

namespace openpost::planet {

PlanetPosition planet_position(const Spheroid& shape, double rotation_rate_rad_s, const Vec3& r_I,
                               double time_s) {
  PlanetPosition out;
  const double rho = std::sqrt(r_I.x() * r_I.x() + r_I.y() * r_I.y());
  out.radius_m = std::sqrt(rho * rho + r_I.z() * r_I.z());
  // Eq. VII-7's sin^-1(z/r), as atan2(z, rho): the same angle, well conditioned at the poles.
  out.geocentric_lat_rad = std::atan2(r_I.z(), rho);
  out.inertial_lon_rad = std::atan2(r_I.y(), r_I.x());  // Eq. VII-7
  out.relative_lon_rad =
      std::remainder(out.inertial_lon_rad - rotation_rate_rad_s * time_s, 2.0 * std::numbers::pi);
  out.surface_radius_m = shape.surface_radius_from_sin_lat_m(r_I.z() / out.radius_m);  // Eq. IV-1
  out.radial_altitude_m = out.radius_m - out.surface_radius_m;                         // Eq. IV-1
  const LatitudeHeight lh = geodetic_lat_height(shape, rho, r_I.z());
  out.geodetic_lat_rad = lh.lat_rad;
  out.geodetic_height_m = lh.height_m;
  return out;
}

Vec3 r_I_from_geodetic(const Spheroid& shape, double rotation_rate_rad_s,
                       const GeodeticPosition& position, double time_s) {
  // A rotation about z by omega_p t adds omega_p t to the longitude (Eq. III-10).
  GeodeticPosition inertial = position;
  inertial.lon_rad += rotation_rate_rad_s * time_s;
  return r_E_from_geodetic(shape, inertial);
}

Vec3 r_I_from_manual_coordinates(const Spheroid& shape, double rotation_rate_rad_s,
                                 double geodetic_lat_rad, double relative_lon_rad,
                                 double radial_altitude_m, double time_s) {
  const double inertial_lon = relative_lon_rad + rotation_rate_rad_s * time_s;  // Eq. VI-4
  const double phi_c = manual_geocentric_lat_rad(shape, geodetic_lat_rad);      // Eq. VI-4
  const double r = radial_altitude_m + shape.surface_radius_m(phi_c);           // Eq. VI-4
  const double c = std::cos(phi_c);
  return r * Vec3(c * std::cos(inertial_lon), c * std::sin(inertial_lon), std::sin(phi_c));  // VI-5
}

}  // namespace openpost::planet
